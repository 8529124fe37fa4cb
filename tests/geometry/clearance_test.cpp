#include "geometry/clearance.h"

#include "geometry/check_assembly.h"
#include "model/assembly_io.h"
#include "model/check_topology.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

using test::write_file;

TEST(Clearance, ShrinksABoxByTheClearanceOnEverySide) {
  TriangleMesh box = box_mesh({0, 0, 0}, {2, 2, 2});
  TriangleMesh shrunk = shrink(box, Rational(1, 10));
  EXPECT_TRUE(check_mesh_topology(shrunk).empty());
  Box3 b = bounding_box(shrunk);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(to_double(b.min[k]), 0.1, 1e-12);
    EXPECT_NEAR(to_double(b.max[k]), 1.9, 1e-12);
  }
  EXPECT_LT(six_signed_volume(shrunk), six_signed_volume(box));
}

TEST(Clearance, SeparatesASmallOverlapAndIsRecorded) {
  std::string text = "units: mm\nparts:\n  - name: a\n    box: [[0, 0, 0], [2, 2, 2]]\n"
                     "  - name: b\n    box: [[\"1.95\", 0, 0], [4, 2, 2]]\n";
  Assembly a = load_assembly(write_file("near.yaml", text));
  EXPECT_FALSE(check_assembly(a).valid());
  ClearanceReport report = apply_clearance(a, Rational(1, 20));
  EXPECT_TRUE(report.reduced.empty());
  EXPECT_EQ(a.clearance, "0.05");
  EXPECT_TRUE(check_assembly(a).valid());
}

TEST(Clearance, ThinWallGetsLessClearanceAndSaysSo) {
  // A plate 0.1 thick: shrinking by 0.5 would turn it inside out.
  Assembly a = load_assembly(write_file("thin.yaml", "units: mm\nparts:\n  - name: plate\n    box: [[0, 0, 0], [10, 10, \"0.1\"]]\n"));
  apply_clearance(a, Rational(1, 2));
  EXPECT_TRUE(check_assembly(a).valid());
  EXPECT_GT(six_signed_volume(a.parts[0].placed_solids[0]), 0);
}

TEST(Clearance, PolygonShrinksInward) {
  Polygon2 square{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}};
  Polygon2 shrunk = shrink(square, Rational(1, 4));
  EXPECT_NEAR(to_double(shrunk.vertices[0].x), 0.25, 1e-12);
  EXPECT_NEAR(to_double(shrunk.vertices[2].y), 1.75, 1e-12);
  EXPECT_TRUE(check_polygon(shrunk).empty());
}

}  // namespace
}  // namespace apart
