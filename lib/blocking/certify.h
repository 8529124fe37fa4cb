// Certificates for the exact engine's verdicts (issue 33). A verdict read off a blocking table
// ("S can leave along d", "part P is free along d", "no subassembly can move") is re-checked by
// the mesh engine (geometry/mesh_blocking.h), which shares no code with the cone engine, before
// anyone prints it. A mismatch is a bug in apart: CertificationError (an internal error, exit 3)
// naming the cell, the part and both answers; never a verdict.
#pragma once

#include "blocking/blocking_table.h"
#include "model/assembly.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace apart {

class CertificationError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// Whether the mesh engine can check this table: an assembly with solids (or polygons) for every
// part, in the table's part order. Precedence files have no geometry to check against.
bool certifiable(const Assembly& assembly, const BlockingTable& table);

// The directions a continuous table is probed at (ConeTableOptions::probes): the cube's 26 (8 in
// 2D) and the assembly's candidate (CAD) directions, each once.
std::vector<Vec3> probe_directions(const Assembly& assembly);

struct Certificate {
  size_t cells = 0;       // table cells whose whole blocking graph the mesh engine reproduced
  size_t probes = 0;      // probe directions likewise
  double seconds = 0;     // the mesh engine's time for them
};

// The table's blocking graphs (every part, both scopes) at `cells` equal the mesh engine's at
// their representative directions (but between the two parts of a joint that explains an
// overlap: the joint's rule, not geometry, and the engines read the material differently); `claim` says what rests on them ("separable along ..."), for
// the error. Throws CertificationError at the first difference.
Certificate certify_cells(const Assembly& assembly, const BlockingTable& table, std::vector<size_t> cells, const std::string& claim);

// The table's probe graphs (BlockingTable::probes) equal the mesh engine's at those directions.
Certificate certify_probes(const Assembly& assembly, const BlockingTable& table);

// "No subassembly of `remaining` can move in any cell" (in `scope`): at every probe direction
// none can either (the probe graphs being the mesh engine's, certify_probes); else the table
// missed a free set.
void certify_none_separable(const BlockingTable& table, const PartSet& remaining, Scope scope, const std::string& claim);

// What `apart ndbg` answers, each part certified: the first cell where a proper subassembly can
// leave (global scope) and that set, and per part the cells it is free in. Certified unless the
// table is the mesh engine's own (`from_mesh_engine`) or has no geometry to check against.
struct SeparationVerdicts {
  std::optional<std::pair<size_t, PartSet>> separation;
  std::vector<std::vector<size_t>> free_cells;  // per part, global scope
  std::optional<Certificate> certificate;
};
SeparationVerdicts certified_verdicts(const Assembly& assembly, const BlockingTable& table, bool from_mesh_engine);

}  // namespace apart
