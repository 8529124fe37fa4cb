// Clearance: shrink every solid slightly so that tessellated curved faces that mate in the CAD
// model (a shaft in a bore) stop overlapping by the chordal error.
//
// Rule: each vertex moves inward along its angle-weighted vertex normal, scaled so that each face
// at the vertex moves inward by at least c (the mitre: a box corner moves by c along each axis),
// with the scale capped at 3 for sharp vertices. The normal is computed in floating point, the
// displacement is rounded to doubles once, and from there on everything is exact: the shrunk
// solids are exact rational meshes, checked again like any input. 2D polygons use the same rule
// with edge normals. Exact inputs need no clearance (default 0).
#pragma once

#include "model/assembly.h"

namespace apart {

TriangleMesh shrink(const TriangleMesh& mesh, const Rational& clearance);
Polygon2 shrink(const Polygon2& polygon, const Rational& clearance);

// Shrinks every part's placed geometry and records the clearance in the assembly.
void apply_clearance(Assembly& assembly, const Rational& clearance);

}  // namespace apart
