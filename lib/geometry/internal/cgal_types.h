// CGAL types of the geometry stage. Include only from geometry .cpp files, never from a public
// header: CGAL is heavy to compile, and the rest of apart sees plain apart types.
#pragma once

#include "model/mesh.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

namespace apart::cgal {

using Kernel = CGAL::Epeck;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

inline Kernel::FT to_ft(const Rational& r) { return Kernel::FT(r); }
inline Point to_point(const Vec3& p) { return Point(to_ft(p.x), to_ft(p.y), to_ft(p.z)); }
inline Rational to_rational(const Kernel::FT& x) { return CGAL::exact(x); }
inline Vec3 to_vec(const Point& p) { return {to_rational(p.x()), to_rational(p.y()), to_rational(p.z())}; }

// A Surface_mesh of a closed manifold TriangleMesh (validated beforehand), vertex for vertex:
// indices carry over (reports name vertices by them).
Mesh to_surface_mesh(const TriangleMesh& mesh);
// The same without the vertices no triangle uses (a repair that drops triangles leaves some;
// mesh files may list them): CGAL's Nef construction crashed on such an isolated vertex and
// corefinement assumes none. For the Boolean operations.
Mesh to_solid_surface_mesh(const TriangleMesh& mesh);

}  // namespace apart::cgal
