// The cells that great-circle arcs cut on the sphere of directions: vertices, edges and faces
// with an exact representative each and who bounds whom. CGAL's Arrangement_on_surface_2 with
// geodesic arcs computes the map (exact, one aggregated sweep); this header is CGAL-free.
//
// Only the arcs given cut the sphere (an arc ending on a circle does not extend it), so a cell
// may be bounded by parts of many circles and a face may have holes. CGAL splits arcs into
// x-monotone pieces at the identification meridian and the poles: such a split point, where one
// great circle simply continues, is no vertex here, and the pieces on either side are one edge.
#pragma once

#include "core/vector.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace apart {

// The arc of the great circle {d : normal . d = 0} from `source` counter-clockwise about
// `normal` (seen from its tip) to `target`; `full`: the whole circle, source and target unused.
// Integer coordinates are cheapest; any rational ones work.
struct GreatArc {
  Vec3 source, target, normal;
  bool full = false;
};

struct SphereArrangement {
  static constexpr size_t none = static_cast<size_t>(-1);
  struct Vertex {
    Vec3 point;                 // primitive integer direction
    std::vector<size_t> edges;  // incident edges (an edge whose both ends are here appears twice)
    size_t face = none;         // an isolated vertex (no edges): the face it lies in
  };
  struct Edge {
    Vec3 interior;           // primitive integer direction strictly inside the edge
    Vec3 normal;             // its circle, oriented so that `left` lies on the side normal . d > 0
    size_t left = 0, right = 0;  // faces on either side (the same face for an edge inside a face)
    size_t ends[2] = {none, none};  // first and last vertex along the normal's sense; none: a whole circle
    std::vector<GreatArc> pieces;   // the edge as arcs (x-monotone pieces), in order; only where asked for
  };
  struct Face {
    Vec3 interior;  // primitive integer direction strictly inside the face
  };
  std::vector<Vertex> vertices;
  std::vector<Edge> edges;
  std::vector<Face> faces;
};

// Given the cells, which edges to return as arcs (their `pieces`), for building on them.
using KeepEdges = std::function<std::vector<bool>(const SphereArrangement&)>;

// The arrangement of the given arcs (none: one face, the whole sphere) and points (primitive
// integer directions), each point a vertex of its own: isolated inside a face, or splitting the
// arc it lies on (never taken for a split point). Deterministic: the same arcs and points in the
// same order give the same cells in the same order.
SphereArrangement arrange_great_arcs(const std::vector<GreatArc>& arcs, const KeepEdges& keep = {},
                                     const std::vector<Vec3>& points = {});

}  // namespace apart
