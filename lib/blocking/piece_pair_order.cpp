#include "blocking/piece_pair_order.h"

#include "blocking/direction_cap.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace apart {

PieceBox piece_box(const ConvexPiece& piece) {
  PieceBox box{piece.vertices.front(), piece.vertices.front()};
  for (const Vec3& v : piece.vertices)
    for (int k = 0; k < 3; ++k) box.min[k] = std::min(box.min[k], v[k]), box.max[k] = std::max(box.max[k], v[k]);
  for (int k = 0; k < 3; ++k) box.low[static_cast<size_t>(k)] = box.min[k].get_d(), box.high[static_cast<size_t>(k)] = box.max[k].get_d();
  return box;
}

PiecePairOrder::PiecePairOrder(const std::vector<PieceBox>& obstacle, const std::vector<PieceBox>& moving)
    : moving_count_(moving.size()), obstacle_(obstacle), moving_(moving) {
  const size_t count = obstacle.size() * moving.size();
  std::vector<double> distance(count);
  centre_.resize(count);
  apart_.resize(count);
  for (size_t k = 0; k < count; ++k) {
    const PieceBox &a = obstacle[k / moving_count_], &b = moving[k % moving_count_];
    double squared = 0;
    bool apart = false;
    std::array<double, 3> centre{};
    for (int c = 0; c < 3; ++c) {
      const Rational low = a.min[c] - b.max[c], high = a.max[c] - b.min[c];
      apart = apart || low > 0 || high < 0;
      const double gap = low > 0 ? low.get_d() : high < 0 ? -high.get_d() : 0.0;
      squared += gap * gap;
      centre[static_cast<size_t>(c)] = (low.get_d() + high.get_d()) / 2;
    }
    const double length = std::sqrt(centre[0] * centre[0] + centre[1] * centre[1] + centre[2] * centre[2]);
    if (length > 0)
      for (double& x : centre) x /= length;
    distance[k] = squared, centre_[k] = centre, apart_[k] = apart;
  }
  order_.resize(count);
  std::iota(order_.begin(), order_.end(), size_t(0));
  std::stable_sort(order_.begin(), order_.end(), [&](size_t x, size_t y) { return distance[x] < distance[y]; });
}

PiecePairOrder::Masker PiecePairOrder::masker(const BlockingCone& cone) {
  Masker m;
  m.normals = cone.normals;
  if (cone.compact)
    for (const auto& n : cone.small_normals)
      m.normals.push_back({Rational(static_cast<long>(n[0])), Rational(static_cast<long>(n[1])), Rational(static_cast<long>(n[2]))});
  for (const Vec3& n : m.normals) {
    m.units.push_back(unit(n));
    m.approx.push_back({n.x.get_d(), n.y.get_d(), n.z.get_d()});
    m.size.push_back(std::abs(m.approx.back()[0]) + std::abs(m.approx.back()[1]) + std::abs(m.approx.back()[2]));
  }
  return m;
}

bool PiecePairOrder::masked_by_any(size_t pair, const std::vector<Masker>& cones, size_t& hint) const {
  if (!apart_[pair]) return false;
  if (hint < cones.size() && masked_by(pair, cones[hint])) return true;
  for (size_t c = 0; c < cones.size(); ++c)
    if (c != hint && masked_by(pair, cones[c])) {
      hint = c;
      return true;
    }
  return false;
}

bool PiecePairOrder::masked_by(size_t pair, const Masker& cone) const {
  if (!apart_[pair] || cone.normals.empty()) return false;
  // A cheap look first: the box's centre direction must be on the inner side of every face
  // (exactly it is, if the corners are; the margin covers rounding, and a miss only costs a cone).
  const std::array<double, 3>& centre = centre_[pair];
  for (const auto& u : cone.units)
    if (u[0] * centre[0] + u[1] * centre[1] + u[2] * centre[2] > 1e-9) return false;
  const PieceBox &a = obstacle_[pair / moving_count_], &b = moving_[pair % moving_count_];
  // Each corner against each face: in doubles where the sign is clear by a wide margin (the
  // rounding of the corner's two coordinates and of the products is far below 1e-12 of the
  // terms' size), else exactly.
  for (int corner = 0; corner < 8; ++corner) {
    std::array<double, 3> v{};
    double largest = 0;
    for (size_t c = 0; c < 3; ++c) {
      v[c] = (corner >> c & 1) ? a.high[c] - b.low[c] : a.low[c] - b.high[c];
      largest = std::max({largest, std::abs(a.high[c]), std::abs(a.low[c]), std::abs(b.high[c]), std::abs(b.low[c])});
    }
    for (size_t f = 0; f < cone.normals.size(); ++f) {
      const auto& n = cone.approx[f];
      const double value = n[0] * v[0] + n[1] * v[1] + n[2] * v[2], margin = 1e-12 * cone.size[f] * 2 * largest;
      if (value < -margin) continue;
      if (value > margin) return false;
      Vec3 exact;
      for (int c = 0; c < 3; ++c) exact[c] = (corner >> c & 1) ? a.max[c] - b.min[c] : a.min[c] - b.max[c];
      if (dot(cone.normals[f], exact) > 0) return false;
    }
  }
  return true;
}

}  // namespace apart
