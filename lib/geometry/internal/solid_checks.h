// Internal interfaces between the translation units of the geometry stage (CGAL-free).
#pragma once

#include "geometry/check_assembly.h"

#include <optional>

namespace apart::internal {

// Number of pairs of faces of one solid that intersect other than along shared edges or
// vertices, and an exact point of the first; 0 for a sound solid.
struct SelfIntersections {
  size_t pairs = 0;
  size_t touching = 0;  // pairs that are coplanar with opposite normals: the surface touches itself
  std::string where;
};
SelfIntersections self_intersections(const TriangleMesh& mesh);

// A patch of triangles (indices into `loop`, ordered as its edges run) closing a hole whose
// boundary loop is not planar: CGAL's minimal dihedral-and-area hole filling on the points in
// doubles, steered by the third corner of each boundary edge's triangle so it does not fold
// over. Only a choice of triangles: the caller checks the closed solid exactly. Empty if none.
std::vector<std::array<uint32_t, 3>> hole_patch(const std::vector<Vec3>& loop, const std::vector<Vec3>& third_corners);

// Exact volume of the intersection of two closed, sound solids (0 when they only touch).
struct SolidOverlap {
  Rational volume;
  std::string where;
};
SolidOverlap overlap_volume(const TriangleMesh& a, const TriangleMesh& b);
// By corefinement alone: none where it refuses (the intersection would not be a manifold).
std::optional<SolidOverlap> overlap_volume_corefined(const TriangleMesh& a, const TriangleMesh& b);
// The same by Nef polyhedra: slower, but decides the non-manifold cases corefinement refuses.
SolidOverlap overlap_volume_nef(const TriangleMesh& a, const TriangleMesh& b);

// Whether a plane through a face of one solid has it on one closed side and the other solid on
// the other (so they do not interpenetrate), decided exactly on integers where the coordinates
// are small enough for 128-bit products; false where not shown.
bool separated_by_a_face_plane(const TriangleMesh& a, const TriangleMesh& b);

// Whether the boundaries of two solids share a point (a touch or a crossing), exactly.
bool boundaries_meet(const TriangleMesh& a, const TriangleMesh& b);
// The highest-dimensional contact between two sound, non-overlapping solid sets, if any.
std::optional<Contact> contact_3(const std::vector<const TriangleMesh*>& a, const std::vector<const TriangleMesh*>& b);

// 2D: exact overlap area of two polygon sets (counter-clockwise simple polygons) and their contact.
Rational overlap_area(const std::vector<Polygon2>& a, const std::vector<Polygon2>& b);
std::optional<Contact> contact_2(const std::vector<Polygon2>& a, const std::vector<Polygon2>& b);

}  // namespace apart::internal
