// A cap of the direction sphere around a cone, in floating point: only to skip exact tests that
// cannot succeed (a cone inside another, an arc or a cell inside a cone), never to decide one, so
// rounding can at worst keep a candidate that could have gone. A cone not within a hemisphere
// gets the whole sphere.
#pragma once

#include "core/vector.h"

#include <algorithm>
#include <array>
#include <cmath>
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

}  // namespace apart
