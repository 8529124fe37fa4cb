// Self-intersection test of one solid, exact (CGAL Polygon Mesh Processing).
//
// Which faces intersect is decided by CGAL's predicates only. On integer coordinates below 2^53
// (model/integer_coordinates.h: every decimal mesh, scaled by its common denominator, a
// similarity) the points are exact doubles and Epick's exact predicates decide it without
// rational arithmetic; otherwise over Epeck. How each pair touches is decided on the rationals.
#include "geometry/internal/cgal_types.h"
#include "geometry/internal/solid_checks.h"
#include "model/integer_coordinates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <iterator>

namespace apart {
namespace {

using IntegerPoint = CGAL::Epick::Point_3;
using IntegerMesh = CGAL::Surface_mesh<IntegerPoint>;

template <class Point>
CGAL::Surface_mesh<Point> surface_mesh(const TriangleMesh& mesh, auto&& point_of) {
  CGAL::Surface_mesh<Point> out;
  out.reserve(mesh.vertices.size(), 3 * mesh.triangles.size() / 2, mesh.triangles.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) out.add_vertex(point_of(i));
  using V = typename CGAL::Surface_mesh<Point>::Vertex_index;
  for (const auto& t : mesh.triangles) out.add_face(V(t[0]), V(t[1]), V(t[2]));
  return out;
}

// The intersecting face pairs as triangle indices, and the vertex the report names.
struct FacePairs {
  std::vector<std::pair<size_t, size_t>> pairs;
  size_t where_vertex = 0;
};

template <class SurfaceMesh>
FacePairs intersecting_faces(const SurfaceMesh& sm) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<std::pair<typename SurfaceMesh::Face_index, typename SurfaceMesh::Face_index>> found;
  PMP::self_intersections<CGAL::Sequential_tag>(sm, std::back_inserter(found));
  FacePairs out;
  for (const auto& [f, g] : found) out.pairs.push_back({size_t(f), size_t(g)});
  if (!found.empty()) out.where_vertex = size_t(sm.target(sm.halfedge(found.front().first)));
  return out;
}

}  // namespace

cgal::Mesh cgal::to_surface_mesh(const TriangleMesh& mesh) {
  return surface_mesh<Point>(mesh, [&](size_t i) { return to_point(mesh.vertices[i]); });
}

cgal::Mesh cgal::to_solid_surface_mesh(const TriangleMesh& mesh) {
  std::vector<uint32_t> index(mesh.vertices.size(), UINT32_MAX);
  cgal::Mesh out;
  out.reserve(mesh.vertices.size(), 3 * mesh.triangles.size() / 2, mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    for (uint32_t v : t)
      if (index[v] == UINT32_MAX) index[v] = static_cast<uint32_t>(out.add_vertex(to_point(mesh.vertices[v])));
  for (const auto& t : mesh.triangles) out.add_face(Mesh::Vertex_index(index[t[0]]), Mesh::Vertex_index(index[t[1]]), Mesh::Vertex_index(index[t[2]]));
  return out;
}

internal::SelfIntersections internal::self_intersections(const TriangleMesh& mesh) {
  FacePairs faces;
  if (std::optional<IntegerCoordinates> integers = integer_coordinates(mesh.vertices, 53)) {
    const auto& p = integers->points;
    faces = intersecting_faces(surface_mesh<IntegerPoint>(mesh, [&](size_t i) {
      return IntegerPoint(static_cast<double>(p[i][0]), static_cast<double>(p[i][1]), static_cast<double>(p[i][2]));
    }));
  } else {
    faces = intersecting_faces(cgal::to_surface_mesh(mesh));
  }
  SelfIntersections result;
  result.pairs = faces.pairs.size();
  auto corner = [&](size_t face, int k) -> const Vec3& { return mesh.vertices[mesh.triangles[face][k]]; };
  auto normal = [&](size_t face) { return cross(corner(face, 1) - corner(face, 0), corner(face, 2) - corner(face, 0)); };
  for (const auto& [f, g] : faces.pairs) {
    Vec3 nf = normal(f), ng = normal(g);
    bool coplanar = is_zero(cross(nf, ng)) && dot(nf, corner(g, 0) - corner(f, 0)) == 0;
    if (coplanar && dot(nf, ng) < 0) ++result.touching;
  }
  if (!faces.pairs.empty()) result.where = "face near " + approx(mesh.vertices[faces.where_vertex]);
  return result;
}

}  // namespace apart
