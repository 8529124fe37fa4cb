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

TEST(Repair, LeavesLargeHolesOpen) {
  TriangleMesh open = box_mesh({0, 0, 0}, {1, 1, 1});
  open.triangles.erase(open.triangles.begin(), open.triangles.begin() + 2);
  EXPECT_EQ(fill_small_holes(open, 3), 0u);
  EXPECT_EQ(check_mesh_topology(open).front().defect, Defect::open_boundary);
}

TEST(Repair, ParsesRepairNames) {
  RepairOptions all = parse_repairs({"all"});
  EXPECT_TRUE(all.collapsed && all.holes);
  RepairOptions one = parse_repairs({"holes"});
  EXPECT_TRUE(one.holes && !one.collapsed);
  EXPECT_THROW(parse_repairs({"glue"}), std::invalid_argument);
}

}  // namespace
}  // namespace apart
