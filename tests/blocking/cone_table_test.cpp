// Golden tests of the cone engine on the shipped datasets and hand-made cases.
#include "blocking/certify.h"
#include "blocking/cone_table.h"

#include "blocking/separation.h"
#include "blocking/mesh_table.h"
#include "core/error.h"
#include "geometry/clearance.h"
#include "datasets/families.h"
#include "datasets/random_cells.h"
#include "model/assembly_io.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <set>

namespace apart {
namespace {

std::vector<Vec3> free_directions(const BlockingTable& t, size_t part, const PartSet& remaining, Scope s = Scope::global) {
  std::vector<Vec3> out;
  for (size_t c : t.removable(part, remaining, s)) out.push_back(t.cells()[c].representative);
  return out;
}

TEST(ConeTable, BoxOnPlateIsFreeInTheClosedUpperHemisphere) {
  Assembly a = load_assembly(test::write_file("plate.yaml", R"(units: mm
parts:
  - name: plate
    box: [[0, 0, 0], [10, 10, 1]]
  - name: box
    box: [[2, 2, 1], [4, 4, 3]]
)"));
  BlockingTable t = build_cone_table(a);
  PartSet all = all_parts(2);
  size_t free = 0;
  for (size_t c = 0; c < t.cell_count(); ++c) {
    bool is_free = !t.blockers(1, c, Scope::local).intersects(all);
    EXPECT_EQ(is_free, t.cells()[c].representative.z >= 0) << to_string(t.cells()[c].representative);
    free += is_free;
  }
  EXPECT_GT(free, 0u);
  // Globally the plate also blocks nothing upwards; downwards everything that lands on it.
  for (size_t c = 0; c < t.cell_count(); ++c) {
    if (t.cells()[c].representative == Vec3{0, 0, -1}) {
      EXPECT_TRUE(t.blockers(1, c, Scope::global).test(0));
    }
  }
}

TEST(ConeTable, PegInBlindHoleLeavesOnlyUpTheAxis) {
  BlockingTable t = build_cone_table(load_assembly(test::dataset("peg-blind-hole/assembly.yaml")));
  auto free = t.removable(1, all_parts(2));
  ASSERT_EQ(free.size(), 1u);
  EXPECT_EQ(t.cells()[free[0]].representative, (Vec3{0, 0, 1}));
  EXPECT_EQ(t.cells()[free[0]].dimension, 0) << "a vertex cell";
}

TEST(ConeTable, PegInThroughHoleLeavesAlongBothAxisDirections) {
  BlockingTable t = build_cone_table(load_assembly(test::dataset("peg-through-hole/assembly.yaml")));
  auto free = free_directions(t, 1, all_parts(2));
  ASSERT_EQ(free.size(), 2u);
  EXPECT_NE(std::find(free.begin(), free.end(), Vec3{0, 0, 1}), free.end());
  EXPECT_NE(std::find(free.begin(), free.end(), Vec3{0, 0, -1}), free.end());
}

void expect_interlocked(const BlockingTable& t) {
  size_t n = t.part_count();
  PartSet all = all_parts(n);
  for (size_t p = 0; p < n; ++p) EXPECT_TRUE(t.removable(p, all).empty()) << t.part_names()[p];
  // No proper subassembly separates in any cell: every subset, checked directly.
  for (unsigned long mask = 1; mask + 1 < (1ul << n); ++mask) {
    PartSet subset(n, mask);
    EXPECT_TRUE(t.separable(subset, all).empty()) << to_string(subset, t.part_names());
  }
  for (size_t c = 0; c < t.cell_count(); ++c) EXPECT_FALSE(separating_subassembly(t, c, all).has_value());
}

TEST(ConeTable, InterlockedAssembliesHaveNoFreePartAndNoSeparableSubassembly) {
  expect_interlocked(build_cone_table(load_assembly(test::dataset("interlocked-three/assembly.yaml"))));
  expect_interlocked(build_cone_table(load_assembly(test::dataset("2d-interlocked/assembly.yaml"))));
}

TEST(ConeTable, TwoDimensionalPegLeavesUpwardsOnly) {
  BlockingTable t = build_cone_table(load_assembly(test::dataset("2d-peg-in-slot/assembly.yaml")));
  auto free = free_directions(t, 1, all_parts(2));
  ASSERT_EQ(free, (std::vector<Vec3>{{0, 1, 0}}));
}

TEST(ConeTable, LPartLeavesInTheQuarterBetweenMinusXAndPlusZ) {
  BlockingTable t = build_cone_table(load_assembly(test::dataset("l-in-slot/assembly.yaml")));
  for (const Vec3& d : free_directions(t, 1, all_parts(2))) {
    EXPECT_EQ(d.y, 0);
    EXPECT_LE(d.x, 0);
    EXPECT_GE(d.z, 0);
  }
  auto free = free_directions(t, 1, all_parts(2));
  EXPECT_NE(std::find(free.begin(), free.end(), Vec3{-1, 0, 0}), free.end());
  EXPECT_NE(std::find(free.begin(), free.end(), Vec3{0, 0, 1}), free.end());
}

TEST(ConeTable, ThreadedScrewMustGoFirst) {
  Assembly a = load_assembly(test::dataset("screw-two-plates/assembly.yaml"));
  BlockingTable t = build_cone_table(a);
  size_t bottom = *a.find("bottom_plate"), top = *a.find("top_plate"), screw = *a.find("screw");
  PartSet all = all_parts(3);
  EXPECT_EQ(free_directions(t, screw, all), (std::vector<Vec3>{{0, 0, 1}}));
  EXPECT_TRUE(t.removable(top, all).empty());
  PartSet plates = all;
  plates.reset(screw);
  EXPECT_FALSE(t.removable(top, plates).empty()) << "the top plate lifts off once the screw is out";
  // The plates cannot be pulled apart with the screw in: the annotation blocks the bottom plate.
  PartSet top_and_screw(3);
  top_and_screw.set(top).set(screw);
  EXPECT_TRUE(t.separable(single_part(3, bottom), all).empty());
  // Geometry alone (Costa 2018): the bottom plate can slide off downwards with the screw in.
  a.annotations.clear();
  BlockingTable geometric = build_cone_table(a);
  EXPECT_FALSE(geometric.separable(top_and_screw, all).empty());
}

// A screw in a plate with its thread modelled as material: a shank 1 wider than the plate's
// hole (they overlap by 12^2 - 10^2 = 44 a unit of depth, 10 deep). Unstated, the overlap is
// refused. Stated (intended_overlaps, as the pipeline's check finds it), the pair blocks in every
// cell before the joint applies; the axis is a cell of its own, and the screw unscrews there and
// only there, over continuous cells as along the cube's directions.
TEST(ConeTable, AThreadModelledAsMaterialUnscrewsAlongItsAxisOnly) {
  Assembly a = load_assembly(test::write_file("thread.yaml", R"(units: mm
parts:
  - name: plate
    pieces:
      - box: [[0, 0, 0], [15, 40, 10]]
      - box: [[25, 0, 0], [40, 40, 10]]
      - box: [[15, 0, 0], [25, 15, 10]]
      - box: [[15, 25, 0], [25, 40, 10]]
  - name: screw
    fastener: screw
    pieces:
      - box: [[10, 10, 10], [30, 30, 15]]  # head, on the plate
      - box: [[14, 14, 0], [26, 26, 10]]   # shank with its thread
annotations:
  - {threaded: [screw, plate], axis: [0, 0, 1]}
)"));
  const size_t plate = *a.find("plate"), screw = *a.find("screw");
  EXPECT_THROW(build_cone_table(a), InputError);
  ConeTableOptions options;
  options.intended_overlaps = {{plate, screw}};
  const BlockingTable t = build_cone_table(a, {}, nullptr, options);
  EXPECT_EQ(free_directions(t, screw, all_parts(2)), (std::vector<Vec3>{{0, 0, 1}}));
  EXPECT_TRUE(free_directions(t, plate, all_parts(2)).empty());
  const std::vector<Vec3> cube = cube_directions(3);
  const BlockingTable at_cube = build_cone_table(a, cube, nullptr, options);
  for (size_t c = 0; c < cube.size(); ++c) {
    EXPECT_EQ(at_cube.blockers(screw, c, Scope::global).test(plate), !(cube[c] == Vec3{0, 0, 1})) << to_string(cube[c]);
    EXPECT_TRUE(at_cube.blockers(plate, c, Scope::global).test(screw)) << to_string(cube[c]);
  }
  // The certificate leaves the joint's pair to the joint: the mesh engine reads the thread's
  // material as free to go down through the plate, so comparing that pair would fail (tried).
  options.probes = cube;
  EXPECT_NO_THROW(certify_probes(a, build_cone_table(a, {}, nullptr, options)));
}

TEST(ConeTable, FiniteDirectionSetsAreCellsOfTheirOwn) {
  Assembly a = load_assembly(test::dataset("peg-blind-hole/assembly.yaml"));
  BlockingTable t = build_cone_table(a, {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, 0, 7}});
  EXPECT_FALSE(t.continuous());
  EXPECT_EQ(t.removable(1, all_parts(2)), (std::vector<size_t>{0, 3}));
}

// Two ways of building the same continuous table agree: at every cell of each (all dimensions,
// exact representatives) its global and local blockers are those of the engine on a finite
// direction set (every piece pair coned: the definition) at those directions, built the other
// way; and both tables have the same set of blocking graphs over all cells and over the faces
// (a region one of them lost, say a free opening inside a blocked cone, shows there).
void expect_same_blocking(const Assembly& assembly, const ConeTableOptions& a, const ConeTableOptions& b, const std::string& what) {
  auto representatives = [](const BlockingTable& t) {
    std::vector<Vec3> out;
    for (const DirectionCell& c : t.cells()) out.push_back(c.representative);
    return out;
  };
  auto graph = [](const BlockingTable& t, size_t c) {
    std::string key;
    for (size_t p = 0; p < t.part_count(); ++p)
      for (Scope s : {Scope::global, Scope::local}) key += to_string(t.blockers(p, c, s), t.part_names()) + ";";
    return key;
  };
  auto graphs = [&](const BlockingTable& t, bool faces_only) {
    std::set<std::string> out;
    for (size_t c = 0; c < t.cell_count(); ++c)
      if (!faces_only || t.cells()[c].dimension == 2) out.insert(graph(t, c));
    return out;
  };
  auto expect_same = [&](const BlockingTable& x, const BlockingTable& y, const std::string& cells) {
    ASSERT_EQ(x.cell_count(), y.cell_count()) << what;
    for (size_t c = 0; c < x.cell_count(); ++c)
      ASSERT_EQ(graph(x, c), graph(y, c)) << assembly.source << ", " << what << ", " << cells << ": along " << to_string(x.cells()[c].representative);
  };
  const BlockingTable with_a = build_cone_table(assembly, {}, nullptr, a), with_b = build_cone_table(assembly, {}, nullptr, b);
  expect_same(with_a, build_cone_table(assembly, representatives(with_a), nullptr, b), "cells of the first");
  expect_same(with_b, build_cone_table(assembly, representatives(with_b), nullptr, a), "cells of the second");
  EXPECT_EQ(graphs(with_a, false), graphs(with_b, false)) << assembly.source << ", " << what << ": graphs of all cells";
  EXPECT_EQ(graphs(with_a, true), graphs(with_b, true)) << assembly.source << ", " << what << ": graphs of the faces";
}

// Merging a part's convex pieces whose union is convex changes no blocking. Some pieces must merge
// (the test could not fail else).
TEST(ConeTable, MergedPiecesBlockAsThePiecesGiven) {
  std::mt19937 rng(17);
  std::vector<Assembly> cases = {datasets::woodpile(4, 3), datasets::log_cabin(4), datasets::plate_stack(2)};
  for (int k = 0; k < 12; ++k) cases.push_back(datasets::random_assembly(rng, {5 + k % 4, 2 + k % 2, k % 2 == 0, k % 3 == 1}));
  size_t merged = 0;
  for (const Assembly& a : cases) {
    ConeTableStats stats;
    build_cone_table(a, {}, &stats);
    merged += stats.merged_pieces;
    expect_same_blocking(a, {}, {.merge_pieces = false}, "merged against as given");
  }
  EXPECT_GT(merged, 20u);
  std::cout << "[ pieces   ] " << merged << " pieces merged\n";
}

// A part pair decided by its hulls' cone (hull_shortcut) blocks as all of its piece pairs do: plate
// stacks (plates two apart: the corner strips cover the hulls' cone), woodpiles and log cabins
// with layers apart, random assemblies. Some pairs must be decided so (else the test is void).
TEST(ConeTable, PairsDecidedByTheirHullsBlockAsEveryPiecePair) {
  std::mt19937 rng(23);
  std::vector<Assembly> cases = {datasets::plate_stack(3), datasets::plate_stack(4), datasets::woodpile(9, 3), datasets::log_cabin(9)};
  // A frame of eight boxes far above a small block of two: the block rises through the frame's
  // opening, inside the hulls' cone. The frame's corner boxes alone leave the sides uncovered;
  // so do all eight pieces (the opening): the pair must not be decided by its hulls.
  cases.push_back(load_assembly(test::write_file("frame.yaml", R"(units: mm
parts:
  - name: frame
    pieces:
      - box: [[0, 0, 10], [1, 1, 11]]
      - box: [[1, 0, 10], [2, 1, 11]]
      - box: [[2, 0, 10], [3, 1, 11]]
      - box: [[0, 1, 10], [1, 2, 11]]
      - box: [[2, 1, 10], [3, 2, 11]]
      - box: [[0, 2, 10], [1, 3, 11]]
      - box: [[1, 2, 10], [2, 3, 11]]
      - box: [[2, 2, 10], [3, 3, 11]]
  - name: block
    pieces:
      - box: [[1.25, 1.25, 0], [1.5, 1.75, 0.5]]
      - box: [[1.5, 1.25, 0], [1.75, 1.75, 0.5]]
)")));
  for (int k = 0; k < 10; ++k) cases.push_back(datasets::random_assembly(rng, {7 + k % 4, 3 + k % 2, k % 2 == 0, k % 3 == 1}));
  size_t decided = 0;
  for (const Assembly& a : cases) {
    ConeTableStats stats;
    build_cone_table(a, {}, &stats, {.merge_pieces = false});
    decided += stats.hull_pairs;
    expect_same_blocking(a, {.merge_pieces = false}, {.merge_pieces = false, .hull_shortcut = false}, "hulls against every piece pair");
  }
  EXPECT_GT(decided, 10u);
  std::cout << "[ pairs    ] " << decided << " part pairs decided by their hulls\n";
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

// Far piece pairs whose box difference a computed cone of their part pair already holds are not
// coned (blocking/piece_pair_order.h): the table blocks as with every piece pair coned, on stacks
// and piles (many far pieces), a drilled plate stack with bolts through it, and random assemblies
// turned by rational rotations. Some pairs must be left out (else the test is void).
TEST(ConeTable, FarPiecePairsLeftUnconedBlockAsEveryPiecePair) {
  std::mt19937 rng(36);
  std::vector<Assembly> cases = {datasets::plate_stack(3), datasets::woodpile(6, 3), datasets::log_cabin(6)};
  for (int k = 0; k < 10; ++k) cases.push_back(datasets::random_assembly(rng, {7 + k % 4, 3 + k % 2, k % 2 == 0, k % 3 == 1}));
  size_t left_out = 0;
  for (const Assembly& a : cases) {
    ConeTableStats stats;
    build_cone_table(a, {}, &stats, {.merge_pieces = false, .hull_shortcut = false});
    left_out += stats.premasked_pairs;
    expect_same_blocking(a, {.merge_pieces = false, .hull_shortcut = false},
                         {.merge_pieces = false, .hull_shortcut = false, .premask_far_pieces = false}, "far pairs left out against every pair");
  }
  EXPECT_GT(left_out, 100u);
  std::cout << "[ pairs    ] " << left_out << " piece pairs left uncomputed\n";
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

// Copies of the drilled block (one non-convex genus-1 mesh) and boxes through and beside them,
// placed at random and shrunk by a clearance so that no two parts touch: every pair not both
// convex is coned from its boundaries' convolution (geometry/convolution.h), axis-aligned (many
// patch cones meeting along shared arcs and corners: fails when the table reads the union of the
// open cones, tried) and turned. Tables with and without the patches block alike (cells of each
// evaluated by the other), and both agree with the mesh engine, which shares no code with them,
// along the cube's directions.
Assembly scattered_blocks(std::mt19937& rng, int blocks, bool turned = false) {
  const Assembly one = load_assembly(test::dataset("peg-through-hole/assembly.yaml"));
  Assembly out;
  out.source = "scattered blocks";
  std::uniform_int_distribution<int> jitter(0, 6);
  for (int b = 0; b < blocks; ++b) {
    const int dx = jitter(rng), dy = jitter(rng), dz = jitter(rng);  // drawn in this order on every compiler
    const Vec3 at{Rational(40 * b + dx), Rational(dy), Rational(30 * (b % 2) + dz)};
    for (const Part& source : one.parts) {
      Part p = source;
      p.name = source.name + std::to_string(b);
      p.fixed = false;
      for (TriangleMesh& mesh : p.placed_solids)
        for (Vec3& v : mesh.vertices) {
          v = v + at;
          // Turned off the axes by the 3-4-5 rotations about z, then about x (exact rationals):
          // no face stays parallel to a coordinate plane.
          if (turned) {
            v = Vec3{(3 * v.x - 4 * v.y) / 5, (4 * v.x + 3 * v.y) / 5, v.z};
            v = Vec3{v.x, (3 * v.y - 4 * v.z) / 5, (4 * v.y + 3 * v.z) / 5};
          }
        }
      out.parts.push_back(std::move(p));
    }
  }
  apply_clearance(out, Rational(1, 4));
  return out;
}

// A dart (a concave quadrilateral (0,0), (12,3), (4,4), (3,12) extruded 5 high): its edges at
// (12,3) and (3,12) are sharp, their faces' normals over a quarter turn apart, and its edge at
// (4,4) reflex. (An edge patch's outward sense read from the sum of its two primitive face
// normals, not from their arc, fails the drilled blocks below, tried; these darts pass with it.)
Part dart(const std::string& name, const Vec3& at, bool turned) {
  const std::vector<std::pair<int, int>> corners = {{0, 0}, {12, 3}, {4, 4}, {3, 12}};
  TriangleMesh m;
  for (int z : {0, 5})
    for (const auto& [x, y] : corners) {
      Vec3 v = Vec3{Rational(x), Rational(y), Rational(z)} + at;
      if (turned) {
        v = Vec3{(3 * v.x - 4 * v.y) / 5, (4 * v.x + 3 * v.y) / 5, v.z};
        v = Vec3{v.x, (3 * v.y - 4 * v.z) / 5, (4 * v.y + 3 * v.z) / 5};
      }
      m.vertices.push_back(v);
    }
  m.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}};  // bottom (down), top (up); (4,4) the reflex corner
  for (uint32_t k = 0; k < 4; ++k) {
    const uint32_t next = (k + 1) % 4;
    m.triangles.push_back({k, next, 4 + next});
    m.triangles.push_back({k, 4 + next, 4 + k});
  }
  Part p;
  p.name = name;
  p.solids = {m};
  p.placed_solids = {m};
  return p;
}

TEST(ConeTable, BoundaryPatchesOfSharpEdgesBlockAsConvexPieces) {
  std::mt19937 rng(3637);
  std::uniform_int_distribution<int> jitter(0, 9);
  size_t patch_pairs = 0;
  for (int k = 0; k < 4; ++k) {
    Assembly a;
    a.source = "darts";
    for (int d = 0; d < 3; ++d) {
      const int dx = jitter(rng), dy = jitter(rng), dz = jitter(rng);
      a.parts.push_back(dart("dart" + std::to_string(d), Vec3{Rational(16 * d + dx), Rational(dy), Rational(8 * (d % 2) + dz)}, k % 2 == 1));
    }
    apply_clearance(a, Rational(1, 4));
    ConeTableStats stats;
    build_cone_table(a, {}, &stats, {.boundary_patches = true});
    patch_pairs += stats.patch_pairs;
    expect_same_blocking(a, {.boundary_patches = true}, {.boundary_patches = false}, "sharp patches against convex pieces");
  }
  EXPECT_GT(patch_pairs, 4u);
}

TEST(ConeTable, BoundaryPatchesBlockAsConvexPiecesAndAsTheMeshEngine) {
  std::mt19937 rng(3636);
  size_t patch_pairs = 0;
  for (int k = 0; k < 6; ++k) {
    const Assembly a = scattered_blocks(rng, 2 + k % 2, k >= 4);
    ConeTableStats stats;
    build_cone_table(a, {}, &stats, {.boundary_patches = true});
    patch_pairs += stats.patch_pairs;
    expect_same_blocking(a, {.boundary_patches = true}, {.boundary_patches = false}, "boundary patches against convex pieces");
    expect_same_blocking(a, {.boundary_patches = true}, {.boundary_patches = true, .project_patch_unions = false},
                         "the patches' unions joined on the cube's faces against their rims' arrangement");
    const std::vector<Vec3> cube = cube_directions(3);
    const BlockingTable from_patches = build_cone_table(a, cube, nullptr, {.boundary_patches = true});
    const BlockingTable meshes = build_mesh_table(a, cube);
    for (size_t c = 0; c < cube.size(); ++c)
      for (size_t p = 0; p < a.parts.size(); ++p)
        for (Scope s : {Scope::global, Scope::local})
          ASSERT_EQ(to_string(from_patches.blockers(p, c, s), meshes.part_names()), to_string(meshes.blockers(p, c, s), meshes.part_names()))
              << "case " << k << ", part " << a.parts[p].name << " along " << to_string(cube[c]);
  }
  EXPECT_GT(patch_pairs, 4u);
}

}  // namespace
}  // namespace apart
