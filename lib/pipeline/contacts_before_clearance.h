// Which parts are in contact before a clearance separates them (connected states count them as
// touching afterwards: planning/problem.h, require_connected).
#pragma once

#include "model/assembly.h"

#include <string>
#include <utility>
#include <vector>

namespace apart {

// In 3D the parts whose solids touch or overlap (exact distance 0: geometry/proximity.h) and the
// pairs a thread, fit or clip joins, not those read as passing through each other; in 2D the
// local blockers of the mesh table in the cube's directions (what 3D used before). By name, the
// lower part first, in part order. On every shipped STEP file the 3D rule gives the pairs the
// table's local blockers gave (the table adds the joints as blockers), in a sixth of the time
// (the starter motor: 0.05 s against 0.29 s): tests/step/contacts_before_clearance_test.cpp.
std::vector<std::pair<std::string, std::string>> touching_pairs(const Assembly& assembly);

}  // namespace apart
