// The cone engine: blocking table from convex pieces and their exact Minkowski cones.
#pragma once

#include "blocking/blocking_table.h"
#include "model/assembly.h"
#include "core/report.h"

#include <chrono>
#include <optional>

namespace apart {

struct ConeTableOptions {
  // Continuous cells from the boundaries of the blocked regions (blocking/boundary_cells.h); off:
  // the arrangement of every cone's bounding great circles (blocking/direction_cells.h), the
  // engine before issue 15, kept to check the new one against and to measure it beside.
  bool region_boundaries = true;
  // Merge a part's convex pieces whose union is convex (geometry/merge_convex_pieces.h) before
  // coning: the same table from fewer piece pairs. Off: the pieces as given or decomposed.
  bool merge_pieces = true;
  // 3D: a part pair whose hulls are apart blocks on its hulls' cone when the cones of its corner
  // pieces cover that cone (cone_table.cpp, hull_shortcut); its other piece pairs are not coned.
  // Off: every piece pair coned (and, with region_boundaries off, the engine before issue 15).
  bool hull_shortcut = true;
  // 3D continuous cells from region boundaries: a far piece pair whose pieces' box difference lies
  // in a cone already computed for its part pair is not coned (blocking/piece_pair_order.h).
  // Off: every piece pair coned, the reference the shortcut is tested against.
  bool premask_far_pieces = true;
  // 3D: a part pair apart (no common point), not both convex, is coned from the convolution of
  // its boundaries (geometry/convolution.h) instead of its convex pieces: the same blocked set,
  // no exact convex decomposition of a part that touches nothing. Off: every pair by its convex
  // pieces, the reference the patches are tested against. On by default since issue 36 made them
  // finish on tessellated products (as1 15 s, past 5 minutes by convex pieces; docs/blocking.md).
  // Parts given as convex pieces are convex here: the puzzles and families keep their pieces.
  bool boundary_patches = true;
  // With boundary_patches: a patch pair's region boundary is the boundary of the union of its
  // cones, joined per face of the cube in gnomonic coordinates (geometry/cone_union.h). Off: the
  // arrangement of every cone's rim with each cell tested, the reference it is tested against.
  bool project_patch_unions = true;
  // Part pairs (indices) that interpenetrate where a joint explains it (the pipeline's exact
  // check finds them): blocked everywhere both ways, as the mesh engine reads an overlap, before
  // the joints apply; no cones. The joints' axes are cells of their own. Any other overlap is
  // refused (InputError).
  std::vector<std::pair<size_t, size_t>> intended_overlaps;
  // Refuse (LimitError) a table larger than this, before allocating it; 0: no limit. The
  // arrangement of every circle is refused before it is built when its bound passes the limit.
  double memory_limit_bytes = 0;
  // Progress of the stages a tessellated CAD part makes long: its convex decomposition (exact
  // Nef polyhedra), the piece-pair cones, the cells.
  Reporter report;
  // Continuous cells: also the blocking graphs at these directions, from the same cones by the
  // same fill, kept beside the table (BlockingTable::probes) for the certificates of its verdicts
  // (blocking/certify.h): the cube's and the CAD directions, where the mesh engine checks them.
  std::vector<Vec3> probes;
  // Stop (LimitError) once past this time, checked between units of work (a part's convex
  // pieces, a part pair's join, a chunk of piece pairs or of cells): a bare STEP plan tries
  // continuous cells after the finite directions proved no plan, within a budget.
  std::optional<std::chrono::steady_clock::time_point> deadline;
};

struct ConeTableStats {
  size_t pieces = 0, piece_pairs = 0, contacts = 0, planes = 0;
  size_t merged_pieces = 0;  // pieces merged into others (merge_pieces)
  size_t boundary_parts = 0, patch_pairs = 0;  // parts read as boundaries, part pairs coned from patches
  size_t patches = 0;  // convolution patches coned (boundary_patches)
  size_t union_triangles = 0;  // the triangles of the patch pairs' unions, read by the fill in their place
  size_t hull_pairs = 0, coned_pairs = 0;  // part pairs decided by their hulls; piece pairs coned
  size_t premasked_pairs = 0;  // piece pairs left uncomputed: a computed cone held their box difference
  size_t kept_cones = 0;  // region boundaries: the cones left after masked_cones (all otherwise)
  size_t cone_arcs = 0, boundary_arcs = 0;  // region boundaries: all face arcs, the ones kept
  double pairs_seconds = 0, overlay_seconds = 0;  // region boundaries: per part pair, their overlay
  double pieces_seconds = 0, cones_seconds = 0, cells_seconds = 0, table_seconds = 0;
  double patch_seconds = 0, masking_seconds = 0, union_seconds = 0;  // parts of cones_seconds
};

// The parts the cone engine decomposes into convex pieces that are not convex already (with
// boundary patches: a part in a touching pair; without: every such part). Their exact Nef
// decomposition cannot be stopped midway (ConeTableOptions::deadline waits for it) and grows
// with their triangles: the starter motor's casing did not finish in 15 minutes.
std::vector<size_t> parts_to_decompose(const Assembly& assembly, const ConeTableOptions& options);

// Continuous cells when `directions` is empty, else the given finite direction set. Annotations applied. Throws InputError for overlapping pieces.
BlockingTable build_cone_table(const Assembly& assembly, const std::vector<Vec3>& directions = {},
                               ConeTableStats* stats = nullptr, const ConeTableOptions& options = {});

}  // namespace apart
