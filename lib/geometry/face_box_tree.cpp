#include "geometry/face_box_tree.h"

#include <algorithm>
#include <limits>

namespace apart {

FaceBoxTree::FaceBoxTree(std::vector<FaceBox> boxes) : items_(std::move(boxes)) {
  if (items_.empty()) return;
  nodes_.reserve(2 * (items_.size() / leaf_size + 1));
  build(0, static_cast<uint32_t>(items_.size()));
}

// Node of items_[first, first + count): split at the median of the box centres along the
// longer side of their spread (nth_element: O(n) per level, the order of equal keys fixed by
// the face index, so the tree is the same on every run).
uint32_t FaceBoxTree::build(uint32_t first, uint32_t count) {
  const uint32_t index = static_cast<uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Node node{};
  node.lo[0] = node.lo[1] = node.min_bottom = std::numeric_limits<double>::infinity();
  node.hi[0] = node.hi[1] = node.max_top = -std::numeric_limits<double>::infinity();
  double centre_lo[2] = {node.lo[0], node.lo[1]}, centre_hi[2] = {node.hi[0], node.hi[1]};
  for (uint32_t k = first; k < first + count; ++k) {
    const FaceBox& b = items_[k];
    for (int axis = 0; axis < 2; ++axis) {
      node.lo[axis] = std::min(node.lo[axis], b.lo[axis]), node.hi[axis] = std::max(node.hi[axis], b.hi[axis]);
      const double centre = 0.5 * (b.lo[axis] + b.hi[axis]);
      centre_lo[axis] = std::min(centre_lo[axis], centre), centre_hi[axis] = std::max(centre_hi[axis], centre);
    }
    node.min_bottom = std::min(node.min_bottom, b.bottom), node.max_top = std::max(node.max_top, b.top);
  }
  node.first = first, node.count = count;
  if (count > leaf_size) {
    const int axis = centre_hi[0] - centre_lo[0] >= centre_hi[1] - centre_lo[1] ? 0 : 1;
    const uint32_t half = count / 2;
    std::nth_element(items_.begin() + first, items_.begin() + first + half, items_.begin() + first + count,
                     [axis](const FaceBox& x, const FaceBox& y) {
                       const double cx = x.lo[axis] + x.hi[axis], cy = y.lo[axis] + y.hi[axis];
                       return cx != cy ? cx < cy : x.face < y.face;
                     });
    node.left = build(first, half);
    node.right = build(first + half, count - half);
  }
  nodes_[index] = node;
  return index;
}

}  // namespace apart
