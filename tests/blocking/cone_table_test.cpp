// Golden tests of the cone engine on the shipped datasets and hand-made cases.
#include "blocking/cone_table.h"

#include "blocking/separation.h"
#include "model/assembly_io.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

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

TEST(ConeTable, FiniteDirectionSetsAreCellsOfTheirOwn) {
  Assembly a = load_assembly(test::dataset("peg-blind-hole/assembly.yaml"));
  BlockingTable t = build_cone_table(a, {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, 0, 7}});
  EXPECT_FALSE(t.continuous());
  EXPECT_EQ(t.removable(1, all_parts(2)), (std::vector<size_t>{0, 3}));
}

}  // namespace
}  // namespace apart
