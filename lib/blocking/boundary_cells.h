// Direction cells from the boundaries of the blocked regions only (issue 15), not from every
// bounding great circle of every cone.
//
// For a part pair (obstacle, moving) the directions in which the obstacle blocks are the union of
// its piece-pair cones, open and convex each; where it blocks locally, the union of the touching
// ones. The directional blocking graph changes only where one of these regions begins or ends.
// So per part pair: cones inside another cone of the pair are dropped (masked_cones, by the cone
// engine), and arcs inside another cone; then the arrangement of the remaining face arcs, a status
// (blocks globally, locally) for every cell of it, and only the arcs where the status changes
// are kept: an edge whose status differs from a face beside it; a vertex whose status differs
// from an edge through it (a point left free between cones that meet there) is kept as a point
// of the overlay. Arcs inside the union cut nothing. The cells are those of the overlay of what was kept, for
// both senses of each pair (the reverse pair's region is the antipodal one), and the blocking
// graph is constant on each: every boundary that changes a pair's status is in the overlay.
// A pair with a single cone keeps all of its arcs (its region is the cone).
//
// Cells of all dimensions come with exact representatives, as from sphere_cells, and with their
// incidences (a vertex on an edge, an edge or vertex on the rim of a face): what the NDBG regions
// (maximal connected sets of cells with one blocking graph) are made of.
#pragma once

#include "blocking/direction_cells.h"
#include "geometry/blocking_cone.h"
#include "geometry/sphere_arrangement.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace apart {

struct BoundaryCells {
  std::vector<DirectionCell> cells;
  std::vector<CellIncidence> incidences;
  size_t input_arcs = 0, kept_arcs = 0;  // face arcs of all cones; arcs on the regions' boundaries
  double pairs_seconds = 0, overlay_seconds = 0;  // the per-pair arrangements; the overlay
};

// The cones of one part pair (obstacle against moving) that change no blocking anywhere: empty
// ones, and those inside another cone of the pair that masks them (that touches, or the first
// does not). A pointed cone lies in an open convex cone B exactly when its rays (the positive hull
// of which is its closure) are in B's closure; of equal cones the first is kept, and every cone
// dropped has a kept one masking it (follow the chain). Floating-point caps only choose which
// exact tests to try. Far piece pairs of two parts give many nested cones: most go here.
std::vector<bool> masked_cones(const std::vector<BlockingCone>& cones);

// Whether the open cones `parts`, each inside the open convex cone `whole`, cover it: then their
// union is `whole` exactly. Decided on the arrangement of all their rims and whole's: on each of
// its cells (faces, edges, vertices) both sides are constant, so comparing them at the cells'
// exact representatives compares them everywhere, seams between the parts included. `whole`'s
// rays, where given (a pointed cone), let a few directions inside it rule a cover out first.
bool cones_cover(const std::vector<BlockingCone>& parts, const BlockingCone& whole);

// One entry per unordered part pair: the cones of the first part (obstacle) against the second
// (moving); the reverse sense is implied. Cones without normals block nothing and are skipped.
// `closed_reading`: per pair, whether its cones are flat patches' (blocking/closed_union.h), whose
// region is the interior of the union of their closures. Such a pair's boundary is its union's
// (geometry/cone_union.h: the cones need their rays) when `project_unions`; else the arrangement
// of all its cones' rims, each cell's status tested, the reference the union is tested against.
// `known`: per pair, where given, its region's boundary arcs already found (the cone engine joins
// a patch pair's cones itself, geometry/cone_union.h). `points`: directions that must be cells of
// their own (primitive; the joints' axes).
BoundaryCells boundary_cells(const std::vector<std::vector<BlockingCone>>& pair_cones, const std::vector<char>& closed_reading = {},
                             bool project_unions = true, const std::vector<std::optional<std::vector<GreatArc>>>& known = {},
                             const std::vector<Vec3>& points = {});

// The arcs of the boundary of one open convex cone {d : n.d < 0 for all normals n}: per face the
// arc of its circle where the other faces hold (n.d <= 0), a whole circle for a half-space.
std::vector<GreatArc> cone_boundary_arcs(const std::vector<Vec3>& normals);

}  // namespace apart
