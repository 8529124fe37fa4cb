// The mesh engine's blocking table for a finite direction set (see geometry/mesh_blocking.h).
#pragma once

#include "blocking/blocking_table.h"
#include "model/assembly.h"
#include "core/report.h"

namespace apart {

struct MeshTableOptions {
  Reporter report;      // stage "mesh engine": directions done, then a summary
  size_t threads = 0;     // 0: one per core; the table is the same for any number
  // Decide on 128-bit integers where every projected coordinate is below 2^16 (off: the interval
  // filter and GMP everywhere, the engine as it was; the same table, for tests and benchmarks).
  bool small_integers = true;
  double memory_limit_bytes = 0;  // refuse (LimitError) a larger table before allocating it; 0: none
  bool annotations = true;        // off: the geometry's blocking alone (blocking/table_merge.h merges it first)
};

struct MeshTableStats {
  size_t face_pairs = 0;  // entry/exit face pairs whose projections' boxes overlap: the work
  size_t small_integers = 0;  // of which decided on 128-bit integers (coordinates below 2^16)
  size_t exact = 0;       // of which the interval filter could not decide (GMP integers then)
  double seconds = 0;
};

// One cell per direction (dimension 0). Annotations applied (unless options.annotations is off).
BlockingTable build_mesh_table(const Assembly& assembly, const std::vector<Vec3>& directions,
                               const MeshTableOptions& options = {}, MeshTableStats* stats = nullptr);

// Direction sets: the six axis directions, the 26 of a cube (faces, edges, corners).
std::vector<Vec3> axis_directions(int dimension);
std::vector<Vec3> cube_directions(int dimension);

}  // namespace apart
