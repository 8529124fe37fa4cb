// A bounding-box tree over one part's projected faces along a direction (the mesh engine,
// mesh_blocking.cpp): 2D boxes, half-open as the engine's, with each face's range of heights.
// Two trees are walked together so that a part pair's face pairs are met subtree by subtree:
// the caller prunes a pair of subtrees by their summaries (boxes apart, every entry face behind
// every exit face, or nothing left to learn for the pair) and stops the walk once the pair's
// relation is decided. One box intersection over every face of every part had listed each face
// pair whose boxes overlap, most of them of one part or of a pair already decided (the starter
// motor: 47 million listed, 0.4 million tested).
#pragma once

#include <cstdint>
#include <vector>

namespace apart {

struct FaceBox {
  double lo[2], hi[2];  // the projection's box, [lo, hi) in each axis
  double bottom, top;   // the face's heights along the direction
  uint32_t face;        // the caller's index
};

class FaceBoxTree {
 public:
  struct Node {
    double lo[2], hi[2];
    double min_bottom, max_top;
    uint32_t first, count;  // the boxes below it: items()[first, first + count)
    uint32_t left = 0, right = 0;  // children (0: a leaf; the root is node 0)
  };
  static constexpr uint32_t leaf_size = 8;

  FaceBoxTree() = default;
  explicit FaceBoxTree(std::vector<FaceBox> boxes);

  bool empty() const { return nodes_.empty(); }
  const Node& root() const { return nodes_.front(); }
  const Node& node(uint32_t i) const { return nodes_[i]; }
  const std::vector<FaceBox>& items() const { return items_; }

 private:
  uint32_t build(uint32_t first, uint32_t count);
  std::vector<FaceBox> items_;
  std::vector<Node> nodes_;
};

// Whether two half-open boxes' interiors overlap.
template <class A, class B>
bool boxes_overlap(const A& a, const B& b) {
  return a.lo[0] < b.hi[0] && b.lo[0] < a.hi[0] && a.lo[1] < b.hi[1] && b.lo[1] < a.hi[1];
}

// Every pair (entry box, exit box) whose boxes overlap, below subtree pairs `prune` keeps
// (prune(entry node, exit node) true: skip it); visit returns true to stop the whole walk.
template <class Prune, class Visit>
void walk_overlapping_pairs(const FaceBoxTree& entries, const FaceBoxTree& exits, Prune&& prune, Visit&& visit) {
  if (entries.empty() || exits.empty()) return;
  std::vector<std::pair<uint32_t, uint32_t>> stack{{0, 0}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    const FaceBoxTree::Node &a = entries.node(i), &b = exits.node(j);
    if (!boxes_overlap(a, b) || prune(a, b)) continue;
    const bool a_leaf = a.left == 0, b_leaf = b.left == 0;
    if (a_leaf && b_leaf) {
      for (uint32_t p = a.first; p < a.first + a.count; ++p)
        for (uint32_t q = b.first; q < b.first + b.count; ++q)
          if (boxes_overlap(entries.items()[p], exits.items()[q]) && visit(entries.items()[p], exits.items()[q])) return;
      continue;
    }
    if (!a_leaf && (b_leaf || a.count >= b.count)) {  // split the larger side
      stack.push_back({a.right, j});
      stack.push_back({a.left, j});
    } else {
      stack.push_back({i, b.right});
      stack.push_back({i, b.left});
    }
  }
}

}  // namespace apart
