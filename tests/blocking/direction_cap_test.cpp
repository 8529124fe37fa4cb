#include "blocking/direction_cap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

namespace apart {
namespace {

std::array<double, 3> random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  std::array<double, 3> u{normal(rng), normal(rng), normal(rng)};
  const double length = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& c : u) c /= length;
  return u;
}

// A direction within `angle` of `centre` (a random turn about a random axis, roughly).
std::array<double, 3> near(const std::array<double, 3>& centre, double angle, std::mt19937_64& rng) {
  const std::array<double, 3> w = random_unit(rng);
  std::array<double, 3> u{};
  for (int c = 0; c < 3; ++c) u[c] = centre[c] + std::uniform_real_distribution<double>(0, angle)(rng) * w[c];
  const double length = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& c : u) c /= length;
  return u;
}

// A direction just inside may_hold's slack past the cap's radius.
std::array<double, 3> on_rim(const Cap& cap, std::mt19937_64& rng) {
  const std::array<double, 3> w = random_unit(rng), c = cap.centre;
  const double along = w[0] * c[0] + w[1] * c[1] + w[2] * c[2];
  std::array<double, 3> p{w[0] - along * c[0], w[1] - along * c[1], w[2] - along * c[2]};  // perpendicular to the centre
  const double length = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  const double angle = std::min(cap.radius, 3.0) + 0.99e-6;
  std::array<double, 3> u{};
  for (int k = 0; k < 3; ++k) u[k] = std::cos(angle) * c[k] + std::sin(angle) * p[k] / length;
  return u;
}

// Every cap that may hold a direction is visited, none twice, on caps from 10^-9 wide to a
// hemisphere and whole, scattered and in a tight cluster of narrow caps (the DIN mount's far
// pairs), at directions in the cluster, just inside cap rims (with the slack), on the axes and on cell boundaries.
// Clustered narrow caps are not all visited at a direction among them (a fixed grid did that).
TEST(CapGrid, VisitsEveryCapThatMayHoldTheDirectionOnce) {
  std::mt19937_64 rng(5);
  std::vector<Cap> caps;
  const std::array<double, 3> cluster = random_unit(rng);
  for (int k = 0; k < 6000; ++k) {
    std::vector<std::array<double, 3>> corners;
    const bool clustered = k % 3 != 0;
    const std::array<double, 3> centre = clustered ? near(cluster, 0.05, rng) : random_unit(rng);
    const double spread = k % 97 == 0 ? 2.0 : std::pow(10.0, -std::uniform_real_distribution<double>(clustered ? 4 : 0, 9)(rng));
    for (int c = 0; c < 3; ++c) corners.push_back(near(centre, spread, rng));
    caps.push_back(cap_around(corners));
  }
  caps.push_back(Cap{});  // whole
  CapGrid grid;
  for (const Cap& cap : caps) grid.add(cap);
  std::vector<std::array<double, 3>> directions{{1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0.5, 0.5, std::sqrt(0.5)}};
  for (int k = 0; k < 3000; ++k) directions.push_back(k % 2 ? near(cluster, 0.05, rng) : random_unit(rng));
  for (int k = 0; k < 300; ++k) directions.push_back(caps[static_cast<size_t>(k)].centre);
  for (int k = 0; k < 600; ++k) directions.push_back(on_rim(caps[static_cast<size_t>(k)], rng));
  size_t visits_in_cluster = 0, cluster_queries = 0;
  for (const auto& u : directions) {
    std::multiset<uint32_t> visited;
    grid.visit_candidates(u, [&](uint32_t id) {
      visited.insert(id);
      return false;
    });
    for (uint32_t id = 0; id < caps.size(); ++id) {
      EXPECT_LE(visited.count(id), 1u);
      if (caps[id].may_hold(u)) {
        EXPECT_EQ(visited.count(id), 1u) << "cap " << id;
      }
    }
    const double d = u[0] * cluster[0] + u[1] * cluster[1] + u[2] * cluster[2];
    if (d > std::cos(0.05)) visits_in_cluster += visited.size(), ++cluster_queries;
  }
  ASSERT_GT(cluster_queries, 1000u);
  EXPECT_LT(visits_in_cluster / cluster_queries, 400u) << "of 4,000 clustered caps";
  // The visit stops where it is told to.
  size_t calls = 0;
  grid.visit_candidates(cluster, [&](uint32_t) { return ++calls == 2; });
  EXPECT_EQ(calls, 2u);
}

}  // namespace
}  // namespace apart
