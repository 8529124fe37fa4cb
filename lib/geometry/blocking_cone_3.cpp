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

// Points whose every coordinate is a double: the hull's combinatorics from CGAL's exact
// predicates on doubles (Epick), much lighter than the lazy exact kernel; each hull vertex is an
// input point, found again (the first at those coordinates) for its exact rational value.
using IK = CGAL::Epick;
struct DoubleHull {
  explicit DoubleHull(const std::vector<Vec3>& points) {
    std::vector<IK::Point_3> input;
    for (size_t k = 0; k < points.size(); ++k) {
      std::array<double, 3> c{points[k].x.get_d(), points[k].y.get_d(), points[k].z.get_d()};
      if (index.emplace(c, k).second) input.emplace_back(c[0], c[1], c[2]);
    }
    CGAL::convex_hull_3(input.begin(), input.end(), mesh);
  }
  size_t input_at(const IK::Point_3& p) const { return index.at({p.x(), p.y(), p.z()}); }
  CGAL::Surface_mesh<IK::Point_3> mesh;
  std::map<std::array<double, 3>, size_t> index;
};

constexpr int64_t kSmallLimit = int64_t(1) << 26;
using P = std::array<int64_t, 3>;
using I = __int128;

I det(const P& u, const P& v, const P& w) {  // u . (v x w); below 3 * 2^82 for coordinates below 2^27
  const I x = I(v[1]) * w[2] - I(v[2]) * w[1], y = I(v[2]) * w[0] - I(v[0]) * w[2], z = I(v[0]) * w[1] - I(v[1]) * w[0];
  return u[0] * x + u[1] * y + u[2] * z;
}
std::array<I, 3> cross(const P& u, const P& v) {
  return {I(u[1]) * v[2] - I(u[2]) * v[1], I(u[2]) * v[0] - I(u[0]) * v[2], I(u[0]) * v[1] - I(u[1]) * v[0]};
}
bool parallel(const P& u, const P& v) {
  const auto c = cross(u, v);
  return c[0] == 0 && c[1] == 0 && c[2] == 0;
}
P primitive_small(std::array<I, 3> v) {  // below 2^63 in magnitude
  I g = 0;
  for (I c : v)
    for (I x = c < 0 ? -c : c; x != 0;) {
      I t = g % x;
      g = x, x = t;
    }
  if (g > 1)
    for (I& c : v) c /= g;
  return {static_cast<int64_t>(v[0]), static_cast<int64_t>(v[1]), static_cast<int64_t>(v[2])};
}

// Strictly separated pieces, found in linear time: h, the difference of the two bounding boxes'
// centres, with h . a > h . b for every vertex a of the obstacle and b of the moving piece. Then
// every difference a - b lies in the open half-space h . x > 0, the origin is a vertex of the
// hull, and the cone is the positive hull of the differences: its extreme rays are the convex
// hull of their central projections on h . x = 1. That hull is Andrew's monotone chain in two
// coordinates of the projection independent of h (compared by cross-multiplying, h . x below
// 2^57, products below 2^86), its turns the signs of 3x3 determinants, which are the projected
// points' orientation up to one sign for all (positive scale factors; either sign gives the
// hull, traversed one way or the other). No 3D hull of hundreds of points, no rational
// arithmetic. nullopt where the test fails (touching or interleaved pieces): the hull decides.
std::optional<BlockingCone> separated_cone(const std::vector<P>& a, const std::vector<P>& b) {
  auto box_centre = [](const std::vector<P>& points) {  // twice the centre of the bounding box
    P lo = points[0], hi = points[0];
    for (const P& p : points)
      for (size_t c = 0; c < 3; ++c) lo[c] = std::min(lo[c], p[c]), hi[c] = std::max(hi[c], p[c]);
    return P{lo[0] + hi[0], lo[1] + hi[1], lo[2] + hi[2]};
  };
  const P ca = box_centre(a), cb = box_centre(b), h{ca[0] - cb[0], ca[1] - cb[1], ca[2] - cb[2]};  // below 2^28
  auto along = [&](const P& p) { return I(h[0]) * p[0] + I(h[1]) * p[1] + I(h[2]) * p[2]; };
  I lowest_a = along(a[0]), highest_b = along(b[0]);
  for (const P& p : a) lowest_a = std::min(lowest_a, along(p));
  for (const P& q : b) highest_b = std::max(highest_b, along(q));
  if (!(lowest_a > highest_b)) return std::nullopt;
  struct Difference {
    P d;
    I height;  // h . d > 0
  };
  std::vector<Difference> d;
  d.reserve(a.size() * b.size());
  for (const P& p : a)
    for (const P& q : b) {
      const P x{p[0] - q[0], p[1] - q[1], p[2] - q[2]};
      d.push_back({x, along(x)});
    }
  size_t k = 0;
  for (size_t c = 1; c < 3; ++c)
    if ((h[c] < 0 ? -h[c] : h[c]) > (h[k] < 0 ? -h[k] : h[k])) k = c;
  const size_t g1 = (k + 1) % 3, g2 = (k + 2) % 3;
  std::sort(d.begin(), d.end(), [&](const Difference& u, const Difference& v) {
    const I x = I(u.d[g1]) * v.height - I(v.d[g1]) * u.height;
    return x != 0 ? x < 0 : I(u.d[g2]) * v.height - I(v.d[g2]) * u.height < 0;
  });
  // Lower chain left to right, upper chain back; a turn that is not strict pops (collinear and
  // repeated projections go).
  std::vector<const P*> hull;
  hull.reserve(2 * d.size());
  auto chain = [&](auto first, auto last, size_t floor) {
    for (auto it = first; it != last; ++it) {
      while (hull.size() >= floor + 2 && det(*hull[hull.size() - 2], *hull.back(), it->d) <= 0) hull.pop_back();
      hull.push_back(&it->d);
    }
  };
  chain(d.begin(), d.end(), 0);
  const size_t lower = hull.size();
  chain(d.rbegin() + 1, d.rend(), lower - 1);
  hull.pop_back();  // the first point again
  if (hull.size() < 3) return std::nullopt;  // a flat cone: not from two solids
  BlockingCone cone;
  cone.compact = true;
  for (size_t i = 0; i < hull.size(); ++i) {
    const P& e = *hull[i];
    const P& f = *hull[(i + 1) % hull.size()];
    cone.small_normals.push_back(primitive_small(cross(f, e)));  // counter-clockwise turns: (e x f) . x >= 0 for every x
    cone.small_rays.push_back(primitive_small({e[0], e[1], e[2]}));
  }
  return cone;
}

// Small coordinates: every vertex coordinate of both pieces times their common denominator is an
// integer below 2^26 in magnitude (the cone does not change when both pieces are scaled alike).
// Then differences are integers below 2^27, exact as doubles for the hull's predicates, and a
// facet normal (a cross product of two differences of them, below 2^57) and its side of the
// origin (below 2^86) are exact in 128 bits: no rational arithmetic at all. The common case for
// modelled parts (integer or simple fractional coordinates).
std::optional<BlockingCone> small_integer_cone(const IntegerPiece& obstacle, const IntegerPiece& moving) {
  if (obstacle.denominator == 0 || moving.denominator == 0 || obstacle.points.empty() || moving.points.empty()) return std::nullopt;
  const int64_t common = std::lcm(obstacle.denominator, moving.denominator);  // both below 2^26
  auto scaled = [&](const IntegerPiece& piece, std::vector<P>& out) {
    const int64_t factor = common / piece.denominator;
    for (const P& v : piece.points) {
      P p;
      for (size_t c = 0; c < 3; ++c) {
        p[c] = v[c] * factor;
        if ((p[c] < 0 ? -p[c] : p[c]) >= kSmallLimit) return false;
      }
      out.push_back(p);
    }
    return true;
  };
  std::vector<P> a, b;
  if (!scaled(obstacle, a) || !scaled(moving, b)) return std::nullopt;
  if (auto cone = separated_cone(a, b)) return cone;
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
  cone.compact = true;
  bool inside = true, origin_is_vertex = false;
  for (auto v : hull.vertices())
    if (hull.point(v) == IK::Point_3(0, 0, 0)) {
      origin_is_vertex = true;
      for (auto w : CGAL::vertices_around_target(hull.halfedge(v), hull)) {
        const IK::Point_3& p = hull.point(w);
        int64_t r[3] = {static_cast<int64_t>(p.x()), static_cast<int64_t>(p.y()), static_cast<int64_t>(p.z())}, g = 0;
        for (int64_t c : r) g = std::gcd(g, c < 0 ? -c : c);
        cone.small_rays.push_back({r[0] / g, r[1] / g, r[2] / g});
      }
    }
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
    const P unique{static_cast<int64_t>(n[0] / g), static_cast<int64_t>(n[1] / g), static_cast<int64_t>(n[2] / g)};
    if (std::find(cone.small_normals.begin(), cone.small_normals.end(), unique) == cone.small_normals.end()) cone.small_normals.push_back(unique);
  }
  if (inside) cone.relation = PieceRelation::overlapping;
  else if (origin_in_differences || !origin_is_vertex) cone.relation = PieceRelation::touching;
  if (inside) cone.small_rays.clear();
  return cone;
}

}  // namespace

IntegerPiece integer_piece(const ConvexPiece& piece) {
  mpz_class denominator = 1;
  for (const Vec3& v : piece.vertices)
    for (int c = 0; c < 3; ++c) mpz_lcm(denominator.get_mpz_t(), denominator.get_mpz_t(), v[c].get_den_mpz_t());
  IntegerPiece out;
  if (denominator >= kSmallLimit) return out;
  for (const Vec3& v : piece.vertices) {
    P p;
    for (int c = 0; c < 3; ++c) {
      mpz_class x = v[c].get_num() * (denominator / v[c].get_den());
      if (abs(x) >= kSmallLimit) return IntegerPiece{};
      p[static_cast<size_t>(c)] = x.get_si();
    }
    out.points.push_back(p);
  }
  out.denominator = denominator.get_si();
  return out;
}

BlockingCone blocking_cone_3(const ConvexPiece& obstacle, const ConvexPiece& moving) {
  return blocking_cone_3(obstacle, moving, integer_piece(obstacle), integer_piece(moving));
}

BlockingCone blocking_cone_3(const ConvexPiece& obstacle, const ConvexPiece& moving, const IntegerPiece& obstacle_integers,
                             const IntegerPiece& moving_integers) {
  BlockingCone cone = blocking_cone_3_compact(obstacle, moving, obstacle_integers, moving_integers);
  cone.expand();
  return cone;
}

BlockingCone blocking_cone_3_compact(const ConvexPiece& obstacle, const ConvexPiece& moving, const IntegerPiece& obstacle_integers,
                                     const IntegerPiece& moving_integers) {
  if (auto cone = small_integer_cone(obstacle_integers, moving_integers)) return *cone;
  return blocking_cone_3_from_hull(obstacle, moving);
}

BlockingCone blocking_cone_3_from_hull(const ConvexPiece& obstacle, const ConvexPiece& moving) {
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
    // Every coordinate is a double (DoubleHull); the corners are looked up again as exact
    // rationals for the normals.
    const DoubleHull double_hull(differences);
    const auto& hull = double_hull.mesh;
    auto exact = [&](const IK::Point_3& p) -> const Vec3& { return differences[double_hull.input_at(p)]; };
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
  if (std::all_of(points.begin(), points.end(), [](const Vec3& p) { return is_double(p.x) && is_double(p.y) && is_double(p.z); })) {
    const DoubleHull double_hull(points);
    const auto& hull = double_hull.mesh;
    TriangleMesh out;
    std::map<CGAL::Surface_mesh<IK::Point_3>::Vertex_index, uint32_t> vertex;
    for (auto v : hull.vertices()) {
      vertex[v] = static_cast<uint32_t>(out.vertices.size());
      out.vertices.push_back(points[double_hull.input_at(hull.point(v))]);
    }
    for (auto f : hull.faces()) {
      std::array<uint32_t, 3> t{};
      size_t k = 0;
      for (auto v : CGAL::vertices_around_face(hull.halfedge(f), hull)) t[k++] = vertex[v];
      out.triangles.push_back(t);
    }
    return out;
  }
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
