// Simple polygons in O(n log n), exactly: CGAL's sweep decides simplicity and its constrained
// Delaunay triangulation splits the polygon. Ear clipping (the method before) took O(n^2) exact
// tests per ear and hung on a face of 10^4 vertices; a file can hold such a face. CGAL-free header.
#pragma once

#include "core/vector.h"

#include <array>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace apart {

// Whether the closed ring is a simple polygon: at least three vertices, and no two edges meet
// except consecutive ones at their shared vertex (a repeated vertex or a spike is not simple).
bool is_simple_ring(const std::vector<Vec2>& ring);

// Two edges that meet although they are not consecutive (each named by the index of its first
// vertex, the smaller first), for the message that refuses the ring; nullopt when none do (or
// when only consecutive edges overlap: a spike). The constrained triangulation stops at an edge
// that meets an earlier one, which is then tested exactly against every edge: O(n log n). (Edge
// bounding boxes were quadratic: a star's long spokes all overlap.)
std::optional<std::pair<size_t, size_t>> meeting_edges(const std::vector<Vec2>& ring);

// Triangles covering a simple ring exactly, as indices into it, each counter-clockwise and none
// degenerate (collinear vertices become corners of triangles). False when the ring is not simple.
bool triangulate_simple_ring(const std::vector<Vec2>& ring, std::vector<std::array<uint32_t, 3>>& out);

}  // namespace apart
