// A picture of one part's free directions on the Gaussian sphere: the two hemispheres side by
// side in Lambert's azimuthal equal-area projection (z >= 0 left, z < 0 right, seen from outside),
// each cell drawn at its representative direction: vertices as rings, edges as small dots,
// faces as larger dots, green where the part leaves the parts present, grey where it is blocked.
// Doubles only place the marks; which cell is free comes from the exact table.
#pragma once

#include "blocking/blocking_table.h"

#include <ostream>
#include <string>

namespace apart {

void write_sphere_svg(std::ostream& out, const BlockingTable& table, size_t part, const PartSet& remaining, Scope scope,
                      const std::string& title);

}  // namespace apart
