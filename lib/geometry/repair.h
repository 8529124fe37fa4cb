// Documented repairs for the defects real CAD tessellations have. Each is exact, changes the
// surface as little as stated, and reports what it did; the repaired solid is checked again.
//
//   collapsed  drop triangles whose corners coincide after equal points are merged (OpenCASCADE
//              emits them where an edge has zero length). Zero area: the surface is unchanged.
//   caps       a triangle whose three distinct corners are collinear (zero area, the middle corner on
//              the long edge: tessellations of thin faces, STL-derived models) goes, and the one
//              triangle across its long edge is split at the middle corner into two. The surface is
//              the same point set; no triangle of zero area is left where the neighbour was sound.
//   fins       drop each pair of triangles on the same three corners in opposite orders (a
//              zero-thickness fin OpenCASCADE emits where a thread ends on a face: the edge it
//              hangs on is non-manifold). The two bound no volume: the solid is unchanged.
//   pinches    a vertex where separate fans of triangles meet (two lobes of one solid touching at
//              a point, as printed parts and merged bodies have) becomes one vertex per fan, at
//              the same point: each fan's corners are those joined across shared edges. An edge
//              that 4, 6, ... triangles hold (lobes touching along a line) joins only the two
//              bounding one wedge of solid (ordered about the edge exactly), so its ends split too
//              and it becomes one edge per wedge; where the order is not decided (two triangles at
//              one angle) it stays. Only the vertex indices change, not a coordinate: the surface
//              and the volume are the same.
//   holes      close each boundary loop of at most `max_fan_edges` edges with a fan of triangles
//              (Pinon's 80 nm sliver hole has 4 edges): the best-shaped fan that adds no
//              self-intersection, decided exactly. A longer loop is a face the tessellation lost
//              (52 edges on a survey file's M2 screws): in one plane, exactly, that face's polygon
//              is triangulated exactly; otherwise (a curved face) CGAL's hole filling gives a patch
//              of least area and bending, up to `max_patch_edges`. Any fill is kept only where
//              the closed solid has no new self-intersection, decided exactly; else the loop
//              stays open and the solid is refused as before. The added triangles are the only change.
#pragma once

#include "model/assembly.h"

#include <string>
#include <vector>

namespace apart {

struct RepairOptions {
  bool collapsed = false;
  bool caps = false;
  bool fins = false;
  bool pinches = false;
  bool holes = false;
  size_t max_fan_edges = 16;
};

inline constexpr size_t max_patch_edges = 2000;  // CGAL's search is cubic in the loop where it falls back

struct HoleFills {
  size_t filled = 0, patched = 0, left_open = 0;  // patched: not planar, closed by a patch
  size_t largest = 0;                            // edges of the largest loop closed
};

// Parses "collapsed,caps,fins,pinches,holes" (or "all"); throws std::invalid_argument for an unknown name.
RepairOptions parse_repairs(const std::vector<std::string>& names);

struct RepairLog {
  std::vector<std::string> lines;  // one line per repaired solid: part, solid, what was done
};

size_t drop_collapsed_triangles(TriangleMesh& mesh);           // returns triangles dropped
size_t split_caps(TriangleMesh& mesh);                         // returns caps removed
size_t drop_fins(TriangleMesh& mesh);                          // returns fins (triangle pairs) dropped
// Returns vertices added; `edges_split`, if given, gets the non-manifold edges split.
size_t split_pinched_vertices(TriangleMesh& mesh, size_t* edges_split = nullptr);
HoleFills fill_holes(TriangleMesh& mesh, size_t max_fan_edges = 16);

// Repairs every solid of every part, then places the geometry again.
RepairLog repair_assembly(Assembly& assembly, const RepairOptions& options);

}  // namespace apart
