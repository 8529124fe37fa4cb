#include "blocking/direction_index.h"

#include <algorithm>
#include <numeric>

namespace apart {

namespace {
constexpr uint32_t kLeafSize = 16;
}

DirectionIndex::DirectionIndex(std::vector<std::array<double, 3>> units) : units_(std::move(units)), order_(units_.size()) {
  std::iota(order_.begin(), order_.end(), 0u);
  nodes_.reserve(2 * (units_.size() / kLeafSize + 1));
  if (!units_.empty()) build(0, static_cast<uint32_t>(units_.size()));
}

uint32_t DirectionIndex::build(uint32_t begin, uint32_t end) {
  const auto at = static_cast<uint32_t>(nodes_.size());
  Node node{units_[order_[begin]], units_[order_[begin]], begin, end};
  for (uint32_t k = begin; k < end; ++k)
    for (size_t c = 0; c < 3; ++c) node.lo[c] = std::min(node.lo[c], units_[order_[k]][c]), node.hi[c] = std::max(node.hi[c], units_[order_[k]][c]);
  nodes_.push_back(node);
  if (end - begin <= kLeafSize) return at;
  size_t axis = 0;
  for (size_t c = 1; c < 3; ++c)
    if (node.hi[c] - node.lo[c] > node.hi[axis] - node.lo[axis]) axis = c;
  const uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                   [&](uint32_t a, uint32_t b) { return units_[a][axis] < units_[b][axis] || (units_[a][axis] == units_[b][axis] && a < b); });
  const uint32_t left = build(begin, middle), right = build(middle, end);
  nodes_[at].left = left, nodes_[at].right = right;
  return at;
}

void DirectionIndex::candidates(const Cap& cap, std::vector<uint32_t>& out) const {
  if (cap.whole()) {
    for (uint32_t k = 0; k < units_.size(); ++k) out.push_back(k);
    return;
  }
  // The cap is {u : u . centre >= cos(radius)} on the unit sphere; a margin far above the
  // rounding of unit vectors and of the cap keeps every direction that may be in it.
  const double threshold = std::cos(std::min(cap.radius + 1e-6, 3.14159)) - 1e-9;
  const auto& c = cap.centre;
  std::vector<uint32_t> stack;
  if (!nodes_.empty()) stack.push_back(0);
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    double best = 0;  // the largest u . centre over the node's box
    for (size_t i = 0; i < 3; ++i) best += std::max(node.lo[i] * c[i], node.hi[i] * c[i]);
    if (best < threshold) continue;
    if (node.left == 0) {
      for (uint32_t k = node.begin; k < node.end; ++k) {
        const auto& u = units_[order_[k]];
        if (u[0] * c[0] + u[1] * c[1] + u[2] * c[2] >= threshold) out.push_back(order_[k]);
      }
      continue;
    }
    stack.push_back(node.left), stack.push_back(node.right);
  }
}

}  // namespace apart
