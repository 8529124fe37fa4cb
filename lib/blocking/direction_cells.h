// Direction cells: the arrangement that the bounding great circles of all blocking cones cut on
// the sphere of directions (the circle in 2D), with cells of every dimension.
//
// A plane through the origin with normal n bounds cones; on each cell the sign of n.d is the
// same for every such plane, so every cone (an intersection of open half-spaces n.d < 0) either
// contains the whole cell or misses it, and the directional blocking graph is constant there.
// Cells are found combinatorially and exactly, without a sphere arrangement data structure:
//   vertices  the directions +-(n1 x n2) where two circles cross (deduplicated exactly);
//   edges     the arcs between consecutive vertices along each circle, ordered exactly by angle;
//   faces     the regions, one per distinct sign vector, each found beside an edge.
// Only real crossings are vertices (no x-monotone splitting). Each cell has one exact rational
// representative direction strictly inside it. 2D: points and arcs of the circle.
#pragma once

#include "core/vector.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace apart {

struct DirectionCell {
  int dimension = 0;   // 0 vertex, 1 edge (arc), 2 face (3D only)
  Vec3 representative; // a primitive integer direction strictly inside the cell
  Vec3 first_move{};   // two-step moves (blocking/two_step_moves.h): the displacement made before
                       // leaving along the representative; zero for a single translation
  bool two_step() const { return !(first_move == Vec3{}); }
  friend bool operator==(const DirectionCell&, const DirectionCell&) = default;
};

// Cell `lower` lies on the boundary of cell `higher` (a vertex on an arc or a face's rim, an arc
// on a face's rim): what connects cells into regions.
struct CellIncidence {
  uint32_t lower, higher;
  friend bool operator==(const CellIncidence&, const CellIncidence&) = default;
};

// The plane through the origin with normal n, named once: the primitive normal whose first
// non-zero coordinate is positive, and the sense (+1 or -1) that turns it back into n's direction.
std::pair<Vec3, int> canonical_plane(const Vec3& normal);

// Cells of the sphere cut by the planes with the given normals (any non-zero vectors; parallel
// ones are the same circle). No plane: one face, the whole sphere.
std::vector<DirectionCell> sphere_cells(const std::vector<Vec3>& plane_normals);

// Cells of the unit circle of the xy plane cut by lines through the origin with the given normals
// (z ignored): the points where n.d = 0 and the open arcs between them.
std::vector<DirectionCell> circle_cells(const std::vector<Vec3>& line_normals);

}  // namespace apart
