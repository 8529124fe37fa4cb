// The cone test, primitive directions and the 2D cone (the 2D hull is a few lines, exact).
#include "geometry/blocking_cone.h"

#include <algorithm>

namespace apart {

void BlockingCone::expand() {
  if (!compact) return;
  auto rational = [](const std::array<int64_t, 3>& v) { return Vec3{Rational(static_cast<long>(v[0])), Rational(static_cast<long>(v[1])), Rational(static_cast<long>(v[2]))}; };
  for (const auto& n : small_normals) normals.push_back(rational(n));
  for (const auto& r : small_rays) rays.push_back(rational(r));
  small_normals = {}, small_rays = {};
  compact = false;
}

bool BlockingCone::contains(const Vec3& d) const {
  if (relation == PieceRelation::overlapping) return true;
  if (compact) {  // the faces are in small_normals (never read `normals` of a compact cone)
    for (const auto& n : small_normals)
      if (Rational(static_cast<long>(n[0])) * d.x + Rational(static_cast<long>(n[1])) * d.y + Rational(static_cast<long>(n[2])) * d.z >= 0) return false;
    return !small_normals.empty();
  }
  for (const Vec3& n : normals)
    if (dot(n, d) >= 0) return false;
  return !normals.empty();
}

namespace {

void add_unique(std::vector<Vec3>& normals, const Vec3& n) {
  Vec3 p = primitive(n);
  if (std::find(normals.begin(), normals.end(), p) == normals.end()) normals.push_back(p);
}

// Counter-clockwise convex hull without collinear points (Andrew's monotone chain, exact).
std::vector<Vec2> hull_2(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Vec2> hull(2 * points.size());
  size_t k = 0;
  for (size_t pass = 0; pass < 2; ++pass) {
    size_t start = k;
    for (size_t i = 0; i < points.size(); ++i) {
      const Vec2& p = pass == 0 ? points[i] : points[points.size() - 1 - i];
      while (k >= start + 2 && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0) --k;
      hull[k++] = p;
    }
    --k;  // the last point starts the other chain
  }
  hull.resize(k);
  return hull;
}

}  // namespace

BlockingCone blocking_cone_2(const ConvexPiece& obstacle, const ConvexPiece& moving) {
  std::vector<Vec2> points{{0, 0}};
  bool origin_in_differences = false;
  for (const Vec3& a : obstacle.vertices)
    for (const Vec3& b : moving.vertices) {
      Vec2 d{a.x - b.x, a.y - b.y};
      origin_in_differences = origin_in_differences || (d.x == 0 && d.y == 0);
      points.push_back(d);
    }
  std::vector<Vec2> hull = hull_2(points);
  BlockingCone cone;
  bool origin_is_vertex = false, inside = true;
  const Vec2 origin{0, 0};
  for (size_t i = 0; i < hull.size(); ++i) {
    const Vec2 &p = hull[i], &q = hull[(i + 1) % hull.size()];
    origin_is_vertex = origin_is_vertex || p == origin;
    Rational side = cross(q - p, origin - p);
    if (side <= 0) inside = false;
    if (side == 0) add_unique(cone.normals, {q.y - p.y, p.x - q.x, 0});  // outward normal of a CCW edge
  }
  if (inside) cone.relation = PieceRelation::overlapping;
  else if (origin_in_differences || !origin_is_vertex) cone.relation = PieceRelation::touching;
  return cone;
}

}  // namespace apart
