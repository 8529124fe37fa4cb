// Clearance: shrink every solid slightly so that tessellated curved faces that mate in the CAD
// model (a shaft in a bore) stop overlapping by the chordal error.
//
// Rule: each vertex moves inward along its angle-weighted vertex normal, scaled so that each face
// at the vertex moves inward by c (the mitre: a box corner moves by c along each axis; the scale
// is capped at 3 for sharp vertices), but never by more than a third of the smallest altitude of
// its triangles, so that no triangle can fold (tessellated CAD has slivers 80 nm thin). The
// normal is computed in floating point and the displacement rounded to doubles once; from there
// on everything is exact. A shrunk solid that self-intersects (a wall thinner than 2c) is shrunk
// again with half the clearance, up to 8 times, then left as it was; the clearance each solid
// got is reported, and so are solids where altitudes held vertices back. A clearance of half the
// smallest bounding-box side of the thickest solid or more (1000 on 1 mm parts) is refused
// (std::invalid_argument): no solid could take it. 2D polygons use the same rule with edge
// normals. Exact inputs need none.
#pragma once

#include "model/assembly.h"

#include <string>
#include <vector>

namespace apart {

TriangleMesh shrink(const TriangleMesh& mesh, const Rational& clearance);
Polygon2 shrink(const Polygon2& polygon, const Rational& clearance);

struct ClearanceReport {
  // "part 'P' solid s: clearance c ..." (a solid's clearance reduced) or "part 'P': N of M vertices
  // moved less ..." (one line per part): where less than asked was applied
  std::vector<std::string> reduced;
};

// Shrinks every part's placed geometry and records the clearance in the assembly.
ClearanceReport apply_clearance(Assembly& assembly, const Rational& clearance);

}  // namespace apart
