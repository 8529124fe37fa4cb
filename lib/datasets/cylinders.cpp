#include "datasets/families.h"

#include <cmath>
#include <string>

namespace apart::datasets {
namespace {

// A decimal with six places, as a tessellated export writes a point on a circle.
Rational six_places(double x) { return Rational(static_cast<long>(std::llround(x * 1e6)), 1000000); }

// A prism over a regular `sides`-gon of `radius` about (cx, cy), from z0 to z1: the side as two
// triangles a facet, each cap a fan, outward; corners rounded to six decimal places.
TriangleMesh cylinder_mesh(double cx, double cy, double radius, int sides, const Rational& z0, const Rational& z1) {
  TriangleMesh m;
  for (const Rational& z : {z0, z1})
    for (int k = 0; k < sides; ++k) {
      const double angle = 2 * M_PI * k / sides;
      m.vertices.push_back({six_places(cx + radius * std::cos(angle)), six_places(cy + radius * std::sin(angle)), z});
    }
  const auto n = static_cast<uint32_t>(sides);
  for (uint32_t k = 0; k < n; ++k) {
    const uint32_t next = (k + 1) % n;
    m.triangles.push_back({k, next, n + next});
    m.triangles.push_back({k, n + next, n + k});
  }
  for (uint32_t k = 1; k + 1 < n; ++k) {
    m.triangles.push_back({0, k + 1, k});          // bottom, facing down
    m.triangles.push_back({n, n + k, n + k + 1});  // top, facing up
  }
  return m;
}

}  // namespace

Assembly cylinders(int n, int sides, CylinderLayout layout) {
  Assembly a;
  for (int i = 0; i < n; ++i) {
    Part p;
    p.name = "cylinder_" + std::to_string(i + 1);
    if (layout == CylinderLayout::row)
      p.solids.push_back(cylinder_mesh(12.0 * i, 0, 5, sides, Rational(0), Rational(20)));
    else
      p.solids.push_back(cylinder_mesh(0, 0, 5, sides, Rational(10 * i), Rational(10 * i + 10)));
    a.parts.push_back(std::move(p));
  }
  a.source = "cylinders(" + std::to_string(n) + ", " + std::to_string(sides) + (layout == CylinderLayout::row ? ", row" : ", stack") + ")";
  place_geometry(a);
  return a;
}

}  // namespace apart::datasets
