// Exact checks on each solid by itself that need no geometry library: closed, manifold,
// consistently and outwardly oriented, no degenerate faces, declared convex pieces convex,
// 2D polygons simple and counter-clockwise.
#pragma once

#include "model/assembly.h"
#include "model/finding.h"

namespace apart {

// Defects of one mesh, each Finding's part/solid left for the caller to fill.
Findings check_mesh_topology(const TriangleMesh& mesh);
bool is_convex(const TriangleMesh& mesh);  // for a closed outward mesh; exact

Findings check_polygon(const Polygon2& polygon);

// Every solid of every part (placed geometry).
Findings check_topology(const Assembly& assembly);

// Throws InputError naming `source` and listing every defective solid: the blocking engines
// need closed, manifold, outward, non-degenerate solids and refuse others rather than answer
// wrongly (or crash inside CGAL).
void require_sound_solids(const Assembly& assembly, const std::string& source);

}  // namespace apart
