// Fewer convex pieces for the same part: two pieces whose union is convex become one.
//
// The cone engine's work grows with the pieces of each part pair (one cone per piece pair), and
// a part given as many convex pieces often has runs of them that form one convex body: a stick
// given as a row of unit boxes, the slabs CGAL's convex decomposition cuts a prism into. Merging
// changes no blocking: the union of the open cones of two pieces A1, A2 against a piece B is the
// open cone of A1 u A2 against B when the union is convex (a direction on the seam between the
// two cones would move B into the common facet's interior, which is inside one of them), and
// where A1 touches B and A2 does not, the merged cone is A1's (near the origin A1 u A2 - B is
// A1 - B), so contacts and their local blocking stay the same.
#pragma once

#include "geometry/convex_pieces.h"

#include <vector>

namespace apart {

// Greedy in index order (deterministic): a piece absorbs every later piece whose union with it is
// convex, exactly: the two touch without overlapping (their Minkowski difference has the origin
// on its boundary) and the convex hull of both holds exactly their two volumes. A merged piece's
// vertices are the hull's. 3D pieces only; 2D pieces are returned as given.
std::vector<ConvexPiece> merge_convex_pieces(std::vector<ConvexPiece> pieces, int dimension);

}  // namespace apart
