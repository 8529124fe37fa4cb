// Triangle meshes and polygons with exact rational coordinates: the solids of the model stage.
#pragma once

#include "core/vector.h"

#include <array>
#include <cstdint>
#include <vector>

namespace apart {

// A closed, outward-oriented triangle mesh once validated. Faces index into `vertices`.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<uint32_t, 3>> triangles;
  friend bool operator==(const TriangleMesh&, const TriangleMesh&) = default;
};

// A simple polygon, counter-clockwise once validated.
struct Polygon2 {
  std::vector<Vec2> vertices;
  friend bool operator==(const Polygon2&, const Polygon2&) = default;
};

// Splits a planar simple polygon face (vertex indices into `points`) into triangles that keep its
// orientation, exactly and in O(n log n) (model/polygon_triangulation.h). Returns false when the
// face is not planar, has fewer than three distinct vertices, or is not a simple polygon.
bool triangulate_face(const std::vector<Vec3>& points, const std::vector<uint32_t>& face,
                      std::vector<std::array<uint32_t, 3>>& out);

// Splits a simple polygon into triangles (exact, O(n log n)), counter-clockwise ones for a
// counter-clockwise polygon. Returns false when the polygon is not simple.
bool triangulate_polygon(const Polygon2& polygon, std::vector<std::array<Vec2, 3>>& out);

// Index of a reflex (clockwise-turning) corner of a polygon, or -1 when it is convex; exact.
long reflex_corner(const Polygon2& polygon);

// Merges vertices with exactly equal coordinates (STL stores every triangle on its own).
void weld_equal_vertices(TriangleMesh& mesh);

// Six times the signed volume (positive for an outward-oriented closed mesh); exact.
Rational six_signed_volume(const TriangleMesh& mesh);

// Twice the signed area (positive for a counter-clockwise polygon); exact.
Rational twice_signed_area(const Polygon2& polygon);

struct Box3 {
  Vec3 min, max;
};
Box3 bounding_box(const TriangleMesh& mesh);
Box3 polygon_box(const std::vector<Polygon2>& polygons);  // at z = 0; polygons and their first vertex not empty
Box3 union_box(const Box3& a, const Box3& b);  // the least box holding both

// An axis-aligned box as a closed outward-oriented mesh of 12 triangles.
TriangleMesh box_mesh(const Vec3& min, const Vec3& max);

}  // namespace apart
