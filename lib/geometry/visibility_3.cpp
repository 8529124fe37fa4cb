// Exact visibility from the six axis views: CGAL's constrained Delaunay triangulation with exact
// intersections (Epeck) cuts each view plane by the projected piece edges; each triangle's
// centroid is tested against every piece's depth interval along the view line.
#include "geometry/visibility.h"

#include "geometry/blocking_cone.h"
#include "geometry/convex_pieces.h"
#include "geometry/half_spaces.h"
#include "geometry/internal/cgal_types.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>

#include <optional>
#include <stdexcept>

namespace apart {
namespace {

using K = cgal::Kernel;
using Tds = CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_2<K>, CGAL::Constrained_triangulation_face_base_2<K>>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_intersections_tag>;

struct Piece {
  size_t part;
  TriangleMesh hull;
  std::vector<HalfSpace> planes;
};

}  // namespace

bool AxisVisibility::hidden(size_t part) const {
  for (bool v : visible[part])
    if (v) return false;
  return true;
}

AxisVisibility axis_visibility(const Assembly& assembly) {
  if (assembly.dimension != 3) throw std::invalid_argument("axis visibility is computed for 3D assemblies");
  std::vector<Piece> pieces;
  for (size_t p = 0; p < assembly.parts.size(); ++p)
    for (const ConvexPiece& c : convex_pieces(assembly.parts[p], 3, assembly.source)) {
      Piece piece{p, convex_hull_mesh(c.vertices), {}};
      piece.planes = hull_half_spaces(piece.hull);
      pieces.push_back(std::move(piece));
    }
  AxisVisibility out;
  out.visible.assign(assembly.parts.size(), {false, false, false, false, false, false});
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // the view plane's coordinates
    Cdt cdt;
    for (const Piece& piece : pieces)
      for (const auto& t : piece.hull.triangles)
        for (int e = 0; e < 3; ++e) {
          const Vec3 &a = piece.hull.vertices[t[e]], &b = piece.hull.vertices[t[(e + 1) % 3]];
          K::Point_2 pa(cgal::to_ft(a[u]), cgal::to_ft(a[v])), pb(cgal::to_ft(b[u]), cgal::to_ft(b[v]));
          if (pa != pb) cdt.insert_constraint(pa, pb);
        }
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      K::Point_2 c = CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
      Vec3 origin;
      origin[u] = cgal::to_rational(c.x()), origin[v] = cgal::to_rational(c.y());
      // The frontmost part from each side: the largest far end of the piece along the view line
      // (the viewer on the + side), and the smallest near end (the - side).
      Vec3 d;
      d[axis] = 1;
      std::optional<Rational> best_plus, best_minus;
      std::optional<size_t> plus, minus;
      for (const Piece& piece : pieces) {
        LineInterval i = line_interval(piece.planes, origin, d, false);
        if (i.empty) continue;  // a bounded piece always has both ends where the line meets it
        if (!best_plus || *i.hi > *best_plus) best_plus = i.hi, plus = piece.part;
        if (!best_minus || *i.lo < *best_minus) best_minus = i.lo, minus = piece.part;
      }
      if (plus) out.visible[*plus][2 * axis] = true;
      if (minus) out.visible[*minus][2 * axis + 1] = true;
    }
  }
  return out;
}

}  // namespace apart
