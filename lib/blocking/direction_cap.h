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

// Which of many caps may hold a direction, without asking each: the sphere cut into the cells of
// a cube map (6 x kSide x kSide), each cap listed in every cell it may meet (its centre within
// its radius plus the widest cell's, with slack), a whole cap in all. Every cap whose may_hold(u) is true
// is among candidates(u), in the order the caps were added.
class CapGrid {
 public:
  static constexpr int kSide = 16;
  static constexpr int kCells = 6 * kSide * kSide;
  CapGrid() : cells_(kCells) {}
  // Caps are numbered in the order added (0, 1, ...).
  void add(const Cap& cap) {
    const auto id = static_cast<uint32_t>(count_++);
    if (cap.whole()) {
      whole_.push_back(id);
      return;
    }
    const Cells& grid = cells();
    const double reach = cap.radius + 1e-6 + grid.widest + 1e-9;  // the widest cell's: one cosine a cap
    const double least = reach >= 3.14159 ? -2 : std::cos(reach);
    for (int c = 0; c < kCells; ++c)
      if (dot(cap.centre, grid.centre[static_cast<size_t>(c)]) >= least) cells_[static_cast<size_t>(c)].push_back(id);
  }
  // The caps that may hold `u`, in the order added.
  std::vector<uint32_t> candidates(const std::array<double, 3>& u) const {
    const std::vector<uint32_t>& here = cells_[static_cast<size_t>(cell_of(u))];
    std::vector<uint32_t> out;
    out.reserve(here.size() + whole_.size());
    std::merge(here.begin(), here.end(), whole_.begin(), whole_.end(), std::back_inserter(out));
    return out;
  }

 private:
  static double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  // Face f: axis f / 2, sign + for even f; (s, t) in [-1, 1]^2 on that face, as a unit vector.
  static std::array<double, 3> point(int face, double s, double t) {
    const int axis = face / 2;
    std::array<double, 3> p{};
    p[axis] = face % 2 == 0 ? 1 : -1;
    p[(axis + 1) % 3] = s, p[(axis + 2) % 3] = t;
    const double length = std::sqrt(dot(p, p));
    for (double& x : p) x /= length;
    return p;
  }
  static int cell_of(const std::array<double, 3>& u) {
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(u[k]) > std::abs(u[axis])) axis = k;
    const double m = std::abs(u[axis]);
    const int face = axis * 2 + (u[axis] >= 0 ? 0 : 1);
    auto index = [&](double v) { return std::clamp(static_cast<int>((v / m + 1) / 2 * kSide), 0, kSide - 1); };
    return (face * kSide + index(u[(axis + 1) % 3])) * kSide + index(u[(axis + 2) % 3]);
  }
  // The cells' centres and the widest cell's angular radius: the same for every grid, made once
  // (made per grid they cost 6,144 arc cosines, once per part pair of the cone engine).
  struct Cells {
    std::array<std::array<double, 3>, kCells> centre{};
    double widest = 0;
  };
  static const Cells& cells() {
    static const Cells made = [] {
      Cells out;
      for (int c = 0; c < kCells; ++c) {
        const int face = c / (kSide * kSide), i = (c / kSide) % kSide, j = c % kSide;
        std::array<double, 3>& centre = out.centre[static_cast<size_t>(c)];
        centre = point(face, (i + 0.5) / kSide * 2 - 1, (j + 0.5) / kSide * 2 - 1);
        for (double a : {-1.0, 1.0})
          for (double b : {-1.0, 1.0}) {
            const auto corner = point(face, (i + 0.5 + a / 2) / kSide * 2 - 1, (j + 0.5 + b / 2) / kSide * 2 - 1);
            out.widest = std::max(out.widest, std::acos(std::clamp(dot(corner, centre), -1.0, 1.0)));
          }
      }
      return out;
    }();
    return made;
  }
  std::vector<std::vector<uint32_t>> cells_;
  std::vector<uint32_t> whole_;
  size_t count_ = 0;
};

}  // namespace apart
