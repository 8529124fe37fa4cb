#include "blocking/direction_cells.h"

#include "datasets/random_cells.h"

#include <gtest/gtest.h>

#include <map>

namespace apart {
namespace {

std::map<int, size_t> counts(const std::vector<DirectionCell>& cells) {
  std::map<int, size_t> c;
  for (const DirectionCell& cell : cells) c[cell.dimension]++;
  return c;
}

TEST(DirectionCells, ThreeAxisPlanesMakeTheOctahedron) {
  auto cells = sphere_cells({{1, 0, 0}, {0, 2, 0}, {0, 0, -1}, {3, 0, 0}});
  EXPECT_EQ(counts(cells), (std::map<int, size_t>{{0, 6}, {1, 12}, {2, 8}}));
}

TEST(DirectionCells, OnePlaneAndNoPlane) {
  EXPECT_EQ(counts(sphere_cells({{0, 0, 1}})), (std::map<int, size_t>{{1, 1}, {2, 2}}));
  EXPECT_EQ(counts(sphere_cells({})), (std::map<int, size_t>{{2, 1}}));
}

TEST(DirectionCells, RandomPlanesSatisfyEulerAndSitInTheirCells) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<Vec3> planes;
    int n = 1 + trial % 7;
    for (int k = 0; k < n; ++k) planes.push_back(datasets::random_direction(rng, 3));
    auto cells = sphere_cells(planes);
    auto c = counts(cells);
    if (c[0] > 0) EXPECT_EQ(static_cast<long>(c[0]) - static_cast<long>(c[1]) + static_cast<long>(c[2]), 2) << "Euler on the sphere";
    for (const DirectionCell& cell : cells) {
      int zeros = 0;
      std::vector<Vec3> through;
      for (const Vec3& p : planes)
        if (dot(p, cell.representative) == 0) {
          bool seen = false;
          for (const Vec3& q : through) seen = seen || is_zero(cross(p, q));
          if (!seen) through.push_back(p), ++zeros;
        }
      // A face lies on no circle, an edge on one, a vertex on at least two.
      if (cell.dimension == 2) EXPECT_EQ(zeros, 0);
      if (cell.dimension == 1) EXPECT_EQ(zeros, 1);
      if (cell.dimension == 0) EXPECT_GE(zeros, 2);
    }
  }
}

TEST(DirectionCells, Circle) {
  auto cells = circle_cells({{1, 0, 0}, {1, 1, 0}, {-2, -2, 0}});
  EXPECT_EQ(counts(cells), (std::map<int, size_t>{{0, 4}, {1, 4}}));
  EXPECT_EQ(counts(circle_cells({})), (std::map<int, size_t>{{1, 1}}));
}

}  // namespace
}  // namespace apart
