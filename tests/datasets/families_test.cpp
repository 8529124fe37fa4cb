// The generated families are what their comments say: checked through both blocking engines.
#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"
#include "blocking/separation.h"
#include "datasets/families.h"
#include "geometry/check_assembly.h"

#include <gtest/gtest.h>

#include <set>

namespace apart {
namespace {

// Log cabin of 9 sticks (3 layers; layers 0 and 2 along x, layer 1 along y), derived by hand:
// the middle layer is locked in every cell. A bottom stick is held only by the notch walls
// against the sticks above (blocking +-x), so it leaves within the closed lower half of the great
// circle x = 0 (sliding along y only outwards, past no neighbour); a top stick has no notches, the sticks below block
// it along +-y, so it leaves in the closed upper half of the great circle y = 0.
bool bottom_free(const Vec3& d) { return d.x == 0 && d.z <= 0; }
bool top_free(const Vec3& d) { return d.y == 0 && d.z >= 0; }

TEST(LogCabin, InnerLayerLockedOuterLayersSlideAlongTheirNotches) {
  Assembly a = datasets::log_cabin(9);
  AssemblyCheck check = check_assembly(a);
  EXPECT_TRUE(check.overlaps.empty());
  PartSet all = all_parts(a.parts.size());
  BlockingTable cones = build_cone_table(a, {});
  BlockingTable meshes = build_mesh_table(a, cube_directions(3));
  for (const BlockingTable* table : {&cones, &meshes}) {
    for (size_t p = 0; p < 9; ++p) {
      std::set<std::string> free;
      for (size_t c : table->removable(p, all)) {
        const Vec3& d = table->cells()[c].representative;
        free.insert(to_string(d));
        if (p < 3) EXPECT_TRUE(bottom_free(d)) << a.parts[p].name << " " << d;
        if (p >= 6) EXPECT_TRUE(top_free(d)) << a.parts[p].name << " " << d;
      }
      if (p >= 3 && p < 6) EXPECT_TRUE(free.empty()) << a.parts[p].name;
      // The cone engine's cells include the axis directions (vertex cells where circles cross).
      // Bottom sticks slide along y only outwards (the neighbours in their layer are in the way).
      std::vector<Vec3> expected = p < 3 ? std::vector<Vec3>{{0, 0, -1}} : std::vector<Vec3>{{0, 0, 1}, {1, 0, 0}, {-1, 0, 0}};
      if (p == 0) expected.push_back({0, -1, 0});
      if (p == 2) expected.push_back({0, 1, 0});
      if (p < 3 || p >= 6)
        for (const Vec3& d : expected) EXPECT_TRUE(free.count(to_string(d))) << a.parts[p].name << " " << d;
    }
  }
  // On the 26 cube directions: (0,-1,-1), (0,-1,0), (0,0,-1), (0,1,-1) for the first bottom
  // stick; (+-1,0,0), (+-1,0,1), (0,0,1) for a top one.
  EXPECT_EQ(meshes.removable(0, all).size(), 4u);
  EXPECT_EQ(meshes.removable(8, all).size(), 5u);
}

TEST(LogCabin, EighteenSticksOf126Boxes) {
  Assembly a = datasets::log_cabin(18);
  size_t boxes = 0;
  for (const Part& p : a.parts) boxes += p.solids.size();
  EXPECT_EQ(a.parts.size(), 18u);
  EXPECT_EQ(boxes, 126u);
}

// Tessellated cylinders, derived by hand. In the row, the first cylinder (radius 5, the next 12
// along x, 20 high) meets the second along every direction d with d.x > 0 among the cube's: the
// axis of the second passes within 12 / sqrt(2) < 10 of the line of motion, at a height shift
// below 20. Nothing touches, so d.x <= 0 is free (17 directions). In the stack each cylinder rests
// on the one below: the top one leaves along the closed upper half (17), sliding included.
TEST(Cylinders, RowAndStackLeaveAsArgued) {
  for (auto layout : {datasets::CylinderLayout::row, datasets::CylinderLayout::stack}) {
    Assembly a = datasets::cylinders(4, 25, layout);
    ASSERT_EQ(a.parts.size(), 4u);
    EXPECT_EQ(a.parts[0].placed_solids[0].triangles.size(), 96u);
    EXPECT_FALSE(a.parts[0].convex_pieces);
    const AssemblyCheck check = check_assembly(a);
    EXPECT_TRUE(check.overlaps.empty());
    EXPECT_TRUE(check.valid()) << (check.findings.empty() ? "" : check.findings.front().describe());
    const BlockingTable table = build_mesh_table(a, cube_directions(3));
    const size_t part = layout == datasets::CylinderLayout::row ? 0 : 3;
    const std::vector<size_t> free = table.removable(part, all_parts(4));
    EXPECT_EQ(free.size(), 17u);
    for (size_t c : free) {
      const Vec3& d = table.cells()[c].representative;
      EXPECT_TRUE(layout == datasets::CylinderLayout::row ? d.x <= 0 : d.z >= 0) << d;
    }
  }
}

}  // namespace
}  // namespace apart
