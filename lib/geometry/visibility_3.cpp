// Exact visibility from the six axis views: CGAL's constrained Delaunay triangulation with exact
// intersections (Epeck) cuts each view plane by the projected piece edges; each triangle's
// centroid is tested against every piece's depth interval along the view line.
#include "geometry/visibility.h"

#include "geometry/blocking_cone.h"
#include "geometry/convex_pieces.h"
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
  std::vector<std::pair<Vec3, Rational>> planes;  // inside: n . x <= offset
};

// The largest s with `origin + s e_axis` in the piece, if the line meets it.
std::optional<Rational> far_end(const Piece& piece, const Vec3& origin, int axis) {
  std::optional<Rational> lo, hi;
  for (const auto& [n, offset] : piece.planes) {
    Rational a = n[axis], b = offset - dot(n, origin);  // a s <= b
    if (a == 0) {
      if (b < 0) return std::nullopt;
    } else if (a > 0) {
      Rational t = b / a;
      if (!hi || t < *hi) hi = t;
    } else {
      Rational t = b / a;
      if (!lo || t > *lo) lo = t;
    }
  }
  if (lo && hi && *lo > *hi) return std::nullopt;
  return hi;
}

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
      for (const auto& t : piece.hull.triangles) {
        const Vec3 &a = piece.hull.vertices[t[0]], &b = piece.hull.vertices[t[1]], &c2 = piece.hull.vertices[t[2]];
        Vec3 n = primitive(cross(b - a, c2 - a));
        piece.planes.push_back({n, dot(n, a)});
      }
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
      // The frontmost part from each side: the largest far end (view from the + side) and the
      // smallest near end (the - side), found as the far end of the mirrored line.
      std::optional<Rational> best_plus, best_minus;
      std::optional<size_t> plus, minus;
      for (const Piece& piece : pieces) {
        if (auto s = far_end(piece, origin, axis); s && (!best_plus || *s > *best_plus)) best_plus = s, plus = piece.part;
        // near end = -(far end along -axis): reuse far_end on the mirrored planes
        std::optional<Rational> lo;
        bool empty = false;
        for (const auto& [n, offset] : piece.planes) {
          Rational a = n[axis], b = offset - dot(n, origin);
          if (a == 0) empty |= b < 0;
          else if (a < 0 && (!lo || b / a > *lo)) lo = b / a;
        }
        if (!empty && far_end(piece, origin, axis) && lo && (!best_minus || *lo < *best_minus)) best_minus = lo, minus = piece.part;
      }
      if (plus) out.visible[*plus][2 * axis] = true;
      if (minus) out.visible[*minus][2 * axis + 1] = true;
    }
  }
  return out;
}

}  // namespace apart
