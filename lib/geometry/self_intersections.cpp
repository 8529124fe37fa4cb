// Self-intersection test of one solid, exact (CGAL Polygon Mesh Processing over Epeck).
#include "geometry/internal/cgal_types.h"
#include "geometry/internal/solid_checks.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <iterator>

namespace apart {

cgal::Mesh cgal::to_surface_mesh(const TriangleMesh& mesh) {
  Mesh out;
  std::vector<Mesh::Vertex_index> vertices;
  vertices.reserve(mesh.vertices.size());
  for (const Vec3& p : mesh.vertices) vertices.push_back(out.add_vertex(to_point(p)));
  for (const auto& t : mesh.triangles) out.add_face(vertices[t[0]], vertices[t[1]], vertices[t[2]]);
  return out;
}

internal::SelfIntersections internal::self_intersections(const TriangleMesh& mesh) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  cgal::Mesh sm = cgal::to_surface_mesh(mesh);
  std::vector<std::pair<cgal::Mesh::Face_index, cgal::Mesh::Face_index>> pairs;
  PMP::self_intersections<CGAL::Sequential_tag>(sm, std::back_inserter(pairs));
  SelfIntersections result;
  result.pairs = pairs.size();
  auto normal = [&](cgal::Mesh::Face_index f) {
    auto h = sm.halfedge(f);
    const auto &a = sm.point(sm.source(h)), &b = sm.point(sm.target(h)), &c = sm.point(sm.target(sm.next(h)));
    return CGAL::cross_product(b - a, c - a);
  };
  for (const auto& [f, g] : pairs) {
    auto h = sm.halfedge(g);
    auto nf = normal(f), ng = normal(g);
    bool coplanar = CGAL::coplanar(sm.point(sm.source(sm.halfedge(f))), sm.point(sm.target(sm.halfedge(f))),
                                   sm.point(sm.target(sm.next(sm.halfedge(f)))), sm.point(sm.source(h))) &&
                    CGAL::cross_product(nf, ng) == CGAL::NULL_VECTOR;
    if (coplanar && nf * ng < 0) ++result.touching;
  }
  if (!pairs.empty()) {
    auto h = sm.halfedge(pairs.front().first);
    result.where = "face near " + approx(cgal::to_vec(sm.point(sm.target(h))));
  }
  return result;
}

}  // namespace apart
