// Neighbouring convex cones joined where their union is convex, before a union is built
// (geometry/cone_union.h, issue 36).
//
// The patch cones of a part pair tile the boundary of its Minkowski difference: two patches
// that share an edge of that surface share its two rays exactly (the same points, so the same
// primitive integer vectors). Where two such cones lie on opposite sides of the shared edge's
// plane and the turns at both of its ends are convex, their union is one convex cone whose
// rays are theirs less the shared edge: the same point set, with fewer and larger polygons for
// the Boolean operations to join. Exact: every test is the sign of a determinant of rays.
#pragma once

#include "core/vector.h"

#include <vector>

namespace apart {

struct ConeMergeStats {
  size_t cones_in = 0, cones_out = 0, merges = 0;
};

// `cones`: pointed convex cones, each given by its rays in order around it (either sense),
// primitive integer vectors where neighbours share rays. Returns cones whose union is exactly
// the union of the given ones (cones without interior dropped), each pointed, convex and given
// counter-clockwise (det(r_k, r_k+1, r_k+2) > 0), with at most `max_rays` rays. Deterministic.
std::vector<std::vector<Vec3>> merge_adjacent_cones(const std::vector<std::vector<Vec3>>& cones, size_t max_rays = 48,
                                                    ConeMergeStats* stats = nullptr);

}  // namespace apart
