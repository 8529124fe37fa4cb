// The 3D blocking cone from the exact convex hull of the pairwise vertex differences and the
// origin (CGAL convex_hull_3 over Epeck; NOTES-GEOMETRY.md: minkowski_sum_3 is not used).
#include "geometry/blocking_cone.h"
#include "geometry/internal/cgal_types.h"

#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <map>

namespace apart {

BlockingCone blocking_cone_3(const ConvexPiece& obstacle, const ConvexPiece& moving) {
  std::vector<cgal::Point> points{cgal::Point(CGAL::ORIGIN)};
  bool origin_in_differences = false;
  std::vector<Vec3> seen;
  for (const Vec3& a : obstacle.vertices)
    for (const Vec3& b : moving.vertices) {
      Vec3 d = a - b;
      origin_in_differences = origin_in_differences || is_zero(d);
      points.push_back(cgal::to_point(d));
    }
  cgal::Mesh hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  BlockingCone cone;
  const cgal::Point origin(CGAL::ORIGIN);
  bool origin_is_vertex = false, inside = true;
  for (auto v : hull.vertices()) origin_is_vertex = origin_is_vertex || hull.point(v) == origin;
  for (auto f : hull.faces()) {
    auto h = hull.halfedge(f);
    const cgal::Point &p = hull.point(hull.source(h)), &q = hull.point(hull.target(h)),
                      &r = hull.point(hull.target(hull.next(h)));
    auto normal = CGAL::cross_product(q - p, r - p);  // outward: hull faces are counter-clockwise from outside
    auto side = normal * (origin - p);
    if (side >= 0) inside = false;
    if (side == 0) {
      Vec3 n{cgal::to_rational(normal.x()), cgal::to_rational(normal.y()), cgal::to_rational(normal.z())};
      Vec3 unique = primitive(n);
      if (std::find(cone.normals.begin(), cone.normals.end(), unique) == cone.normals.end()) cone.normals.push_back(unique);
    }
  }
  if (inside) cone.relation = PieceRelation::overlapping;
  else if (origin_in_differences || !origin_is_vertex) cone.relation = PieceRelation::touching;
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
