// The boundary of a union of closed convex cones, exactly, in time that grows with the union's
// boundary more than with the cones (issue 36).
//
// A part pair apart blocks in the interior of the union of its convolution patches' closed cones
// (blocking/closed_union.h): thousands of narrow cones on a tessellated CAD pair whose union has a
// few dozen boundary arcs (as1: 1,112 cones, 55 arcs). The arrangement of every cone's rim, each of
// its cells tested against the cones, cost seconds a pair; here the union is built instead.
//
// Gnomonic projection: the directions whose largest coordinate (in magnitude) is axis a with sign
// s, seen on the plane x_a = s, form a square; great circles become lines, a pointed convex cone a
// convex polygon with rational corners (x_b / s x_a, x_c / s x_a). Per face of the cube, each cone
// is clipped to the square enlarged twice (so every direction of the square has a whole
// neighbourhood on that plane: the union's interior there is decided on one plane), the polygons
// are joined (CGAL's Boolean set operations, regularised, on the exact kernel: divide and
// conquer), and the joined boundary's segments within the square are the arcs. A segment on the
// square's side shared with another face is taken by the face of the lower axis only.
#pragma once

#include "geometry/sphere_arrangement.h"

#include <array>
#include <vector>

namespace apart {

// `cones`: each pointed (inside an open half-space) and given by its rays in order around it
// (the corners of a triangle or a parallelogram off the origin, as the patch cones are). Cones
// without interior are allowed and add nothing.
struct ConeUnion {
  // The arcs of the boundary of the union's interior, each a minor arc; none lies inside it.
  std::vector<GreatArc> boundary;
  // Closed triangular cones (rays, primitive) whose union is the cones' union: per face, the
  // joined polygons within the square, triangulated. Their interiors are disjoint; the union's
  // interior is that of their union (blocking/closed_union.h reads it so).
  std::vector<std::array<Vec3, 3>> triangles;
};
// `parallel`: the six faces of the cube on all cores (off where the caller runs unions side by side).
// `merge_neighbours`: cones that share an edge joined first where their union is convex
// (geometry/cone_merge.h); off only to compare.
ConeUnion cone_union(const std::vector<std::vector<Vec3>>& cones, bool with_triangles = true, bool parallel = true,
                     bool merge_neighbours = true);
inline std::vector<GreatArc> union_boundary_arcs(const std::vector<std::vector<Vec3>>& cones) { return cone_union(cones, false).boundary; }

}  // namespace apart
