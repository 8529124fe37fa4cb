// A defect found while checking an assembly: which part, which solid, what, and where.
#pragma once

#include <string>
#include <vector>

namespace apart {

enum class Defect {
  open_boundary,             // an edge used by one face only: the solid is not closed
  nonmanifold_edge,          // an edge shared by more than two faces
  nonmanifold_vertex,        // faces around a vertex form more than one fan
  inconsistent_orientation,  // two faces traverse a shared edge the same way (a flipped face)
  inward_orientation,        // closed and consistent, but the normals point inward
  degenerate_face,           // repeated or collinear vertices: zero area
  not_convex,                // a solid declared a convex piece is not convex
  not_simple_polygon,        // 2D: the polygon crosses itself
  clockwise_polygon,         // 2D: vertices not in counter-clockwise order
  self_intersection,         // two faces of one solid cross
  overlap,                   // two parts interpenetrate
};

const char* to_string(Defect defect);

struct Finding {
  Defect defect;
  std::string part;
  int solid = 0;             // index of the solid (polygon) within the part
  std::string where;         // exact location: coordinates or a face/edge description
  std::string detail;        // counts and measures
  std::string describe() const;  // one line for people
};

using Findings = std::vector<Finding>;

}  // namespace apart
