// 2D overlap and contact, exact, without a geometry library: polygons are split into triangles
// (interiors disjoint), triangle pairs are clipped exactly, and boundary segments are compared.
#include "geometry/internal/solid_checks.h"

#include <cmath>

namespace apart {
namespace {

Vec3 on_plane(const Vec2& v) { return {v.x, v.y, 0}; }

using Triangle = std::array<Vec2, 3>;

std::vector<Triangle> triangles_of(const std::vector<Polygon2>& polygons) {
  std::vector<Triangle> out;
  for (const Polygon2& polygon : polygons)
    if (!triangulate_polygon(polygon, out)) throw std::logic_error("overlap_area: polygon is not simple");
  return out;
}

// Clips a convex polygon by the closed half-plane left of a->b.
std::vector<Vec2> clip(const std::vector<Vec2>& polygon, const Vec2& a, const Vec2& b) {
  std::vector<Vec2> out;
  auto side = [&](const Vec2& p) { return cross(b - a, p - a); };
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 &p = polygon[i], &q = polygon[(i + 1) % polygon.size()];
    Rational sp = side(p), sq = side(q);
    if (sp >= 0) out.push_back(p);
    if ((sp > 0 && sq < 0) || (sp < 0 && sq > 0)) {
      Rational t = sp / (sp - sq);
      out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
    }
  }
  return out;
}

Rational twice_area(const std::vector<Vec2>& polygon) {
  Rational sum = 0;
  for (size_t i = 0; i < polygon.size(); ++i) sum += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return sum;
}

struct Segment {
  Vec2 a, b;
};

std::vector<Segment> edges_of(const std::vector<Polygon2>& polygons) {
  std::vector<Segment> out;
  for (const Polygon2& p : polygons)
    for (size_t i = 0; i < p.vertices.size(); ++i) out.push_back({p.vertices[i], p.vertices[(i + 1) % p.vertices.size()]});
  return out;
}

}  // namespace

Rational internal::overlap_area(const std::vector<Polygon2>& a, const std::vector<Polygon2>& b) {
  Rational total = 0;
  for (const Triangle& s : triangles_of(a))
    for (const Triangle& t : triangles_of(b)) {
      std::vector<Vec2> piece(s.begin(), s.end());
      for (int k = 0; k < 3 && !piece.empty(); ++k) piece = clip(piece, t[k], t[(k + 1) % 3]);
      if (piece.size() >= 3) total += twice_area(piece) / 2;
    }
  return total;
}

std::optional<Contact> internal::contact_2(const std::vector<Polygon2>& a, const std::vector<Polygon2>& b) {
  std::optional<Contact> best;
  double length = 0;
  for (const Segment& s : edges_of(a))
    for (const Segment& t : edges_of(b)) {
      Vec2 d = s.b - s.a;
      bool collinear = cross(d, t.a - s.a) == 0 && cross(d, t.b - s.a) == 0;
      if (collinear) {
        // Parameters of t's ends along s (scaled by |d|^2); a shared stretch of positive length
        // is a face contact (in 2D a face is a polygon edge).
        Rational dd = dot(d, d), u0 = dot(t.a - s.a, d), u1 = dot(t.b - s.a, d);
        Rational lo = std::max(Rational(0), std::min(u0, u1)), hi = std::min(dd, std::max(u0, u1));
        if (lo < hi) {
          length += std::sqrt(to_double((hi - lo) * (hi - lo) / dd));
          if (!best || best->kind != ContactKind::face) {
            Rational at = lo / dd;
            best = Contact{0, 0, ContactKind::face, 0, approx(Vec2{s.a.x + at * d.x, s.a.y + at * d.y}), on_plane(Vec2{s.a.x + at * d.x, s.a.y + at * d.y})};
          }
          continue;
        }
        if (lo == hi && !best) {
          Rational at = lo / dd;
          best = Contact{0, 0, ContactKind::point, 0, approx(Vec2{s.a.x + at * d.x, s.a.y + at * d.y}), on_plane(Vec2{s.a.x + at * d.x, s.a.y + at * d.y})};
        }
        continue;
      }
      Vec2 e = t.b - t.a;
      Rational denominator = cross(d, e);
      if (denominator == 0) continue;  // parallel, not collinear
      Rational u = cross(t.a - s.a, e) / denominator, v = cross(t.a - s.a, d) / denominator;
      if (u >= 0 && u <= 1 && v >= 0 && v <= 1 && !best)
        best = Contact{0, 0, ContactKind::point, 0, approx(Vec2{s.a.x + u * d.x, s.a.y + u * d.y}), on_plane(Vec2{s.a.x + u * d.x, s.a.y + u * d.y})};
    }
  if (best && best->kind == ContactKind::face) best->measure = length;
  return best;
}

}  // namespace apart
