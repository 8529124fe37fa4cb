// Exact convex decomposition of a non-convex solid: CGAL Nef polyhedra (its own translation unit:
// the Nef headers are the heaviest in the project). CGAL reports failed preconditions as
// exceptions, which convex_pieces() turns into an error naming the part.
#include "geometry/convex_pieces.h"
#include "geometry/internal/cgal_types.h"
#include "geometry/internal/solid_checks.h"
#include "core/union_find.h"
#include "model/check_topology.h"
#include "model/mesh.h"

#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/convex_decomposition_3.h>

#include <array>
#include <map>
#include <optional>

namespace apart {

std::vector<ConvexPiece> decompose_solid(const TriangleMesh& mesh) {
  using Nef = CGAL::Nef_polyhedron_3<cgal::Kernel>;
  // CGAL's Nef construction has preconditions it does not check in release builds (a flipped
  // face crashed it): refuse what is not a closed, outward, non-self-intersecting solid.
  if (Findings defects = check_mesh_topology(mesh); !defects.empty())
    throw std::invalid_argument(std::string("the solid is not sound: ") + to_string(defects.front().defect));
  if (internal::self_intersections(mesh).pairs > 0) throw std::invalid_argument("the solid intersects itself");
  // A solid with a cavity is an outer shell and inner shells facing into the cavity. Built from
  // all shells at once, the Nef polyhedron counted the cavity as material (issue 34: a ball in a
  // hollow shell was refused as overlapping it): each connected shell is built alone, the outer
  // ones (positive volume) joined, the cavities (negative volume, turned outward) taken away.
  UnionFind shells(mesh.vertices.size());
  for (const auto& t : mesh.triangles) shells.join(t[0], t[1]), shells.join(t[0], t[2]);
  std::map<size_t, TriangleMesh> components;
  std::map<size_t, std::map<uint32_t, uint32_t>> renumbered;
  for (const auto& t : mesh.triangles) {
    const size_t c = shells.find(t[0]);
    TriangleMesh& m = components[c];
    std::array<uint32_t, 3> local{};
    for (size_t k = 0; k < 3; ++k) {
      auto [it, added] = renumbered[c].emplace(t[k], static_cast<uint32_t>(m.vertices.size()));
      if (added) m.vertices.push_back(mesh.vertices[t[k]]);
      local[k] = it->second;
    }
    m.triangles.push_back(local);
  }
  std::optional<Nef> nef;
  std::vector<TriangleMesh> cavities;
  for (auto& [root, shell] : components) {
    if (six_signed_volume(shell) < 0) {
      for (auto& t : shell.triangles) std::swap(t[1], t[2]);
      cavities.push_back(std::move(shell));
      continue;
    }
    cgal::Mesh sm = cgal::to_solid_surface_mesh(shell);
    Nef part(sm);
    nef = nef ? *nef + part : part;
  }
  if (!nef) throw std::invalid_argument("the solid has no outer shell");
  for (const TriangleMesh& cavity : cavities) {
    cgal::Mesh sm = cgal::to_solid_surface_mesh(cavity);
    *nef -= Nef(sm);
  }
  CGAL::convex_decomposition_3(*nef);
  Nef& decomposed = *nef;
  std::vector<ConvexPiece> pieces;
  // Volume 0 is the outer volume; the others marked as inside are the convex pieces.
  auto volume = decomposed.volumes_begin();
  for (++volume; volume != decomposed.volumes_end(); ++volume) {
    if (!volume->mark()) continue;
    CGAL::Polyhedron_3<cgal::Kernel> piece;
    decomposed.convert_inner_shell_to_polyhedron(volume->shells_begin(), piece);
    ConvexPiece out;
    for (auto v = piece.vertices_begin(); v != piece.vertices_end(); ++v) out.vertices.push_back(cgal::to_vec(v->point()));
    if (!out.vertices.empty()) pieces.push_back(std::move(out));
  }
  if (pieces.empty()) throw std::runtime_error("no convex piece found");
  return pieces;
}

}  // namespace apart
