// The cone engine: blocking table from convex pieces and their exact Minkowski cones.
#pragma once

#include "blocking/blocking_table.h"

#include <optional>

namespace apart {

struct ConeTableStats {
  size_t pieces = 0, piece_pairs = 0, contacts = 0, planes = 0;
  double pieces_seconds = 0, cones_seconds = 0, cells_seconds = 0, table_seconds = 0;
};

// Continuous cells (the arrangement of all cone boundaries) when `directions` is empty, else the
// given finite direction set. Annotations applied. Throws InputError for overlapping pieces.
BlockingTable build_cone_table(const Assembly& assembly, const std::vector<Vec3>& directions = {},
                               ConeTableStats* stats = nullptr);

}  // namespace apart
