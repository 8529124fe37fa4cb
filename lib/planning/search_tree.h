// The search tree of a tree search, drawn as Graphviz DOT like Costa 2018's Figure 1: solutions
// in blue, the best one's path in green, pruned branches ending in red. At most `limit` nodes
// are kept; the drawing says when it was cut.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace apart {

class SearchTree {
 public:
  static constexpr size_t kNone = static_cast<size_t>(-1);
  explicit SearchTree(size_t limit) : limit_(limit) { nodes_.push_back({kNone, "start", 0, false, false}); }

  size_t root() const { return 0; }
  // A child of `parent` removing `what` at cumulative cost `cost`; kNone past the limit.
  size_t add(size_t parent, const std::string& what, double cost, bool pruned);
  void mark_solution(size_t node);  // the latest solution is the best so far
  void write_dot(std::ostream& out) const;
  size_t dropped() const { return dropped_; }

 private:
  struct Node {
    size_t parent;
    std::string what;
    double cost;
    bool pruned, solution;
  };
  size_t limit_, dropped_ = 0;
  std::vector<Node> nodes_;
  size_t best_ = kNone;
};

}  // namespace apart
