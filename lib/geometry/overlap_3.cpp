// Exact interpenetration volume of two solids by corefinement (CGAL PMP over Epeck).
// Corefinement handles coplanar and touching faces exactly, so touching solids give volume 0.
#include "geometry/internal/cgal_types.h"
#include "geometry/internal/solid_checks.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

namespace apart {

internal::SolidOverlap internal::overlap_volume(const TriangleMesh& a, const TriangleMesh& b) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  cgal::Mesh ma = cgal::to_surface_mesh(a), mb = cgal::to_surface_mesh(b), out;
  if (!PMP::corefine_and_compute_intersection(ma, mb, out))
    throw std::runtime_error("corefinement could not build the intersection of two solids");
  SolidOverlap result;
  result.volume = out.number_of_faces() == 0 ? Rational(0) : cgal::to_rational(PMP::volume(out));
  if (result.volume != 0) result.where = "near " + approx(cgal::to_vec(out.point(*out.vertices().begin())));
  return result;
}

}  // namespace apart
