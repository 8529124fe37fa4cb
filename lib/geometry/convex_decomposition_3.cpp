// Exact convex decomposition of a non-convex solid: CGAL Nef polyhedra (its own translation unit:
// the Nef headers are the heaviest in the project). CGAL reports failed preconditions as
// exceptions, which convex_pieces() turns into an error naming the part.
#include "geometry/convex_pieces.h"
#include "geometry/internal/cgal_types.h"
#include "geometry/internal/solid_checks.h"
#include "model/check_topology.h"

#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/convex_decomposition_3.h>

namespace apart {

std::vector<ConvexPiece> decompose_solid(const TriangleMesh& mesh) {
  using Nef = CGAL::Nef_polyhedron_3<cgal::Kernel>;
  // CGAL's Nef construction has preconditions it does not check in release builds (a flipped
  // face crashed it): refuse what is not a closed, outward, non-self-intersecting solid.
  if (Findings defects = check_mesh_topology(mesh); !defects.empty())
    throw std::invalid_argument(std::string("the solid is not sound: ") + to_string(defects.front().defect));
  if (internal::self_intersections(mesh).pairs > 0) throw std::invalid_argument("the solid intersects itself");
  cgal::Mesh sm = cgal::to_solid_surface_mesh(mesh);
  Nef nef(sm);
  CGAL::convex_decomposition_3(nef);
  std::vector<ConvexPiece> pieces;
  // Volume 0 is the outer volume; the others marked as inside are the convex pieces.
  auto volume = nef.volumes_begin();
  for (++volume; volume != nef.volumes_end(); ++volume) {
    if (!volume->mark()) continue;
    CGAL::Polyhedron_3<cgal::Kernel> piece;
    nef.convert_inner_shell_to_polyhedron(volume->shells_begin(), piece);
    ConvexPiece out;
    for (auto v = piece.vertices_begin(); v != piece.vertices_end(); ++v) out.vertices.push_back(cgal::to_vec(v->point()));
    if (!out.vertices.empty()) pieces.push_back(std::move(out));
  }
  if (pieces.empty()) throw std::runtime_error("no convex piece found");
  return pieces;
}

}  // namespace apart
