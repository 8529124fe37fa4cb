#include "geometry/clearance.h"

#include "geometry/check_assembly.h"
#include "model/assembly_io.h"
#include "model/check_topology.h"
#include "model/integer_coordinates.h"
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

TEST(Clearance, ShrunkPointsShareOneDecimalDenominator) {
  // The offsets are computed in doubles; the points land on a 10^-9 grid (finer for a clearance
  // under 10^-6), so the shrunk solid has integer coordinates over one small denominator.
  TriangleMesh box = box_mesh({0, 0, 0}, {Rational(7, 3), 2, 2});
  std::optional<IntegerCoordinates> on_grid = integer_coordinates(shrink(box, Rational(1, 10)).vertices, 53);
  ASSERT_TRUE(on_grid.has_value());
  EXPECT_EQ(mpz_class(1000000000) % on_grid->denominator, 0);
  std::optional<IntegerCoordinates> finer = integer_coordinates(shrink(box, Rational(1, 10000000)).vertices, 62);
  ASSERT_TRUE(finer.has_value());
  EXPECT_EQ(mpz_class("10000000000") % finer->denominator, 0);
  EXPECT_NE(mpz_class(1000000000) % finer->denominator, 0);
  Box3 b = bounding_box(shrink(box, Rational(1, 10000000)));
  EXPECT_EQ(b.min.x, Rational(1, 10000000));
  EXPECT_EQ(b.max.x, Rational("23333332333/10000000000"));  // 7/3 - 10^-7 to ten places
}

TEST(Clearance, SeparatesASmallOverlapAndIsRecorded) {
  std::string text = "units: mm\nparts:\n  - name: a\n    box: [[0, 0, 0], [2, 2, 2]]\n"
                     "  - name: b\n    box: [[\"1.95\", 0, 0], [4, 2, 2]]\n";
  Assembly a = load_assembly(write_file("near.yaml", text));
  EXPECT_FALSE(check_assembly(a).valid());
  ClearanceReport report = apply_clearance(a, Rational(1, 20));
  EXPECT_TRUE(report.reduced.empty());
  ASSERT_TRUE(a.clearance);
  EXPECT_EQ(*a.clearance, Rational(1, 20));
  EXPECT_TRUE(check_assembly(a).valid());
}

TEST(Clearance, ThinWallGetsLessClearanceAndSaysSo) {
  // A plate 0.1 thick beside a block: shrinking the plate by 0.5 would turn it inside out; it
  // gets less, the block all of it, and the report says which.
  Assembly a = load_assembly(write_file("thin.yaml", "units: mm\nparts:\n  - name: plate\n    box: [[0, 0, 0], [10, 10, \"0.1\"]]\n"
                                                     "  - name: block\n    box: [[0, 0, 1], [10, 10, 11]]\n"));
  ClearanceReport report = apply_clearance(a, Rational(1, 2));
  ASSERT_FALSE(report.reduced.empty());
  EXPECT_EQ(report.reduced[0].rfind("part 'plate'", 0), 0u) << report.reduced[0];
  for (const std::string& line : report.reduced) EXPECT_EQ(line.find("block"), std::string::npos) << line;
  EXPECT_TRUE(check_assembly(a).valid());
  EXPECT_GT(six_signed_volume(a.parts[0].placed_solids[0]), 0);
}

TEST(Clearance, MoreThanAnySolidCanTakeIsRefused) {
  // 1000 on 1 mm boxes used to be cut down to 0.136 without a word.
  std::string text = "units: mm\nparts:\n  - name: a\n    box: [[0, 0, 0], [1, 1, 1]]\n"
                     "  - name: b\n    box: [[1, 0, 0], [2, 1, \"1.5\"]]\n";
  Assembly a = load_assembly(write_file("big-clearance.yaml", text));
  try {
    apply_clearance(a, Rational(1000));
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("clearance 1000 is more than every solid can take: the thickest solid's smallest "
                                         "bounding-box side is 1,"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(bounding_box(a.parts[0].placed_solids[0]).max.x, 1);  // untouched
  EXPECT_THROW(apply_clearance(a, Rational(1, 2)), std::invalid_argument);  // exactly half: nothing left
  EXPECT_NO_THROW(apply_clearance(a, Rational(49, 100)));
}

TEST(Clearance, VerticesHeldBackByAltitudesAreReported) {
  // Clearance 0.4 on a unit box: a vertex may move a third of the smallest altitude (sqrt(2)/6
  // along the diagonal normal, 0.136 per face), not the 0.4 asked for; every vertex says so.
  Assembly a = load_assembly(write_file("held-back.yaml", "units: mm\nparts:\n  - name: a\n    box: [[0, 0, 0], [1, 1, 1]]\n"));
  ClearanceReport report = apply_clearance(a, Rational(2, 5));
  ASSERT_EQ(report.reduced.size(), 2u);
  EXPECT_EQ(report.reduced[0], "part 'a': 8 of 8 vertices moved less than the clearance, the least by 0.136");
  EXPECT_NE(report.reduced[1].find("a third of its triangles' smallest altitude"), std::string::npos);
  EXPECT_NEAR(to_double(bounding_box(a.parts[0].placed_solids[0]).min.x), 0.136083, 1e-6);
  // A clearance the triangles allow is applied in full, silently.
  Assembly b = load_assembly(write_file("held-back-small.yaml", "units: mm\nparts:\n  - name: a\n    box: [[0, 0, 0], [1, 1, 1]]\n"));
  EXPECT_TRUE(apply_clearance(b, Rational(1, 10)).reduced.empty());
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
