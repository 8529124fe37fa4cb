// The exact overlap volume of two solids by Nef polyhedra, where corefinement refuses (its output
// would be non-manifold: solids touching along an edge or a vertex inside the overlap, coplanar
// sheets, as real CAD exports have). Nef polyhedra represent every such set exactly; the volume is
// summed from the boundary facets of the intersection's regularised interior. Its own translation
// unit: the Nef headers are the heaviest in the project.
#include "geometry/internal/cgal_types.h"
#include "geometry/internal/solid_checks.h"

#include <CGAL/Nef_polyhedron_3.h>

#include <optional>

namespace apart {

internal::SolidOverlap internal::overlap_volume_nef(const TriangleMesh& a, const TriangleMesh& b) {
  using Nef = CGAL::Nef_polyhedron_3<cgal::Kernel>;
  cgal::Mesh ma = cgal::to_solid_surface_mesh(a), mb = cgal::to_solid_surface_mesh(b);
  Nef na(ma), nb(mb);
  // The closure of the interior: faces, edges and points the solids merely share drop out.
  Nef inside = (na * nb).regularization();
  SolidOverlap result;
  result.volume = 0;
  if (inside.is_empty()) return result;
  // Divergence theorem over the facets between the marked (inside) and unmarked volumes: each
  // facet has two halffacets, one per side; the one whose volume is marked is oriented alike for
  // all of them, so |sum of the fans' signed volumes| is the volume, cavities subtracted. Each
  // facet cycle (outer boundary and holes, oriented by the halffacet) is a fan from its first
  // vertex: signed terms make the fan right for non-convex cycles too.
  Rational six_volume = 0;
  std::optional<Vec3> first;
  for (auto f = inside.halffacets_begin(); f != inside.halffacets_end(); ++f) {
    if (!f->incident_volume()->mark()) continue;
    for (auto cycle = f->facet_cycles_begin(); cycle != f->facet_cycles_end(); ++cycle) {
      if (!cycle.is_shalfedge()) continue;  // an isolated loop bounds no area
      std::vector<Vec3> corners;
      const Nef::SHalfedge_const_handle start = cycle;
      Nef::SHalfedge_around_facet_const_circulator around(start), end(around);
      CGAL_For_all(around, end) corners.push_back(cgal::to_vec(around->source()->source()->point()));
      if (!first && !corners.empty()) first = corners.front();
      for (size_t k = 1; k + 1 < corners.size(); ++k) six_volume += dot(corners[0], cross(corners[k], corners[k + 1]));
    }
  }
  result.volume = (six_volume < 0 ? -six_volume : six_volume) / 6;
  if (result.volume != 0 && first) result.where = "near " + approx(*first);
  return result;
}

}  // namespace apart
