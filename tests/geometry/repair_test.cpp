#include "geometry/repair.h"

#include "model/check_topology.h"

#include "support/test_support.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

using test::tetrahedron;

TEST(Repair, DropsCollapsedTriangles) {
  TriangleMesh m = tetrahedron();
  m.triangles.push_back({1, 3, 3});
  EXPECT_FALSE(check_mesh_topology(m).empty());
  EXPECT_EQ(drop_collapsed_triangles(m), 1u);
  EXPECT_TRUE(check_mesh_topology(m).empty());
}

TEST(Repair, FillsSmallHolesExactly) {
  TriangleMesh box = box_mesh({0, 0, 0}, {1, 1, 1});
  Rational volume = six_signed_volume(box);
  TriangleMesh open = box;
  open.triangles.erase(open.triangles.begin(), open.triangles.begin() + 2);  // the bottom square
  EXPECT_EQ(check_mesh_topology(open).front().defect, Defect::open_boundary);
  EXPECT_EQ(fill_small_holes(open, 16), 1u);
  EXPECT_TRUE(check_mesh_topology(open).empty());
  EXPECT_EQ(six_signed_volume(open), volume);
}

// A fin: a box with a sliver triangle hanging on one of its edges from both sides (as OpenCASCADE
// emits where a thread ends on a face), which makes that edge non-manifold. Dropping the pair
// gives the box back, volume unchanged; a triangle given twice in the same order is no fin.
TEST(Repair, DropsFinsOnANonManifoldEdge) {
  TriangleMesh box = box_mesh({0, 0, 0}, {1, 1, 1});
  const Rational volume = six_signed_volume(box);
  TriangleMesh finned = box;
  const uint32_t tip = static_cast<uint32_t>(finned.vertices.size());
  finned.vertices.push_back({Rational(1, 2), Rational(-1, 3), 0});
  const auto edge = finned.triangles.front();
  finned.triangles.push_back({edge[0], edge[1], tip});
  finned.triangles.push_back({edge[1], edge[0], tip});
  ASSERT_FALSE(check_mesh_topology(finned).empty());
  EXPECT_EQ(six_signed_volume(finned), volume);
  EXPECT_EQ(drop_fins(finned), 1u);
  EXPECT_EQ(finned.triangles, box.triangles);
  TriangleMesh doubled = box;
  doubled.triangles.push_back(doubled.triangles.front());
  EXPECT_EQ(drop_fins(doubled), 0u);
}

TEST(Repair, LeavesLargeHolesOpen) {
  TriangleMesh open = box_mesh({0, 0, 0}, {1, 1, 1});
  open.triangles.erase(open.triangles.begin(), open.triangles.begin() + 2);
  EXPECT_EQ(fill_small_holes(open, 3), 0u);
  EXPECT_EQ(check_mesh_topology(open).front().defect, Defect::open_boundary);
}

TEST(Repair, ParsesRepairNames) {
  RepairOptions all = parse_repairs({"all"});
  EXPECT_TRUE(all.collapsed && all.fins && all.holes);
  RepairOptions one = parse_repairs({"holes"});
  EXPECT_TRUE(one.holes && !one.collapsed);
  EXPECT_THROW(parse_repairs({"glue"}), std::invalid_argument);
}

}  // namespace
}  // namespace apart
