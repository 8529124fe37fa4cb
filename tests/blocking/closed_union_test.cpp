// The interior of a union of closed cones at a direction (blocking/closed_union.h), on cases
// argued by hand: cones that meet along a plane or at a corner, with and without a gap.
#include "blocking/closed_union.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

IntegerVector iv(long x, long y, long z) { return IntegerVector(mpz_class(x), mpz_class(y), mpz_class(z)); }

TEST(ClosedUnion, TwoHalfSpacesMeetingAlongAPlaneCoverIt) {
  // {x <= 0} and {x >= 0}: every direction of the plane x = 0 is inside their union.
  const std::vector<std::vector<IntegerVector>> halves = {{iv(1, 0, 0)}, {iv(-1, 0, 0)}};
  EXPECT_TRUE(inside_union_of_closed_cones(iv(0, 3, 1), halves));
  // One half alone: the same direction is on its boundary.
  EXPECT_FALSE(inside_union_of_closed_cones(iv(0, 3, 1), {{iv(1, 0, 0)}}));
}

TEST(ClosedUnion, FourQuadrantWedgesAroundAnAxisCoverIt) {
  // The four wedges x,y of fixed signs meet along the z axis: (0, 0, 1) is inside their union,
  // and not inside three of them (the fourth quadrant is missing).
  std::vector<std::vector<IntegerVector>> wedges;
  for (long sx : {-1, 1})
    for (long sy : {-1, 1}) wedges.push_back({iv(-sx, 0, 0), iv(0, -sy, 0)});
  EXPECT_TRUE(inside_union_of_closed_cones(iv(0, 0, 1), wedges));
  wedges.pop_back();
  EXPECT_FALSE(inside_union_of_closed_cones(iv(0, 0, 1), wedges));
}

TEST(ClosedUnion, WedgesTouchingOnlyAtTheirEdgeLeaveAGap) {
  // {x <= 0, y <= 0} and {x >= 0, y >= 0} share only the z axis: the axis is on the boundary.
  EXPECT_FALSE(inside_union_of_closed_cones(iv(0, 0, 1), {{iv(1, 0, 0), iv(0, 1, 0)}, {iv(-1, 0, 0), iv(0, -1, 0)}}));
}

TEST(ClosedUnion, ADirectionInsideOneConeIsInside) {
  EXPECT_TRUE(inside_union_of_closed_cones(iv(-1, -1, 0), {{iv(1, 0, 0), iv(0, 1, 0)}}));
}

TEST(ClosedUnion, ThreeSectorsTurnedOffTheAxesCoverTheirCommonEdge) {
  // Around d = (1, 1, 1): the wedges where z, x or y is the largest coordinate, bounded by planes
  // through d, split the plane orthogonal to d into three sectors of 120 degrees.
  const IntegerVector a = iv(0, 1, -1), b = iv(-1, 0, 1), c = iv(1, -1, 0);  // each orthogonal to d
  const std::vector<std::vector<IntegerVector>> sectors = {{a, IntegerVector(-b[0], -b[1], -b[2])},
                                                          {b, IntegerVector(-c[0], -c[1], -c[2])},
                                                          {c, IntegerVector(-a[0], -a[1], -a[2])}};
  EXPECT_TRUE(inside_union_of_closed_cones(iv(1, 1, 1), sectors));
  EXPECT_FALSE(inside_union_of_closed_cones(iv(1, 1, 1), {sectors[0], sectors[1]}));
}

}  // namespace
}  // namespace apart
