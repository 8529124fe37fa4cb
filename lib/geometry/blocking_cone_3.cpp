// The 3D blocking cone from the exact convex hull of the pairwise vertex differences and the
// origin (CGAL convex_hull_3 over Epeck, or over Epick's exact predicates when every coordinate
// is a double; NOTES-GEOMETRY.md: minkowski_sum_3 is not used). Normals are exact rationals.
#include "geometry/blocking_cone.h"
#include "geometry/internal/cgal_types.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <map>
#include <tuple>

namespace apart {

namespace {

// The cone from the hull's facets given by their corners (exact): facets through the origin
// give the normals; the origin strictly inside every facet's plane means overlap.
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

}  // namespace

BlockingCone blocking_cone_3(const ConvexPiece& obstacle, const ConvexPiece& moving) {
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
    for (auto v : hull.vertices()) origin_is_vertex = origin_is_vertex || hull.point(v) == IK::Point_3(0, 0, 0);
    return cone_from_hull(hull, origin_in_differences, origin_is_vertex, [&](auto f) {
      auto h = hull.halfedge(f);
      return std::tuple<const Vec3&, const Vec3&, const Vec3&>(exact(hull.point(hull.source(h))), exact(hull.point(hull.target(h))),
                                                               exact(hull.point(hull.target(hull.next(h)))));
    });
  }
  std::vector<cgal::Point> points;
  for (const Vec3& d : differences) points.push_back(cgal::to_point(d));
  cgal::Mesh hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  const cgal::Point origin(CGAL::ORIGIN);
  bool origin_is_vertex = false;
  for (auto v : hull.vertices()) origin_is_vertex = origin_is_vertex || hull.point(v) == origin;
  return cone_from_hull(hull, origin_in_differences, origin_is_vertex, [&](auto f) {
    auto h = hull.halfedge(f);
    return std::tuple<Vec3, Vec3, Vec3>(cgal::to_vec(hull.point(hull.source(h))), cgal::to_vec(hull.point(hull.target(h))),
                                        cgal::to_vec(hull.point(hull.target(hull.next(h)))));
  });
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
