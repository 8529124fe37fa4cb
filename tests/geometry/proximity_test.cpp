// parts_within (geometry/proximity.h): exact distances at the threshold, and a property test
// against the distance of axis-aligned boxes computed by hand (per axis the separation, summed
// squared), on random assemblies and gaps.
#include "geometry/proximity.h"
#include "model/assembly_io.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <random>

namespace apart {
namespace {

using Pairs = std::vector<std::pair<size_t, size_t>>;

// a: the unit cube; b beside it across 1/10 along x; c across 1/10 along x and y, so a-c is
// sqrt(2)/10 (0.1414...) away, an edge facing an edge; b-c is 1/10 away along y.
Assembly three_boxes() {
  return parse_assembly(
      "units: mm\nparts:\n"
      "  - {name: a, box: [[0, 0, 0], [1, 1, 1]]}\n"
      "  - {name: b, box: [[\"11/10\", 0, 0], [\"21/10\", 1, 1]]}\n"
      "  - {name: c, box: [[\"11/10\", \"11/10\", 0], [\"21/10\", \"21/10\", 1]]}\n",
      "three.yaml");
}

TEST(Proximity, ExactlyAtTheGap) {
  const Assembly a = three_boxes();
  EXPECT_EQ(parts_within(a, Rational(1, 11)), Pairs{});
  EXPECT_EQ(parts_within(a, Rational(1, 10)), (Pairs{{0, 1}, {1, 2}}));  // the gap itself counts
  EXPECT_EQ(parts_within(a, Rational(14142, 100000)), (Pairs{{0, 1}, {1, 2}}));  // 0.14142^2 < 2/100
  EXPECT_EQ(parts_within(a, Rational(14143, 100000)), (Pairs{{0, 1}, {0, 2}, {1, 2}}));
}

TEST(Proximity, TouchingPartsAreWithinAnyGap) {
  const Assembly a = parse_assembly("units: mm\nparts:\n  - {name: a, box: [[0, 0, 0], [1, 1, 1]]}\n"
                                    "  - {name: b, box: [[1, 1, 1], [2, 2, 2]]}\n",  // a corner on a corner
                                    "touch.yaml");
  EXPECT_EQ(parts_within(a, Rational(0)), (Pairs{{0, 1}}));
}

Rational box_distance_squared(const std::pair<Vec3, Vec3>& p, const std::pair<Vec3, Vec3>& q) {
  Rational sum = 0;
  auto axis = [&](const Rational& pmin, const Rational& pmax, const Rational& qmin, const Rational& qmax) {
    Rational d = 0;
    if (qmin > pmax) d = qmin - pmax;
    if (pmin > qmax) d = pmin - qmax;
    sum += d * d;
  };
  axis(p.first.x, p.second.x, q.first.x, q.second.x);
  axis(p.first.y, p.second.y, q.first.y, q.second.y);
  axis(p.first.z, p.second.z, q.first.z, q.second.z);
  return sum;
}

TEST(Proximity, AgreesWithBoxDistancesOnRandomAssemblies) {
  std::mt19937 rng(20261216);
  size_t near_pairs = 0, far_pairs = 0;
  for (int round = 0; round < 30; ++round) {
    std::vector<std::pair<Vec3, Vec3>> boxes;
    const Assembly a = test::random_boxes(rng, 8, 6, boxes);
    // 0 to 3 in halves, on and off the integer distances; every third round 0 (touching only:
    // the triangles' exact intersection test, not their distance).
    const Rational gap = round % 3 == 0 ? Rational(0) : Rational(static_cast<long>(rng() % 7), 2);
    Pairs expected;
    for (size_t i = 0; i < boxes.size(); ++i)
      for (size_t j = i + 1; j < boxes.size(); ++j)
        if (box_distance_squared(boxes[i], boxes[j]) <= gap * gap) expected.emplace_back(i, j);
    const Pairs got = parts_within(a, gap);
    EXPECT_EQ(got, expected) << "round " << round << ", gap " << gap;
    near_pairs += expected.size();
    far_pairs += boxes.size() * (boxes.size() - 1) / 2 - expected.size();
  }
  EXPECT_GT(near_pairs, 20u);  // both answers are exercised
  EXPECT_GT(far_pairs, 20u);
}

}  // namespace
}  // namespace apart
