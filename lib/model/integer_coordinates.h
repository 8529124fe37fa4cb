// A mesh's coordinates as integers over one common denominator D: point i is points[i] / D.
//
// Why: decimal inputs (OBJ, STL as text, STEP tessellations written as shortest decimals) share
// a power of ten, and scaling every point by D is a similarity, so orientations, intersections
// and signs of volumes are those of the integer points. Integers below 2^53 are exact doubles,
// which lets exact-predicate code (CGAL's Epick) and 128-bit integer arithmetic decide on them
// without rational arithmetic: the same exact answers, faster. Meshes whose coordinates do not
// fit are left to the rational code (std::nullopt).
#pragma once

#include "model/mesh.h"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace apart {

struct IntegerCoordinates {
  std::vector<std::array<int64_t, 3>> points;
  mpz_class denominator;
  int bits = 0;  // every |coordinate| < 2^bits
};

// The integer coordinates when every |x * D| < 2^max_bits (max_bits at most 62), else nullopt.
std::optional<IntegerCoordinates> integer_coordinates(const std::vector<Vec3>& vertices, int max_bits);

}  // namespace apart
