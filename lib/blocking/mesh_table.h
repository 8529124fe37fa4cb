// The mesh engine's blocking table for a finite direction set (see geometry/mesh_blocking.h).
#pragma once

#include "blocking/blocking_table.h"

namespace apart {

struct MeshTableOptions {
  bool progress = false;  // directions done on stderr
  size_t threads = 0;     // 0: one per core; the table is the same for any number
};

// One cell per direction (dimension 0). Annotations applied.
BlockingTable build_mesh_table(const Assembly& assembly, const std::vector<Vec3>& directions,
                               const MeshTableOptions& options = {});

// Direction sets: the six axis directions, the 26 of a cube (faces, edges, corners).
std::vector<Vec3> axis_directions(int dimension);
std::vector<Vec3> cube_directions(int dimension);

}  // namespace apart
