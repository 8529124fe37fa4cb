// Convex pieces of a part: the input of the cone engine. A part is the union of its pieces.
//
// Pieces come from the file when a part is declared as `pieces`; a solid that is convex is its own
// piece; a non-convex 3D solid is decomposed exactly (CGAL's convex_decomposition_3 on a Nef
// polyhedron, guarded: a failure names the part); a non-convex 2D polygon is split into the
// triangles of an exact ear-clipping triangulation.
#pragma once

#include "model/assembly.h"

#include <vector>

namespace apart {

struct ConvexPiece {
  std::vector<Vec3> vertices;  // 2D pieces have z = 0
};

// Throws InputError naming the part when a decomposition fails.
std::vector<ConvexPiece> convex_pieces(const Part& part, int dimension, const std::string& source);

// The exact decomposition of one closed, outward, non-self-intersecting solid (Nef polyhedra).
// Throws std::invalid_argument for a solid that is not one (checked first: CGAL would crash).
std::vector<ConvexPiece> decompose_solid(const TriangleMesh& mesh);

}  // namespace apart
