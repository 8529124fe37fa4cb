// The blocked directions of two solids that do not touch, from their boundaries, with no convex
// decomposition (issue 36).
//
// Obstacle A, moving B, apart (no common point). B translating along d meets A exactly when the
// ray {t d : t > 0} meets M = A + (-B), a compact set without the origin; the directions of M are
// those of its boundary. A point x = a - b of that boundary has a direction u supporting both
// solids there: A lies locally in u.(y - a) <= 0 and B in u.(y - b) >= 0 (otherwise the sums of
// the two neighbourhoods cover a ball around x). So the boundary of M lies in the union of the
// patches
//   face f of A  - vertex v of B   where the outward normal n_f of f satisfies n_f.e >= 0 for
//                                  every edge e leaving v in B (-n_f in B's normal cone at v),
//   vertex v of A - face g of B    where n_g.e >= 0 for every edge e leaving v in A,
//   edge of A     - edge of B      both convex (not flat), where the arc of A's two face normals meets the
//                                  arc of B's two face normals negated,
// each a triangle or a parallelogram lying in M (the convolution of the two boundaries; reflex
// edges and vertices whose edges span no half-space support nothing). Every patch is in M, so
// the union of the patches' cones is exactly the directions of M: O(faces + edge crossings)
// convex cones instead of one per pair of convex pieces or of triangles. Tests keep a patch
// where a sign is zero (a kept patch only costs a cone; one dropped wrongly would lose blocking).
//
// Only patches facing the origin are kept (the origin strictly on the outer side of the patch's
// plane, outward being away from M: n_f, -n_g, or the edges' common normal): about half. A
// direction d the pair blocks has a first point x of the ray in M, on its boundary; for almost
// every d (all but the directions of the patches' edges) x is inside a patch P and the ray not
// in P's plane. M holds a half-ball of x on P's inner side (A's face there is a half-ball, B's
// tangent cone at v lies in the half-space), so a ray arriving from the inner side was in M
// before x: P faces the origin. The union of the facing patches' closed cones thus holds a dense
// part of the blocked directions and lies within M's directions, so its interior, the pair's
// region as the cone engine reads it (blocking/closed_union.h), is the same. A patch whose plane
// holds the origin spans no interior and goes as well.
#pragma once

#include "model/assembly.h"

#include <array>
#include <cstdint>
#include <vector>

namespace apart {

// A part's boundary features: every solid's vertices, triangles with their outward normals,
// convex edges with their two faces' normals, and per vertex its neighbours.
struct PartBoundary {
  std::vector<Vec3> vertices;
  std::vector<std::array<uint32_t, 3>> faces;
  std::vector<Vec3> face_normals;
  struct Edge {
    uint32_t from, to;
    Vec3 left, right;  // normals of the two faces
  };
  std::vector<Edge> convex_edges;
  std::vector<std::vector<uint32_t>> neighbours;
  // Floating-point copies for the filters that skip hopeless exact tests.
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<double, 3>> unit_face_normals;
  std::vector<std::vector<std::array<double, 3>>> unit_edges;   // per vertex, to each neighbour
  std::vector<std::array<double, 3>> edge_cap_centre;            // per convex edge, of its normals' arc
  std::vector<std::array<double, 3>> edge_left_unit, edge_right_unit;
  std::vector<double> edge_cap_radius, edge_cap_cos, edge_cap_sin;
};
// Presumes closed, outward, manifold solids (model/check_topology.h).
PartBoundary part_boundary(const Part& part);

// A patch: its obstacle points minus its moving points (a face and a vertex, or two edges), as
// indices into the two boundaries' vertices.
struct ConvolutionPatch {
  std::array<uint32_t, 3> obstacle{}, moving{};
  uint8_t obstacle_count = 0, moving_count = 0;
};
std::vector<ConvolutionPatch> convolution_patches(const PartBoundary& obstacle, const PartBoundary& moving);

}  // namespace apart
