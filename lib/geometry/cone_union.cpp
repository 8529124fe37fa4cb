#include "geometry/cone_union.h"

#include "geometry/cone_merge.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_triangulation_decomposition_2.h>

#include "core/parallel.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <iterator>
#include <optional>
#include <utility>

namespace apart {
namespace {

using K = CGAL::Epeck;
using Point2 = K::Point_2;
using Polygon = CGAL::Polygon_2<K>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<K>;

struct CubeFace {
  int axis, sign, b, c;  // the plane x_axis = sign; (b, c) the other axes, in cyclic order
};

Rational coordinate(const Vec3& v, int axis) { return v[axis]; }

// The clip of a pointed cone (rays in order) by the half-space h.x >= 0: the rays in order again
// (Sutherland-Hodgman on rays; a crossing is the positive combination of its edge's ends on h's plane).
std::vector<Vec3> clipped(const std::vector<Vec3>& rays, const Vec3& h) {
  std::vector<Vec3> out;
  const size_t n = rays.size();
  std::vector<Rational> side(n);
  for (size_t k = 0; k < n; ++k) side[k] = dot(h, rays[k]);
  for (size_t k = 0; k < n; ++k) {
    const Vec3 &p = rays[k], &q = rays[(k + 1) % n];
    const Rational &sp = side[k], &sq = side[(k + 1) % n];
    if (sp >= 0) out.push_back(p);
    if ((sp > 0 && sq < 0) || (sp < 0 && sq > 0)) out.push_back(primitive(abs(sp) * q + abs(sq) * p));  // h.x = 0, both weights positive
  }
  return out;
}

// The cone on face f's plane, clipped to the square [-2, 2]^2: a counter-clockwise convex polygon,
// none where nothing of positive area is left.
std::optional<Polygon> on_face(const std::vector<Vec3>& rays, const std::vector<std::array<double, 3>>& units, const CubeFace& f) {
  // In doubles first (unit rays, rounded by about 1e-16): a plane with every ray far outside
  // leaves nothing; one with every ray far inside clips nothing.
  std::array<bool, 4> needed{};
  size_t plane = 0;
  for (int other : {f.b, f.c})
    for (int sense : {-1, 1}) {
      bool outside = true, inside = true;
      for (const auto& u : units) {
        const double value = 2 * f.sign * u[static_cast<size_t>(f.axis)] + sense * u[static_cast<size_t>(other)];
        outside = outside && value < -1e-9, inside = inside && value > 1e-9;
      }
      if (outside) return std::nullopt;
      needed[plane++] = !inside;
    }
  std::vector<Vec3> clip = rays;
  plane = 0;
  for (int other : {f.b, f.c})
    for (int sense : {-1, 1}) {
      if (!needed[plane++]) continue;
      Vec3 h{0, 0, 0};
      h[f.axis] = Rational(2 * f.sign), h[other] = Rational(sense);
      clip = clipped(clip, h);
      if (clip.size() < 3) return std::nullopt;
    }
  Polygon polygon;
  for (const Vec3& r : clip) {
    const Rational height = f.sign * coordinate(r, f.axis);  // > 0 inside the pyramid
    polygon.push_back(Point2(K::FT(coordinate(r, f.b) / height), K::FT(coordinate(r, f.c) / height)));
  }
  const CGAL::Orientation turn = polygon.orientation();
  if (turn == CGAL::COLLINEAR) return std::nullopt;
  if (turn == CGAL::CLOCKWISE) polygon.reverse_orientation();
  return polygon;
}

// The part of segment p-q inside the closed square [-1, 1]^2 (Liang-Barsky, exact).
std::optional<std::pair<Vec2, Vec2>> in_unit_square(const Vec2& p, const Vec2& q) {
  Rational from = 0, to = 1;
  const Vec2 d{q.x - p.x, q.y - p.y};
  auto bound = [&](const Rational& step, const Rational& room) {  // step * t <= room
    if (step == 0) return room >= 0;
    const Rational t = room / step;
    if (step > 0) to = std::min(to, t);
    else from = std::max(from, t);
    return from <= to;
  };
  if (!bound(d.x, 1 - p.x) || !bound(-d.x, 1 + p.x) || !bound(d.y, 1 - p.y) || !bound(-d.y, 1 + p.y)) return std::nullopt;
  if (from == to) return std::nullopt;  // a point
  return std::pair<Vec2, Vec2>{{p.x + from * d.x, p.y + from * d.y}, {p.x + to * d.x, p.y + to * d.y}};
}

// The index of (x, y) on a Hilbert curve through the 2^16 x 2^16 grid: near cells, near keys.
uint64_t hilbert_key(uint32_t x, uint32_t y) {
  uint64_t key = 0;
  for (uint32_t s = 1u << 15; s > 0; s >>= 1) {
    const uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    key += static_cast<uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {  // rotate the quadrant
      if (rx == 1) x = 65535 - x, y = 65535 - y;
      std::swap(x, y);
    }
  }
  return key;
}

Vec3 direction_of(const Vec2& at, const CubeFace& f) {
  Vec3 v;
  v[f.axis] = Rational(f.sign), v[f.b] = at.x, v[f.c] = at.y;
  return primitive(v);
}

}  // namespace

ConeUnion cone_union(const std::vector<std::vector<Vec3>>& given, bool with_triangles, bool parallel, bool merge_neighbours) {
  // Neighbours joined first where their union is convex: the same union, fewer polygons to join.
  const std::vector<std::vector<Vec3>> cones = merge_neighbours ? merge_adjacent_cones(given) : given;
  std::vector<std::vector<std::array<double, 3>>> units(cones.size());
  for (size_t k = 0; k < cones.size(); ++k)
    for (const Vec3& r : cones[k]) units[k].push_back(unit_doubles(r));
  std::array<ConeUnion, 6> per_face;
  parallel_for(6, [&](size_t index) {
    const int axis = static_cast<int>(index / 2), sign = index % 2 == 0 ? -1 : 1;
    const CubeFace face{axis, sign, (axis + 1) % 3, (axis + 2) % 3};
    ConeUnion& out = per_face[index];
    std::vector<Polygon> polygons;
    for (size_t k = 0; k < cones.size(); ++k)
      if (std::optional<Polygon> p = on_face(cones[k], units[k], face)) polygons.push_back(std::move(*p));
    if (polygons.empty()) return;
    // Near polygons next to each other: CGAL joins consecutive groups first (divide and conquer
    // over the range), so neighbours meet early and the partial unions stay small.
    {
      std::vector<std::pair<uint64_t, size_t>> keys(polygons.size());
      for (size_t k = 0; k < polygons.size(); ++k) {
        const CGAL::Bbox_2 box = polygons[k].bbox();
        auto cell = [](double v) { return static_cast<uint32_t>(std::clamp((v + 2.0) / 4.0, 0.0, 1.0) * 65535.0); };
        keys[k] = {hilbert_key(cell((box.xmin() + box.xmax()) / 2), cell((box.ymin() + box.ymax()) / 2)), k};
      }
      std::sort(keys.begin(), keys.end());
      std::vector<Polygon> sorted;
      sorted.reserve(polygons.size());
      for (const auto& [key, k] : keys) sorted.push_back(std::move(polygons[k]));
      polygons = std::move(sorted);
    }
    CGAL::Polygon_set_2<K> joined;
    joined.join(polygons.begin(), polygons.end());
    std::vector<PolygonWithHoles> parts;
    joined.polygons_with_holes(std::back_inserter(parts));
    auto add_boundary = [&](const Polygon& boundary) {
      for (auto e = boundary.edges_begin(); e != boundary.edges_end(); ++e) {
        const Vec2 p{CGAL::exact(e->source().x()), CGAL::exact(e->source().y())};
        const Vec2 q{CGAL::exact(e->target().x()), CGAL::exact(e->target().y())};
        const std::optional<std::pair<Vec2, Vec2>> inside = in_unit_square(p, q);
        if (!inside) continue;
        const auto& [s, t] = *inside;
        // On the square's side: the seam with the face of axis b (u = +-1) or c (v = +-1),
        // whose directions belong to the lower axis.
        const bool on_b_side = abs(s.x) == 1 && s.x == t.x, on_c_side = abs(s.y) == 1 && s.y == t.y;
        if ((on_b_side && face.b < axis) || (on_c_side && face.c < axis)) continue;
        const Vec3 source = direction_of(s, face), target = direction_of(t, face);
        out.boundary.push_back({source, target, primitive(cross(source, target)), false});
      }
    };
    for (const PolygonWithHoles& part : parts) {
      add_boundary(part.outer_boundary());
      for (auto hole = part.holes_begin(); hole != part.holes_end(); ++hole) add_boundary(*hole);
    }
    if (!with_triangles) return;
    // The union within the closed square (each face's share; together the whole union), as
    // triangles.
    Polygon square;
    for (const auto& [u, v] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) square.push_back(Point2(u, v));
    joined.intersection(square);
    parts.clear();
    joined.polygons_with_holes(std::back_inserter(parts));
    const CGAL::Polygon_triangulation_decomposition_2<K> triangulate;
    for (const PolygonWithHoles& part : parts) {
      std::vector<Polygon> triangles;
      triangulate(part, std::back_inserter(triangles));
      for (const Polygon& t : triangles) {
        if (t.size() != 3 || t.orientation() == CGAL::COLLINEAR) continue;
        std::array<Vec3, 3> rays;
        for (size_t k = 0; k < 3; ++k) rays[k] = direction_of({CGAL::exact(t[static_cast<int>(k)].x()), CGAL::exact(t[static_cast<int>(k)].y())}, face);
        out.triangles.push_back(rays);
      }
    }
  }, parallel ? 0 : 1);
  ConeUnion all;
  for (ConeUnion& f : per_face) {
    all.boundary.insert(all.boundary.end(), f.boundary.begin(), f.boundary.end());
    all.triangles.insert(all.triangles.end(), f.triangles.begin(), f.triangles.end());
  }
  return all;
}

}  // namespace apart
