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
#include <optional>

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

// Whether faces f and g meet only at a corner they share by position, not by index: the two
// fans of a pinched vertex split by the `pinches` repair (geometry/repair.h), where the solid
// touches itself at one point. Near the common corner p each triangle is the sector its two edges
// from p span, and each lies within that sector, so they meet only at p exactly when the sectors
// meet only at p: on two planes, when neither sector holds a direction of the planes' common
// line; on one plane, when no ray bounding one lies in the other.
bool meet_only_at_a_shared_corner(const TriangleMesh& mesh, size_t f, size_t g) {
  const auto &tf = mesh.triangles[f], &tg = mesh.triangles[g];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (tf[i] == tg[j] || mesh.vertices[tf[i]] != mesh.vertices[tg[j]]) continue;
      const Vec3& p = mesh.vertices[tf[i]];
      const Vec3 u1 = mesh.vertices[tf[(i + 1) % 3]] - p, v1 = mesh.vertices[tf[(i + 2) % 3]] - p;
      const Vec3 u2 = mesh.vertices[tg[(j + 1) % 3]] - p, v2 = mesh.vertices[tg[(j + 2) % 3]] - p;
      const Vec3 n1 = cross(u1, v1), n2 = cross(u2, v2);
      if (is_zero(n1) || is_zero(n2)) return false;
      auto holds = [](const Vec3& u, const Vec3& v, const Vec3& n, const Vec3& w) {  // w in the closed sector of u, v (w in its plane)
        return dot(cross(u, w), n) >= 0 && dot(cross(w, v), n) >= 0;
      };
      const Vec3 line = cross(n1, n2);
      if (is_zero(line)) {
        // One plane: two convex sectors meet beyond p exactly when a ray bounding one lies in the other.
        if (dot(n1, u2) != 0) return false;
        return !holds(u1, v1, n1, u2) && !holds(u1, v1, n1, v2) && !holds(u2, v2, n2, u1) && !holds(u2, v2, n2, v1);
      }
      for (const Vec3& w : {line, Rational(-1) * line})
        if (holds(u1, v1, n1, w) && holds(u2, v2, n2, w)) return false;
      return true;
    }
  return false;
}

// Two faces with two corners at the same points, by position only (not both by index): lobes of
// a solid touching along a line, split apart by the `pinches` repair. Two triangles on one segment
// meet only on it unless they lie in one plane on the same side of it: on two planes each meets
// the planes' common line, the segment's, in the segment alone.
bool meet_only_along_a_shared_edge(const TriangleMesh& mesh, size_t f, size_t g) {
  const auto &tf = mesh.triangles[f], &tg = mesh.triangles[g];
  std::vector<std::pair<int, int>> shared;
  bool by_index = true;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (mesh.vertices[tf[i]] == mesh.vertices[tg[j]]) shared.emplace_back(i, j), by_index = by_index && tf[i] == tg[j];
  if (shared.size() != 2 || by_index) return false;
  const Vec3 &a = mesh.vertices[tf[shared[0].first]], &b = mesh.vertices[tf[shared[1].first]];
  const Vec3& rf = mesh.vertices[tf[3 - shared[0].first - shared[1].first]];
  const Vec3& rg = mesh.vertices[tg[3 - shared[0].second - shared[1].second]];
  const Vec3 nf = cross(b - a, rf - a), ng = cross(b - a, rg - a);
  if (is_zero(nf) || is_zero(ng)) return false;
  if (dot(nf, rg - a) != 0) return true;  // two planes
  return dot(nf, ng) < 0;                // one plane: opposite sides of the segment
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
  const std::optional<std::pair<size_t, size_t>> first = faces.pairs.empty() ? std::nullopt : std::optional(faces.pairs.front());
  std::erase_if(faces.pairs, [&](const std::pair<size_t, size_t>& fg) {
    return meet_only_at_a_shared_corner(mesh, fg.first, fg.second) || meet_only_along_a_shared_edge(mesh, fg.first, fg.second);
  });
  if (!faces.pairs.empty() && faces.pairs.front() != *first) faces.where_vertex = mesh.triangles[faces.pairs.front().first][0];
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
