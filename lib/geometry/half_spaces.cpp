#include "geometry/half_spaces.h"

namespace apart {

std::vector<HalfSpace> hull_half_spaces(const TriangleMesh& hull) {
  std::vector<HalfSpace> out;
  for (const auto& t : hull.triangles) {
    const Vec3 &p = hull.vertices[t[0]], &q = hull.vertices[t[1]], &r = hull.vertices[t[2]];
    Vec3 n = primitive(cross(q - p, r - p));
    out.push_back({n, dot(n, p)});
  }
  return out;
}

LineInterval line_interval(const std::vector<HalfSpace>& polytope, const Vec3& origin, const Vec3& d, bool open) {
  LineInterval out;
  for (const HalfSpace& h : polytope) {
    Rational a = dot(h.normal, d), b = h.offset - dot(h.normal, origin);  // a t <= b (or <)
    if (a == 0) {
      if (open ? b <= 0 : b < 0) out.empty = true;
    } else if (a > 0) {
      Rational t = b / a;
      if (!out.hi || t < *out.hi) out.hi = t;
    } else {
      Rational t = b / a;
      if (!out.lo || t > *out.lo) out.lo = t;
    }
  }
  if (out.lo && out.hi && (open ? !(*out.lo < *out.hi) : *out.lo > *out.hi)) out.empty = true;
  return out;
}

}  // namespace apart
