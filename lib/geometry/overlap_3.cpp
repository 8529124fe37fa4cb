// Exact interpenetration volume of two solids by corefinement (CGAL PMP over Epeck).
// Corefinement handles coplanar and touching faces exactly, so touching solids give volume 0.
// Where its output would not be a manifold (corefinement then refuses), Nef polyhedra decide.
#include "geometry/internal/cgal_types.h"
#include "geometry/internal/solid_checks.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <mutex>

namespace apart {

std::optional<internal::SolidOverlap> internal::overlap_volume_corefined(const TriangleMesh& a, const TriangleMesh& b) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  cgal::Mesh ma = cgal::to_solid_surface_mesh(a), mb = cgal::to_solid_surface_mesh(b), out;
  if (!PMP::corefine_and_compute_intersection(ma, mb, out)) return std::nullopt;
  SolidOverlap result;
  result.volume = out.number_of_faces() == 0 ? Rational(0) : cgal::to_rational(PMP::volume(out));
  if (result.volume != 0) result.where = "near " + approx(cgal::to_vec(out.point(*out.vertices().begin())));
  return result;
}

internal::SolidOverlap internal::overlap_volume(const TriangleMesh& a, const TriangleMesh& b) {
  if (separated_by_a_face_plane(a, b)) return {};  // touching at most: no corefinement needed
  if (auto corefined = overlap_volume_corefined(a, b)) return *corefined;
  // The check runs part pairs on several threads; Nef polyhedra, rare here, one at a time
  // (CGAL does not promise that Nef_3's construction is safe to run concurrently).
  static std::mutex nef_one_at_a_time;
  std::lock_guard lock(nef_one_at_a_time);
  return overlap_volume_nef(a, b);
}

}  // namespace apart
