// Continuous cells from the blocked regions' boundaries (blocking/boundary_cells.h) against the
// arrangement of every cone circle (blocking/direction_cells.h), which is independent code: the
// sphere arrangement wrapper must reproduce the old cells from whole circles, and the new cells
// must carry exactly the blocking graphs the old ones carry.
#include "blocking/boundary_cells.h"
#include "blocking/cone_table.h"
#include "blocking/ndbg_regions.h"

#include "core/error.h"
#include "datasets/families.h"
#include "datasets/random_cells.h"
#include "geometry/check_assembly.h"
#include "geometry/blocking_cone.h"
#include "geometry/convex_pieces.h"
#include "model/mesh.h"
#include "core/rational.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <random>
#include <set>

namespace apart {
namespace {

std::map<int, size_t> counts(const std::vector<DirectionCell>& cells) {
  std::map<int, size_t> out;
  for (const DirectionCell& c : cells) ++out[c.dimension];
  return out;
}

std::vector<int> signs(const std::vector<Vec3>& planes, const Vec3& d) {
  std::vector<int> s;
  for (const Vec3& p : planes) s.push_back(sgn(dot(p, d)));
  return s;
}

TEST(SphereArrangement, WholeCirclesGiveTheCellsOfSphereCells) {
  std::mt19937 rng(7);
  for (int round = 0; round < 40; ++round) {
    std::vector<Vec3> planes;
    for (int k = 0; k < 2 + round % 6; ++k) planes.push_back(primitive(datasets::random_direction(rng, 3)));
    std::vector<GreatArc> arcs;
    for (const Vec3& p : planes) arcs.push_back({{}, {}, p, true});
    SphereArrangement arr = arrange_great_arcs(arcs);
    std::vector<DirectionCell> old = sphere_cells(planes);
    std::map<int, size_t> expected = counts(old);
    EXPECT_EQ(arr.vertices.size(), expected[0]) << "round " << round;
    EXPECT_EQ(arr.edges.size(), expected[1]) << "round " << round;
    EXPECT_EQ(arr.faces.size(), expected[2]) << "round " << round;
    // Every face representative avoids every circle and the faces' sign vectors are those of the
    // old faces; every edge representative is on exactly the circles of its edge.
    std::set<std::vector<int>> old_faces, new_faces;
    for (const DirectionCell& c : old)
      if (c.dimension == 2) old_faces.insert(signs(planes, c.representative));
    for (const auto& f : arr.faces) {
      std::vector<int> s = signs(planes, f.interior);
      EXPECT_EQ(std::count(s.begin(), s.end(), 0), 0);
      new_faces.insert(s);
    }
    EXPECT_EQ(new_faces, old_faces) << "round " << round;
    for (const auto& e : arr.edges) {
      EXPECT_EQ(dot(e.normal, e.interior), 0);
      // the left face lies on the normal's positive side
      EXPECT_GT(dot(e.normal, arr.faces[e.left].interior), 0);
      EXPECT_LT(dot(e.normal, arr.faces[e.right].interior), 0);
    }
  }
}

TEST(SphereArrangement, ArcsCutOnlyWhereTheyRun) {
  // Two quarter arcs of the equator and of a meridian that cross at (1, 0, 0), and nothing else:
  // one face (the sphere less a cross), one vertex where they cross, four ends, four edges.
  SphereArrangement arr = arrange_great_arcs({{{0, -1, 0}, {0, 1, 0}, {0, 0, 1}, false}, {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, false}});
  EXPECT_EQ(arr.faces.size(), 1u);
  EXPECT_EQ(arr.vertices.size(), 5u);
  EXPECT_EQ(arr.edges.size(), 4u);
  EXPECT_EQ(arrange_great_arcs({}).faces.size(), 1u);
}

TEST(SphereArrangement, OverlappingArcsOfOneCircleCutLikeTheirUnion) {
  // Three arcs of the equator that overlap (one given about -z, so the other way round) are one
  // half circle from (1, 0, 0) to (-1, 0, 0): two vertices, one edge, one face. CGAL 5.5's sweep
  // asserts on overlapping input, so without apart's merge this fails in the sanitized build
  // (assertions on); the counts hold either way.
  SphereArrangement arr = arrange_great_arcs({{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, false},
                                              {{-1, 0, 0}, {1, 1, 0}, {0, 0, -1}, false},
                                              {{1, 2, 0}, {0, 1, 0}, {0, 0, 1}, false}});
  EXPECT_EQ(arr.vertices.size(), 2u);
  EXPECT_EQ(arr.edges.size(), 1u);
  EXPECT_EQ(arr.faces.size(), 1u);
  // Overlapping arcs that go all the way round are the whole circle: no vertex, two faces.
  SphereArrangement round = arrange_great_arcs({{{1, 0, 0}, {-1, -1, 0}, {0, 0, 1}, false}, {{-1, 0, 0}, {1, 1, 0}, {0, 0, 1}, false}});
  EXPECT_EQ(round.vertices.size(), 0u);
  EXPECT_EQ(round.edges.size(), 1u);
  EXPECT_EQ(round.faces.size(), 2u);
}

TEST(BoundaryCells, ConesCoverAConeOnlyWithTheirSeams) {
  auto cone = [](std::vector<Vec3> normals) {
    BlockingCone c;
    c.normals = std::move(normals);
    return c;
  };
  const BlockingCone octant = cone({{-1, 0, 0}, {0, -1, 0}, {0, 0, -1}});
  // The octant cut along x = y: two open halves that leave the plane between them uncovered.
  const BlockingCone below = cone({{-1, 0, 0}, {0, -1, 0}, {0, 0, -1}, {-1, 1, 0}}), above = cone({{-1, 0, 0}, {0, -1, 0}, {0, 0, -1}, {1, -1, 0}});
  // y/2 < x < 2y: across the seam.
  const BlockingCone across = cone({{-1, 0, 0}, {0, -1, 0}, {0, 0, -1}, {1, -2, 0}, {-2, 1, 0}});
  EXPECT_TRUE(cones_cover({octant}, octant));
  EXPECT_FALSE(cones_cover({below, above}, octant));
  EXPECT_TRUE(cones_cover({below, above, across}, octant));
  EXPECT_TRUE(cones_cover({across, above, below}, octant));
  EXPECT_FALSE(cones_cover({below, across}, octant));
  EXPECT_FALSE(cones_cover({}, octant));
}

TEST(BoundaryCells, RimsOfOneCone) {
  // The cone of directions with x > 0, y > 0, z > 0 (normals -x, -y, -z): three quarter arcs.
  EXPECT_EQ(cone_boundary_arcs({{-1, 0, 0}, {0, -1, 0}, {0, 0, -1}}).size(), 3u);
  // A half-space: its whole circle; a wedge of two faces: two half circles; an empty cone: none.
  auto half = cone_boundary_arcs({{0, 0, 1}});
  ASSERT_EQ(half.size(), 1u);
  EXPECT_TRUE(half[0].full);
  EXPECT_EQ(cone_boundary_arcs({{0, 0, 1}, {1, 0, 0}}).size(), 2u);
  EXPECT_TRUE(cone_boundary_arcs({{0, 0, 1}, {0, 0, -2}}).empty());
  // A redundant face (x + y > 0 is implied by x > 0, y > 0) contributes nothing.
  EXPECT_EQ(cone_boundary_arcs({{-1, 0, 0}, {0, -1, 0}, {-1, -1, 0}, {0, 0, -1}}).size(), 3u);
}

// A cell's blocking graph, global and local, as one comparable value.
std::string graph_of(const BlockingTable& t, size_t cell) {
  std::string key;
  for (size_t p = 0; p < t.part_count(); ++p)
    for (Scope s : {Scope::global, Scope::local}) key += to_string(t.blockers(p, cell, s), t.part_names()) + ";";
  return key;
}

struct Graphs {
  std::set<std::string> all, faces;
};
Graphs graphs_of(const BlockingTable& t) {
  Graphs g;
  for (size_t c = 0; c < t.cell_count(); ++c) {
    g.all.insert(graph_of(t, c));
    if (t.cells()[c].dimension == 2) g.faces.insert(graph_of(t, c));
  }
  return g;
}

// The old cells refine the new ones (they cut along every circle): the set of graphs over all
// cells and over the faces (the generic directions) must be the same, with fewer or as many cells.
void expect_same_graphs(const Assembly& a, const std::string& name, size_t& old_cells, size_t& new_cells) {
  BlockingTable fresh = build_cone_table(a), old = build_cone_table(a, {}, nullptr, {.region_boundaries = false, .merge_pieces = false, .hull_shortcut = false});
  Graphs g = graphs_of(fresh), h = graphs_of(old);
  EXPECT_EQ(g.all, h.all) << name;
  EXPECT_EQ(g.faces, h.faces) << name;
  EXPECT_LE(fresh.cell_count(), old.cell_count()) << name;
  old_cells += old.cell_count(), new_cells += fresh.cell_count();
}

TEST(BoundaryCells, SameBlockingGraphsAsEveryCircleOnRandomAssemblies) {
  std::mt19937 rng(11);
  size_t old_cells = 0, new_cells = 0;
  for (int k = 0; k < 60; ++k) {
    datasets::RandomAssemblyOptions options{3 + k % 5, 2 + k % 3, k % 3 == 0, k % 4 == 1};
    Assembly a = datasets::random_assembly(rng, options);
    expect_same_graphs(a, "random " + std::to_string(k), old_cells, new_cells);
  }
  std::cout << "[ cells    ] 60 random assemblies: " << old_cells << " cells from every circle, " << new_cells
            << " from the region boundaries\n";
}

// What a pair does along d (bit 0 global, bit 1 local), from the given cones: the definition.
int pair_status(const std::vector<BlockingCone>& cones, const std::vector<bool>& skip, const Vec3& d) {
  int s = 0;
  for (size_t k = 0; k < cones.size(); ++k)
    if (!skip[k] && !cones[k].normals.empty() && cones[k].contains(d)) s |= cones[k].relation == PieceRelation::touching ? 3 : 1;
  return s;
}

// Dropping the cones masked_cones names changes no pair's blocking, at random directions and at
// the special ones where a mistake would show: every cone's rays and the sums of two of them
// (on its rims), and the normals' crossings. Some cones must go (the test could not fail else).
TEST(BoundaryCells, MaskedConesChangeNoBlocking) {
  std::mt19937 rng(5);
  size_t cones_seen = 0, dropped = 0;
  for (int k = 0; k < 40; ++k) {
    // Random assemblies; every tenth a plate stack (far pieces behind near ones: nested cones).
    Assembly a = k % 10 == 9 ? datasets::plate_stack(1 + k / 20) : datasets::random_assembly(rng, {3 + k % 4, 2 + k % 3, k % 2 == 0, k % 5 == 1});
    std::vector<std::vector<ConvexPiece>> pieces;
    for (const Part& p : a.parts) pieces.push_back(convex_pieces(p, 3, a.source));
    for (size_t i = 0; i < pieces.size(); ++i)
      for (size_t j = i + 1; j < pieces.size(); ++j) {
        std::vector<BlockingCone> cones;
        for (const ConvexPiece& p : pieces[i])
          for (const ConvexPiece& q : pieces[j]) cones.push_back(blocking_cone_3(p, q));
        const std::vector<bool> masked = masked_cones(cones), none(cones.size(), false);
        cones_seen += cones.size();
        dropped += static_cast<size_t>(std::count(masked.begin(), masked.end(), true));
        std::vector<Vec3> probes;
        for (int r = 0; r < 30; ++r) probes.push_back(primitive(datasets::random_direction(rng, 3)));
        for (const BlockingCone& c : cones) {
          for (size_t x = 0; x < c.rays.size(); ++x) {
            probes.push_back(c.rays[x]);
            probes.push_back(primitive(c.rays[x] + c.rays[(x + 1) % c.rays.size()]));
          }
          for (size_t x = 0; x + 1 < c.normals.size(); ++x) {
            const Vec3 line = cross(c.normals[x], c.normals[x + 1]);
            if (!is_zero(line)) probes.push_back(primitive(line)), probes.push_back(primitive(Rational(-1) * line));
          }
        }
        for (const Vec3& d : probes)
          ASSERT_EQ(pair_status(cones, masked, d), pair_status(cones, none, d)) << a.source << " parts " << i << ", " << j << " along " << d;
      }
  }
  EXPECT_GT(dropped, cones_seen / 10) << dropped << " of " << cones_seen;
  std::cout << "[ cones    ] " << dropped << " of " << cones_seen << " piece-pair cones masked\n";
}

// Issue 33: the cone engine keeps cones on 64-bit integers (compact) where both pieces have small
// integer coordinates, and on rationals otherwise; one part pair may hold both (a box beside a
// peg written in 15-digit decimals). masked_cones read a compact cone's faces as empty there,
// dropped it as blocking nothing, and the two boxes' face contact vanished from the table: a
// "separable" verdict on SGAL's stick mazes. Masked in the engine's own form, no blocking changes.
// An n-gon prism along `axis` from w0 to w1 about (u, v) on the other two axes (cyclic), corners
// written as 15-digit decimals as SGAL's files have them.
ConvexPiece decimal_prism(int sides, int axis, double u, double v, double radius, double w0, double w1) {
  auto decimal = [](double x) {
    char text[64];
    std::snprintf(text, sizeof text, "%.15g", x);
    return parse_rational(text);
  };
  ConvexPiece out;
  for (double w : {w0, w1})
    for (int k = 0; k < sides; ++k) {
      const double angle = 2 * M_PI * k / sides;
      Vec3 p;
      p[axis] = decimal(w), p[(axis + 1) % 3] = decimal(u + radius * std::cos(angle)), p[(axis + 2) % 3] = decimal(v + radius * std::sin(angle));
      out.vertices.push_back(p);
    }
  return out;
}

TEST(BoundaryCells, MaskedConesOfBothFormsChangeNoBlocking) {
  // Two sticks of SGAL's kind of maze: touching boxes, each with an octagonal peg on a face.
  const std::vector<ConvexPiece> obstacle{{box_mesh({0, 1, 2}, {7, 2, 3}).vertices}, decimal_prism(8, 1, 2.5, 6.3, 0.3, 2, 2.4)},
      moving{{box_mesh({3, 2, 0}, {4, 3, 7}).vertices}, decimal_prism(8, 0, 2.5, 6.3, 0.3, 2.6, 3)};
  std::vector<BlockingCone> compact, expanded;
  for (const ConvexPiece& a : obstacle)
    for (const ConvexPiece& b : moving) {
      compact.push_back(blocking_cone_3_compact(a, b, integer_piece(a), integer_piece(b)));
      expanded.push_back(compact.back());
      expanded.back().expand();
    }
  ASSERT_TRUE(compact[0].compact) << "the boxes' cone on 64-bit integers";
  ASSERT_EQ(compact[0].relation, PieceRelation::touching);
  const Rational limit = Rational(int64_t(1) << 62);
  bool past_64_bits = false;
  for (const Vec3& n : compact[3].normals) past_64_bits = past_64_bits || abs(n.x) >= limit || abs(n.y) >= limit || abs(n.z) >= limit;
  ASSERT_TRUE(past_64_bits) << "the pegs' cone needs more than 64 bits (masked_cones' GMP path)";
  const std::vector<bool> masked = masked_cones(compact), none(compact.size(), false);
  EXPECT_FALSE(masked[0]) << "the face contact y = 2 blocks the moving box along -y: nothing masks it";
  const Vec3 down{-6, -3, 2};
  EXPECT_TRUE(compact[0].contains(down)) << "a compact cone answers from its own faces";
  EXPECT_EQ(pair_status(expanded, masked, down), 3) << "the moving stick meets the other at once going down";
  std::mt19937 rng(33);
  for (int r = 0; r < 300; ++r) {
    const Vec3 d = primitive(datasets::random_direction(rng, 4));
    ASSERT_EQ(pair_status(expanded, masked, d), pair_status(expanded, none, d)) << d;
    for (size_t k = 0; k < compact.size(); ++k) ASSERT_EQ(compact[k].contains(d), expanded[k].contains(d)) << k << " along " << d;
  }
}

TEST(BoundaryCells, SameBlockingGraphsAsEveryCircleOnStickAssemblies) {
  size_t old_cells = 0, new_cells = 0;
  expect_same_graphs(datasets::woodpile(4), "woodpile 4", old_cells, new_cells);
  expect_same_graphs(datasets::log_cabin(4), "log cabin 4", old_cells, new_cells);
  expect_same_graphs(datasets::plate_stack(2), "plate stack 2", old_cells, new_cells);
  EXPECT_LT(new_cells, old_cells);
  std::cout << "[ cells    ] woodpile 4, log cabin 4, plate stack 2: " << old_cells << " cells from every circle, "
            << new_cells << " from the region boundaries\n";
}

Part boxes(const std::string& name, const std::vector<std::pair<Vec3, Vec3>>& list, bool fixed = false) {
  Part part;
  part.name = name;
  part.convex_pieces = true;
  part.fixed = fixed;
  for (const auto& [lo, hi] : list) part.solids.push_back(box_mesh(lo, hi));
  return part;
}

Assembly assembled(std::vector<Part> parts) {
  Assembly a;
  a.source = "test";
  a.parts = std::move(parts);
  place_geometry(a);
  return a;
}

// One assembly, three ways to be free: a square peg in a square hole leaves only straight up (an
// isolated vertex of the sphere), a block in a channel on the floor slides along the channel or
// lifts (the closed half circle x = 0, z >= 0: an arc), a block on the open floor leaves upward
// (a face of directions, less those towards the channel's wall).
TEST(BoundaryCells, FreeDirectionsThatAreAVertexAnArcAndAFace) {
  Assembly a = assembled({boxes("floor", {{{0, 0, -1}, {12, 4, 0}}}, true),
                          boxes("holder", {{{0, 0, 0}, {1, 3, 2}}, {{2, 0, 0}, {3, 3, 2}}, {{1, 0, 0}, {2, 1, 2}}, {{1, 2, 0}, {2, 3, 2}}}),
                          boxes("peg", {{{1, 1, 0}, {2, 2, 3}}}),
                          boxes("channel", {{{5, 0, 0}, {6, 4, 2}}, {{7, 0, 0}, {8, 4, 2}}}),
                          boxes("slider", {{{6, 1, 0}, {7, 3, 1}}}),
                          boxes("block", {{{9, 1, 0}, {11, 3, 1}}})});
  BlockingTable table = build_cone_table(a);
  PartSet all = all_parts(a.parts.size());
  auto free_of = [&](size_t part) { return table.removable(part, all); };
  std::vector<size_t> peg = free_of(2), slider = free_of(4), block = free_of(5);
  ASSERT_EQ(peg.size(), 1u);
  EXPECT_EQ(table.cells()[peg[0]].dimension, 0);
  EXPECT_EQ(table.cells()[peg[0]].representative, (Vec3{0, 0, 1}));
  int slider_top = -1, block_top = -1;
  bool straight_up_slides = false;
  for (size_t c : slider) {
    const DirectionCell& cell = table.cells()[c];
    slider_top = std::max(slider_top, cell.dimension);
    EXPECT_EQ(cell.representative.x, 0) << to_string(cell.representative);
    EXPECT_GE(cell.representative.z, 0) << to_string(cell.representative);
  }
  for (const Vec3& d : {Vec3{0, 1, 0}, Vec3{0, -1, 0}, Vec3{0, 0, 1}})
    straight_up_slides |= std::any_of(slider.begin(), slider.end(), [&](size_t c) { return table.cells()[c].representative == d; });
  EXPECT_EQ(slider_top, 1);
  EXPECT_TRUE(straight_up_slides);  // the half circle's ends (along the channel) are vertices
  for (size_t c : block) {
    block_top = std::max(block_top, table.cells()[c].dimension);
    EXPECT_GE(table.cells()[c].representative.z, 0);
  }
  EXPECT_EQ(block_top, 2);
  // The same on the old cells, with the peg's vertex among many more cells.
  BlockingTable old = build_cone_table(a, {}, nullptr, {.region_boundaries = false, .merge_pieces = false, .hull_shortcut = false});
  std::vector<size_t> old_peg = old.removable(2, all);
  ASSERT_EQ(old_peg.size(), 1u);
  EXPECT_EQ(old.cells()[old_peg[0]].representative, (Vec3{0, 0, 1}));
  EXPECT_LT(table.cell_count(), old.cell_count());
}

TEST(BoundaryCells, TheMemoryLimitRefusesATableBeforeItIsBuilt) {
  Assembly a = datasets::log_cabin(4);
  BlockingTable t = build_cone_table(a);
  const double need = t.bytes();  // its cells and its distinct graphs
  EXPECT_LT(t.graph_count(), t.cell_count());
  EXPECT_THROW(build_cone_table(a, {}, nullptr, {.memory_limit_bytes = need / 2}), LimitError);
  EXPECT_EQ(build_cone_table(a, {}, nullptr, {.memory_limit_bytes = need}), t);
  // The arrangement of every circle is refused on its bound, before the arrangement is computed.
  EXPECT_THROW(build_cone_table(a, {}, nullptr, {.region_boundaries = false, .merge_pieces = false, .hull_shortcut = false, .memory_limit_bytes = need}), LimitError);
}

TEST(NdbgRegions, TwoStackedBoxesHaveAnUpperALowerAndAnEquatorRegion) {
  Assembly a = assembled({boxes("top", {{{0, 0, 0}, {1, 1, 1}}}), boxes("bottom", {{{0, 0, -1}, {1, 1, 0}}})});
  BlockingTable table = build_cone_table(a);
  std::vector<NdbgRegion> regions = ndbg_regions(table);
  std::map<int, size_t> by_dimension;
  for (const NdbgRegion& r : regions) ++by_dimension[r.dimension];
  EXPECT_EQ(by_dimension, (std::map<int, size_t>{{1, 1}, {2, 2}}));
  for (const NdbgRegion& r : regions)
    for (size_t c : r.cells)
      EXPECT_EQ(table.blockers(0, c, Scope::global), table.blockers(0, r.representative, Scope::global));
}

TEST(NdbgRegions, EachRegionHasOneGraphAndNeighbouringRegionsDiffer) {
  std::mt19937 rng(5);
  for (int k = 0; k < 30; ++k) {
    Assembly a = datasets::random_assembly(rng, {3 + k % 4, 2 + k % 3, k % 2 == 0, false});
    BlockingTable t = build_cone_table(a);
    std::vector<NdbgRegion> regions = ndbg_regions(t);
    std::vector<size_t> region_of(t.cell_count());
    size_t cells = 0;
    for (size_t r = 0; r < regions.size(); ++r) {
      cells += regions[r].cells.size();
      for (size_t c : regions[r].cells) {
        region_of[c] = r;
        for (size_t p = 0; p < t.part_count(); ++p)
          EXPECT_EQ(t.blockers(p, c, Scope::global), t.blockers(p, regions[r].representative, Scope::global));
      }
    }
    EXPECT_EQ(cells, t.cell_count());
    // Maximal: two incident cells in different regions have different graphs.
    for (const CellIncidence& i : t.incidences()) {
      if (region_of[i.lower] == region_of[i.higher]) continue;
      bool differ = false;
      for (size_t p = 0; p < t.part_count(); ++p) differ |= t.blockers(p, i.lower, Scope::global) != t.blockers(p, i.higher, Scope::global);
      EXPECT_TRUE(differ) << "assembly " << k;
    }
  }
}

}  // namespace
}  // namespace apart
