#include "blocking/direction_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace apart {
namespace {

// The index may return more than the cap holds, never less, each once: checked
// against a scan of every direction on random directions (some repeated, some on the axes) and
// random caps, narrow to a hemisphere, and the whole sphere.
TEST(DirectionIndex, CandidatesHoldEveryDirectionInTheCap) {
  std::mt19937 random(17);
  std::normal_distribution<double> gauss;
  std::vector<std::array<double, 3>> units;
  for (int k = 0; k < 5000; ++k) {
    std::array<double, 3> u{gauss(random), gauss(random), gauss(random)};
    if (k % 10 == 0) u = {0, 0, k % 20 == 0 ? 1.0 : -1.0};
    const double length = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (double& c : u) c /= length;
    units.push_back(u);
  }
  const DirectionIndex index(units);
  std::uniform_real_distribution<double> radius(0.001, 1.5);
  size_t found = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Cap cap;
    cap.centre = units[static_cast<size_t>(trial * 7)];
    cap.radius = trial == 0 ? 4 : radius(random);
    std::vector<uint32_t> candidates;
    index.candidates(cap, candidates);
    std::sort(candidates.begin(), candidates.end());  // returned in the tree's order
    ASSERT_EQ(std::adjacent_find(candidates.begin(), candidates.end()), candidates.end());
    for (uint32_t k = 0; k < units.size(); ++k) {
      const auto& u = units[k];
      const double angle = std::acos(std::clamp(u[0] * cap.centre[0] + u[1] * cap.centre[1] + u[2] * cap.centre[2], -1.0, 1.0));
      if (cap.whole() || angle <= cap.radius) {
        ASSERT_TRUE(std::binary_search(candidates.begin(), candidates.end(), k)) << "trial " << trial << " direction " << k;
        ++found;
      } else if (angle > cap.radius + 1e-3) {
        ASSERT_FALSE(std::binary_search(candidates.begin(), candidates.end(), k)) << "trial " << trial << " direction " << k;
      }
    }
  }
  EXPECT_GT(found, 5000u);
}

}  // namespace
}  // namespace apart
