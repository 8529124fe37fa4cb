#include "geometry/blocking_cone.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

ConvexPiece box(const Vec3& lo, const Vec3& hi) {
  ConvexPiece p;
  for (int i = 0; i < 8; ++i) p.vertices.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  return p;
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
