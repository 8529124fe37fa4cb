// A cap of the direction sphere around a cone, in floating point: only to skip exact tests that
// cannot succeed (a cone inside another, an arc or a cell inside a cone), never to decide one, so
// rounding can at worst keep a candidate that could have gone. A cone not within a hemisphere
// gets the whole sphere.
#pragma once

#include "core/vector.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <unordered_map>
#include <vector>

namespace apart {

struct Cap {
  std::array<double, 3> centre{0, 0, 1};
  double radius = 4;  // an angle; past pi: everything
  double least_cos = -2;  // cos(radius + 1e-6): a direction this near the centre (no acos per test)
  bool whole() const { return radius > 3.2; }
  bool may_hold(const std::array<double, 3>& u) const {
    return whole() || centre[0] * u[0] + centre[1] * u[1] + centre[2] * u[2] >= least_cos;
  }
};

inline std::array<double, 3> unit(const Vec3& v) {
  std::array<double, 3> u{v.x.get_d(), v.y.get_d(), v.z.get_d()};
  const double length = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& c : u) c /= length;
  return u;
}

// A pointed cone is the hull of its corner rays: a convex cap about their mean that holds them
// holds the cone.
inline Cap cap_around(const std::vector<std::array<double, 3>>& corners) {
  Cap cap;
  std::array<double, 3> sum{0, 0, 0};
  for (const auto& c : corners)
    for (int i = 0; i < 3; ++i) sum[i] += c[i];
  const double length = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
  if (!(length > 1e-9)) return cap;
  for (int i = 0; i < 3; ++i) cap.centre[i] = sum[i] / length;
  cap.radius = 0;
  for (const auto& c : corners)
    cap.radius = std::max(cap.radius, std::acos(std::clamp(cap.centre[0] * c[0] + cap.centre[1] * c[1] + cap.centre[2] * c[2], -1.0, 1.0)));
  // A cap wider than a hemisphere is not convex: it need not hold the hull of the corners.
  if (cap.radius > 1.5) cap.radius = 4;
  cap.least_cos = std::cos(std::min(cap.radius + 1e-6, 3.14159));
  return cap;
}

// Which of many caps may hold a direction, without asking each. Caps go by their reach (radius
// plus may_hold's slack) into levels of uniform grids over R^3 whose cells are at least twice the
// level's reach: a cap is listed in the (at most 8) cells its box about the centre meets, so a
// direction the cap may hold lies in one of them (within the reach in angle, so in chord). A query
// reads one cell a level, and every cap whose may_hold(u) is true is visited once. A cube map of
// fixed cells (session 25) listed every cap of a cluster of narrow cones in the same cell: 10^9
// tests on one part pair of the DIN mount.
class CapGrid {
 public:
  // Caps are numbered in the order added (0, 1, ...).
  void add(const Cap& cap) {
    const auto id = static_cast<uint32_t>(count_++);
    if (cap.whole()) {
      whole_.push_back(id);
      return;
    }
    const double reach = cap.radius + 1e-6 + 1e-9;  // may_hold's slack, and the rounding of a dot product
    int level = 0;
    while (level < kLevels - 1 && std::ldexp(1.0, -(level + 1)) >= reach) ++level;  // 2^-level >= reach
    Level& grid = levels_[static_cast<size_t>(level)];
    const double side = std::ldexp(1.0, 1 - level);  // at least 2 reach: two cells an axis at most
    std::array<int64_t, 3> low{}, high{};
    for (int c = 0; c < 3; ++c) {
      low[static_cast<size_t>(c)] = static_cast<int64_t>(std::floor((cap.centre[static_cast<size_t>(c)] - reach) / side));
      high[static_cast<size_t>(c)] = static_cast<int64_t>(std::floor((cap.centre[static_cast<size_t>(c)] + reach) / side));
    }
    for (int64_t x = low[0]; x <= high[0]; ++x)
      for (int64_t y = low[1]; y <= high[1]; ++y)
        for (int64_t z = low[2]; z <= high[2]; ++z) grid.cells[key(x, y, z)].push_back(id);
    grid.used = true;
  }
  // Calls visit(id) for every cap that may hold `u` (and a few more), the whole caps first, then
  // by level from the widest reach, each level's ascending; stops where visit returns true.
  template <class Visit>
  void visit_candidates(const std::array<double, 3>& u, Visit visit) const {
    for (uint32_t id : whole_)
      if (visit(id)) return;
    for (int level = 0; level < kLevels; ++level) {
      const Level& grid = levels_[static_cast<size_t>(level)];
      if (!grid.used) continue;
      const double side = std::ldexp(1.0, 1 - level);
      auto cell = [&](int c) { return static_cast<int64_t>(std::floor(u[static_cast<size_t>(c)] / side)); };
      const auto it = grid.cells.find(key(cell(0), cell(1), cell(2)));
      if (it == grid.cells.end()) continue;
      for (uint32_t id : it->second)
        if (visit(id)) return;
    }
  }

 private:
  // Reach 10^-6 at the least (the slack): 2^-19 is the finest level needed.
  static constexpr int kLevels = 21;
  // Cell coordinates below 2^20 in magnitude (|u| <= 1 on cells of 2^-19): 21 bits each.
  static uint64_t key(int64_t x, int64_t y, int64_t z) {
    auto bits = [](int64_t v) { return static_cast<uint64_t>(v + (int64_t(1) << 20)) & ((uint64_t(1) << 21) - 1); };
    return bits(x) << 42 | bits(y) << 21 | bits(z);
  }
  struct Level {
    std::unordered_map<uint64_t, std::vector<uint32_t>> cells;
    bool used = false;
  };
  std::array<Level, kLevels> levels_{};
  std::vector<uint32_t> whole_;
  size_t count_ = 0;
};

}  // namespace apart
