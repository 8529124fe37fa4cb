// The 3D blocking cone from the exact convex hull of the pairwise vertex differences and the
// origin (CGAL convex_hull_3 over Epeck, or over Epick's exact predicates when every coordinate
// is a double; NOTES-GEOMETRY.md: minkowski_sum_3 is not used). Normals are exact rationals.
#include "geometry/blocking_cone.h"
#include "geometry/internal/cgal_types.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <map>
#include <numeric>
#include <tuple>

namespace apart {

namespace {

// The cone from the hull's facets given by their corners (exact): facets through the origin
// give the normals; the origin strictly inside every facet's plane means overlap.
// The hull's vertices next to the origin vertex, as primitive directions (`exact` gives a
// vertex's exact coordinates).
template <class Hull, class Exact>
std::vector<Vec3> rays_at_origin(const Hull& hull, typename Hull::Vertex_index origin, Exact exact) {
  std::vector<Vec3> rays;
  for (auto v : CGAL::vertices_around_target(hull.halfedge(origin), hull)) rays.push_back(primitive(exact(hull.point(v))));
  return rays;
}

template <class Hull, class CornersOf>
BlockingCone cone_from_hull(const Hull& hull, bool origin_in_differences, bool origin_is_vertex, CornersOf corners_of) {
  BlockingCone cone;
  bool inside = true;
  for (auto f : hull.faces()) {
    auto [p, q, r] = corners_of(f);
    Vec3 normal = cross(q - p, r - p);  // outward: hull faces are counter-clockwise from outside
    Rational side = -dot(normal, p);     // normal . (origin - p)
    if (side >= 0) inside = false;
    if (side == 0) {
      Vec3 unique = primitive(normal);
      if (std::find(cone.normals.begin(), cone.normals.end(), unique) == cone.normals.end()) cone.normals.push_back(unique);
    }
  }
  if (inside) cone.relation = PieceRelation::overlapping;
  else if (origin_in_differences || !origin_is_vertex) cone.relation = PieceRelation::touching;
  return cone;
}

bool is_double(const Rational& r) { return Rational(r.get_d()) == r; }

// Small coordinates: every vertex coordinate of both pieces times their common denominator is an
// integer below 2^26 in magnitude (the cone does not change when both pieces are scaled alike).
// Then differences are integers below 2^27, exact as doubles for the hull's predicates, and a
// facet normal (a cross product of two differences of them, below 2^57) and its side of the
// origin (below 2^86) are exact in 128 bits: no rational arithmetic at all. The common case for
// modelled parts (integer or simple fractional coordinates).
std::optional<BlockingCone> small_integer_cone(const ConvexPiece& obstacle, const ConvexPiece& moving) {
  mpz_class denominator = 1;
  for (const ConvexPiece* piece : {&obstacle, &moving})
    for (const Vec3& v : piece->vertices)
      for (int c = 0; c < 3; ++c) mpz_lcm(denominator.get_mpz_t(), denominator.get_mpz_t(), v[c].get_den_mpz_t());
  const long limit = 1L << 26;
  using P = std::array<int64_t, 3>;
  auto scaled = [&](const ConvexPiece& piece, std::vector<P>& out) {
    for (const Vec3& v : piece.vertices) {
      P p;
      for (int c = 0; c < 3; ++c) {
        mpz_class x = v[c].get_num() * (denominator / v[c].get_den());
        if (abs(x) >= limit) return false;
        p[static_cast<size_t>(c)] = x.get_si();
      }
      out.push_back(p);
    }
    return true;
  };
  std::vector<P> a, b;
  if (!scaled(obstacle, a) || !scaled(moving, b)) return std::nullopt;
  using IK = CGAL::Epick;
  std::vector<IK::Point_3> points{IK::Point_3(0, 0, 0)};
  bool origin_in_differences = false;
  for (const P& p : a)
    for (const P& q : b) {
      P d{p[0] - q[0], p[1] - q[1], p[2] - q[2]};
      origin_in_differences = origin_in_differences || (d[0] == 0 && d[1] == 0 && d[2] == 0);
      points.emplace_back(static_cast<double>(d[0]), static_cast<double>(d[1]), static_cast<double>(d[2]));
    }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  CGAL::Surface_mesh<IK::Point_3> hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  BlockingCone cone;
  bool inside = true, origin_is_vertex = false;
  for (auto v : hull.vertices())
    if (hull.point(v) == IK::Point_3(0, 0, 0)) {
      origin_is_vertex = true;
      for (auto w : CGAL::vertices_around_target(hull.halfedge(v), hull)) {
        const IK::Point_3& p = hull.point(w);
        int64_t r[3] = {static_cast<int64_t>(p.x()), static_cast<int64_t>(p.y()), static_cast<int64_t>(p.z())}, g = 0;
        for (int64_t c : r) g = std::gcd(g, c < 0 ? -c : c);
        cone.rays.push_back({Rational(static_cast<long>(r[0] / g)), Rational(static_cast<long>(r[1] / g)), Rational(static_cast<long>(r[2] / g))});
      }
    }
  using I = __int128;
  auto exact = [](const IK::Point_3& p) { return std::array<I, 3>{static_cast<I>(p.x()), static_cast<I>(p.y()), static_cast<I>(p.z())}; };
  for (auto f : hull.faces()) {
    auto h = hull.halfedge(f);
    auto p = exact(hull.point(hull.source(h))), q = exact(hull.point(hull.target(h))), r = exact(hull.point(hull.target(hull.next(h))));
    std::array<I, 3> u{q[0] - p[0], q[1] - p[1], q[2] - p[2]}, w{r[0] - p[0], r[1] - p[1], r[2] - p[2]};
    std::array<I, 3> n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};  // outward
    I side = -(n[0] * p[0] + n[1] * p[1] + n[2] * p[2]);
    if (side >= 0) inside = false;
    if (side != 0) continue;
    I g = 0;
    for (I c : n) {
      for (I x = c < 0 ? -c : c; x != 0;) {
        I t = g % x;
        g = x, x = t;
      }
    }
    Vec3 unique{Rational(static_cast<long>(n[0] / g)), Rational(static_cast<long>(n[1] / g)), Rational(static_cast<long>(n[2] / g))};
    if (std::find(cone.normals.begin(), cone.normals.end(), unique) == cone.normals.end()) cone.normals.push_back(unique);
  }
  if (inside) cone.relation = PieceRelation::overlapping;
  else if (origin_in_differences || !origin_is_vertex) cone.relation = PieceRelation::touching;
  if (inside) cone.rays.clear();
  return cone;
}

}  // namespace

BlockingCone blocking_cone_3(const ConvexPiece& obstacle, const ConvexPiece& moving) {
  if (auto cone = small_integer_cone(obstacle, moving)) return *cone;
  std::vector<Vec3> differences{{0, 0, 0}};
  bool origin_in_differences = false, doubles = true;
  for (const Vec3& a : obstacle.vertices)
    for (const Vec3& b : moving.vertices) {
      Vec3 d = a - b;
      origin_in_differences = origin_in_differences || is_zero(d);
      doubles = doubles && is_double(d.x) && is_double(d.y) && is_double(d.z);
      differences.push_back(d);
    }
  if (doubles) {
    // Every coordinate is a double: the hull's combinatorics from CGAL's exact predicates on
    // doubles (Epick), much lighter than the lazy exact kernel; the corners are looked up again
    // as exact rationals for the normals.
    using IK = CGAL::Epick;
    std::map<std::array<double, 3>, size_t> index;
    std::vector<IK::Point_3> points;
    for (size_t k = 0; k < differences.size(); ++k) {
      std::array<double, 3> c{differences[k].x.get_d(), differences[k].y.get_d(), differences[k].z.get_d()};
      if (index.emplace(c, k).second) points.emplace_back(c[0], c[1], c[2]);
    }
    CGAL::Surface_mesh<IK::Point_3> hull;
    CGAL::convex_hull_3(points.begin(), points.end(), hull);
    auto exact = [&](const IK::Point_3& p) -> const Vec3& { return differences[index.at({p.x(), p.y(), p.z()})]; };
    bool origin_is_vertex = false;
    std::vector<Vec3> rays;
    for (auto v : hull.vertices())
      if (hull.point(v) == IK::Point_3(0, 0, 0)) origin_is_vertex = true, rays = rays_at_origin(hull, v, exact);
    BlockingCone cone = cone_from_hull(hull, origin_in_differences, origin_is_vertex, [&](auto f) {
      auto h = hull.halfedge(f);
      return std::tuple<const Vec3&, const Vec3&, const Vec3&>(exact(hull.point(hull.source(h))), exact(hull.point(hull.target(h))),
                                                               exact(hull.point(hull.target(hull.next(h)))));
    });
    if (cone.relation != PieceRelation::overlapping) cone.rays = std::move(rays);
    return cone;
  }
  std::vector<cgal::Point> points;
  for (const Vec3& d : differences) points.push_back(cgal::to_point(d));
  cgal::Mesh hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  const cgal::Point origin(CGAL::ORIGIN);
  bool origin_is_vertex = false;
  std::vector<Vec3> rays;
  for (auto v : hull.vertices())
    if (hull.point(v) == origin) origin_is_vertex = true, rays = rays_at_origin(hull, v, [](const cgal::Point& p) { return cgal::to_vec(p); });
  BlockingCone cone = cone_from_hull(hull, origin_in_differences, origin_is_vertex, [&](auto f) {
    auto h = hull.halfedge(f);
    return std::tuple<Vec3, Vec3, Vec3>(cgal::to_vec(hull.point(hull.source(h))), cgal::to_vec(hull.point(hull.target(h))),
                                        cgal::to_vec(hull.point(hull.target(hull.next(h)))));
  });
  if (cone.relation != PieceRelation::overlapping) cone.rays = std::move(rays);
  return cone;
}

TriangleMesh convex_hull_mesh(const std::vector<Vec3>& points) {
  std::vector<cgal::Point> input;
  for (const Vec3& p : points) input.push_back(cgal::to_point(p));
  cgal::Mesh hull;
  CGAL::convex_hull_3(input.begin(), input.end(), hull);
  TriangleMesh out;
  std::map<cgal::Mesh::Vertex_index, uint32_t> index;
  for (auto v : hull.vertices()) {
    index[v] = static_cast<uint32_t>(out.vertices.size());
    out.vertices.push_back(cgal::to_vec(hull.point(v)));
  }
  for (auto f : hull.faces()) {
    std::array<uint32_t, 3> t;
    int k = 0;
    for (auto v : CGAL::vertices_around_face(hull.halfedge(f), hull)) t[static_cast<size_t>(k++)] = index[v];
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace apart
