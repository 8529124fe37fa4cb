// The exact blocking cone of a pair of convex pieces (DESIGN.md, geometry).
//
// For an obstacle piece A and a moving piece B, translating B by t*d collides with A for some
// t > 0 exactly when the ray {t*d : t > 0} meets the interior of M = A + (-B). M is convex, so
// the directions that collide form the open cone {d : n.d < 0 for every outward normal n of the
// facets of conv(M + {0}) through the origin}: the cone spanned by M when the origin is outside
// (global blocking), the tangent cone of M at the origin when it is on the boundary (a contact:
// a half-space for a face contact, a wedge for an edge contact). The origin inside M means the
// pieces overlap. In 2D the same holds with polygons (normals with z = 0).
#pragma once

#include "geometry/convex_pieces.h"

#include <array>
#include <cstdint>
#include <vector>

namespace apart {

enum class PieceRelation { separate, touching, overlapping };

struct BlockingCone {
  PieceRelation relation = PieceRelation::separate;
  std::vector<Vec3> normals;  // primitive integer vectors; the cone is {d : n.d < 0 for all n}
  // 3D, where the origin is a vertex of conv(M + {0}) (then the cone is pointed): the hull's
  // vertices next to the origin, primitive, whose positive hull is the cone's closure (its
  // tangent cone there). Empty otherwise (a contact along an edge or a face, a 2D cone).
  std::vector<Vec3> rays;
  // The 64-bit paths (small integer coordinates) fill these instead of normals and rays: the
  // engine masks most cones of a piece pair at once (masked_cones), and those never need
  // rationals. `expand` moves them into normals and rays.
  bool compact = false;
  std::vector<std::array<int64_t, 3>> small_normals, small_rays;
  void expand();
  size_t normal_count() const { return compact ? small_normals.size() : normals.size(); }
  bool contains(const Vec3& d) const;
};

BlockingCone blocking_cone_3(const ConvexPiece& obstacle, const ConvexPiece& moving);

// A piece's vertices as 64-bit integers over one denominator, computed once per piece for the
// many pairs it is in (denominator 0: they do not fit, the exact rational path is taken).
struct IntegerPiece {
  int64_t denominator = 0;
  std::vector<std::array<int64_t, 3>> points;
};
IntegerPiece integer_piece(const ConvexPiece& piece);
// The same cone as above, given both pieces' integer forms.
BlockingCone blocking_cone_3(const ConvexPiece& obstacle, const ConvexPiece& moving, const IntegerPiece& obstacle_integers,
                             const IntegerPiece& moving_integers);
// The same, `compact` where the 64-bit paths computed it (the cone engine's form).
BlockingCone blocking_cone_3_compact(const ConvexPiece& obstacle, const ConvexPiece& moving, const IntegerPiece& obstacle_integers,
                                     const IntegerPiece& moving_integers);
// The reference the fast paths are checked against (tests): the exact 3D hull of all vertex
// differences and the origin, over rationals (CGAL's exact predicates on doubles where every
// difference is one).
BlockingCone blocking_cone_3_from_hull(const ConvexPiece& obstacle, const ConvexPiece& moving);
BlockingCone blocking_cone_2(const ConvexPiece& obstacle, const ConvexPiece& moving);

// The exact convex hull of points as a closed outward triangle mesh (a convex piece's solid).
TriangleMesh convex_hull_mesh(const std::vector<Vec3>& points);

}  // namespace apart
