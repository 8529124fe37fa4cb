#include "geometry/blocking_cone.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace apart {
namespace {

ConvexPiece box(const Vec3& lo, const Vec3& hi) {
  ConvexPiece p;
  for (int i = 0; i < 8; ++i) p.vertices.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  return p;
}

// The wrapped cone of strictly separated pieces (projective Jarvis march on the differences)
// against the exact 3D hull of all differences: the same facets and relation, its rays the
// hull's edges at the origin that are extreme (the hull may add directions inside a facet), and
// every hull ray in the cone's closure. Random convex pieces (random integer points: some are not
// vertices), far apart, near, touching and interleaved (where the hull decides), and fractional
// coordinates (a common denominator).
TEST(BlockingCone, WrappedConeOfSeparatedPiecesIsTheHullsCone) {
  std::mt19937 random(20261217);
  auto piece = [&](int centre_x, int centre_y, int centre_z, int size, int denominator) {
    std::uniform_int_distribution<int> offset(-size, size);
    ConvexPiece p;
    const int count = std::uniform_int_distribution<int>(4, 24)(random);
    for (int k = 0; k < count; ++k)
      p.vertices.push_back({Rational(centre_x + offset(random), denominator), Rational(centre_y + offset(random), denominator),
                            Rational(centre_z + offset(random), denominator)});
    return p;
  };
  size_t separated = 0, compared = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::uniform_int_distribution<int> place(-60, 60);
    const int size = std::uniform_int_distribution<int>(3, 20)(random), denominator = trial % 5 == 0 ? 3 : 1;
    ConvexPiece a = piece(0, 0, 0, size, denominator), b = piece(place(random), place(random), place(random), size, denominator);
    if (trial % 4 == 3) {  // boxes side by side: face, edge and vertex contacts
      std::uniform_int_distribution<int> shift(-size, size);
      a = box({0, 0, 0}, {size, size, size});
      const int y = shift(random), z = shift(random);
      b = box({size, y, z}, {2 * size, y + size, z + size});
    }
    BlockingCone reference = blocking_cone_3_from_hull(a, b);
    if (reference.relation == PieceRelation::overlapping) continue;
    BlockingCone cone = blocking_cone_3(a, b);
    ++compared;
    separated += reference.relation == PieceRelation::separate;
    ASSERT_EQ(cone.relation, reference.relation) << "trial " << trial;
    auto sorted = [](std::vector<Vec3> v) {
      std::sort(v.begin(), v.end(), [](const Vec3& p, const Vec3& q) { return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z); });
      return v;
    };
    ASSERT_EQ(sorted(cone.normals), sorted(reference.normals)) << "trial " << trial;
    // Rays: both in the closure; the extreme ones (on two facets) the same. The hull may list
    // more (a triangulated facet's inner vertices), in an order of its own.
    auto extreme = [&](const std::vector<Vec3>& rays) {
      std::vector<Vec3> out;
      for (const Vec3& r : rays) {
        EXPECT_TRUE(std::all_of(cone.normals.begin(), cone.normals.end(), [&](const Vec3& n) { return dot(n, r) <= 0; }));
        if (std::count_if(cone.normals.begin(), cone.normals.end(), [&](const Vec3& n) { return dot(n, r) == 0; }) >= 2) out.push_back(r);
      }
      return sorted(out);
    };
    if (cone.relation == PieceRelation::separate) {
      ASSERT_EQ(extreme(cone.rays), extreme(reference.rays)) << "trial " << trial;
      EXPECT_EQ(extreme(cone.rays).size(), cone.normals.size()) << "trial " << trial;  // a pointed cone
    }
  }
  EXPECT_GT(separated, 200u);
  EXPECT_GT(compared - separated, 5u);  // some touch or interleave: the hull's path
}

TEST(BlockingCone, FaceContactIsAnOpenHalfSpace) {
  // Moving box on top of the obstacle: blocked exactly when moving down (d.z < 0).
  BlockingCone cone = blocking_cone_3(box({0, 0, 0}, {2, 2, 1}), box({0, 0, 1}, {1, 1, 2}));
  EXPECT_EQ(cone.relation, PieceRelation::touching);
  ASSERT_EQ(cone.normals.size(), 1u);
  EXPECT_EQ(cone.normals[0], (Vec3{0, 0, 1}));
  EXPECT_TRUE(cone.contains({0, 0, -1}));
  EXPECT_TRUE(cone.contains({5, -7, -1}));
  EXPECT_FALSE(cone.contains({1, 0, 0})) << "sliding along the contact face is free";
  EXPECT_FALSE(cone.contains({0, 0, 1}));
}

TEST(BlockingCone, EdgeContactIsAWedge) {
  BlockingCone cone = blocking_cone_3(box({0, 0, 0}, {1, 1, 1}), box({1, 1, 0}, {2, 2, 1}));
  EXPECT_EQ(cone.relation, PieceRelation::touching);
  EXPECT_EQ(cone.normals.size(), 2u);
  EXPECT_TRUE(cone.contains({-1, -1, 0}));
  EXPECT_TRUE(cone.contains({-1, -2, 5}));
  EXPECT_FALSE(cone.contains({-1, 0, 0})) << "sliding along the face of the other box";
  EXPECT_FALSE(cone.contains({1, -1, 0}));
}

TEST(BlockingCone, SeparatedPiecesBlockInTheConeTheyAreSeenIn) {
  // Obstacle [0,1]^3, moving piece [3,4] x [0,1] x [0,1]: it hits the obstacle moving along -x
  // and in directions tilted by less than the angle the obstacle subtends.
  BlockingCone cone = blocking_cone_3(box({0, 0, 0}, {1, 1, 1}), box({3, 0, 0}, {4, 1, 1}));
  EXPECT_EQ(cone.relation, PieceRelation::separate);
  EXPECT_TRUE(cone.contains({-1, 0, 0}));
  EXPECT_TRUE(cone.contains({-3, 1, 0}));    // tan = 1/3: inside (the cone reaches tan 1/2)
  EXPECT_FALSE(cone.contains({-2, 1, 0}));   // tan = 1/2: the boundary, grazing only
  EXPECT_FALSE(cone.contains({1, 0, 0}));
}

TEST(BlockingCone, OverlapIsDetected) {
  EXPECT_EQ(blocking_cone_3(box({0, 0, 0}, {2, 2, 2}), box({1, 1, 1}, {3, 3, 3})).relation, PieceRelation::overlapping);
}

TEST(BlockingCone, TwoDimensionalCones) {
  ConvexPiece floor{{{0, 0, 0}, {4, 0, 0}, {4, 1, 0}, {0, 1, 0}}}, block{{{1, 1, 0}, {2, 1, 0}, {2, 2, 0}, {1, 2, 0}}};
  BlockingCone cone = blocking_cone_2(floor, block);
  EXPECT_EQ(cone.relation, PieceRelation::touching);
  EXPECT_TRUE(cone.contains({0, -1, 0}));
  EXPECT_FALSE(cone.contains({1, 0, 0}));
  ConvexPiece corner{{{4, 1, 0}, {5, 1, 0}, {5, 2, 0}, {4, 2, 0}}};
  EXPECT_EQ(blocking_cone_2(floor, corner).relation, PieceRelation::touching);  // a point contact
  EXPECT_TRUE(blocking_cone_2(floor, corner).contains({-1, -1, 0}));
  EXPECT_FALSE(blocking_cone_2(floor, corner).contains({-1, 0, 0}));
}

TEST(BlockingCone, PrimitiveDirections) {
  EXPECT_EQ(primitive({Rational(2, 3), Rational(-4, 9), 0}), (Vec3{3, -2, 0}));
  EXPECT_EQ(primitive({0, 0, Rational(-5, 7)}), (Vec3{0, 0, -1}));
}

}  // namespace
}  // namespace apart
