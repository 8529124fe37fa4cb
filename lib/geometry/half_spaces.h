// A convex polytope as half-spaces, and where a line runs through it: the exact interval
// arithmetic shared by two-step moves (paths against configuration obstacles) and visibility
// (depths along view lines).
#pragma once

#include "core/vector.h"
#include "model/mesh.h"

#include <optional>
#include <vector>

namespace apart {

struct HalfSpace {
  Vec3 normal;      // primitive, outward
  Rational offset;  // the polytope: normal . x <= offset
};

// One half-space per triangle of a closed, outward convex hull mesh.
std::vector<HalfSpace> hull_half_spaces(const TriangleMesh& hull);

// The parameters t with origin + t d in the polytope (closed), or in its interior (`open`): an
// interval with missing ends unbounded, or empty.
struct LineInterval {
  bool empty = false;
  std::optional<Rational> lo, hi;
};
LineInterval line_interval(const std::vector<HalfSpace>& polytope, const Vec3& origin, const Vec3& d, bool open);

}  // namespace apart
