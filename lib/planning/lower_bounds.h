// Admissible lower bounds on the cost still to pay from a search state (beyond Costa 2018, whose
// branch-and-bound prunes on the cost so far only). Each never exceeds the true remaining cost:
//   tools   every tool other than the current one that a remaining target needs is picked up
//           at least once: (distinct such tools) x penalty (x 1 for the tool-changes objective);
//           or, where more, the fewest changes of an abstraction of the problem to the parts
//           where tools alternate (tool_change_bound.h);
//   travel  a path from the current point through all remaining targets is an edge from that
//           point and a spanning tree of the targets: at least the nearest of them plus their
//           minimum spanning tree (Prim, exact order of doubles);
//   removals every remaining target is one removal.
// With subassembly steps allowed none holds (one step may take several targets with the start
// tool), and the bound is 0.
#pragma once

#include "planning/problem.h"
#include "planning/tool_change_bound.h"

#include <optional>

namespace apart {

struct BoundOptions {
  bool tools = false, travel = false, removals = false;
  bool any() const { return tools || travel || removals; }
};

// Built once per search (the abstraction's table is computed here), asked at every state.
class RemainingBound {
 public:
  RemainingBound(const Problem& problem, const BoundOptions& options);
  // Not for two threads at once: it keeps its scratch between calls.
  double operator()(const Mask& remaining, const std::optional<StepChoice>& last) const;

 private:
  static constexpr size_t max_matrix_parts = 1024;  // the distances as a matrix up to this (8 MB)
  double travel_bound(const Mask& left, const std::optional<StepChoice>& last) const;
  const Problem& problem_;
  BoundOptions options_;
  std::optional<ToolChangeBound> changes_;
  std::vector<uint32_t> tool_of_;  // each part's tool as an index
  std::vector<double> distance_;   // (parts + start)^2, as Problem::travel computes them
  mutable std::vector<uint32_t> tool_seen_;
  mutable uint32_t stamp_ = 0;
  mutable std::vector<size_t> members_;
  mutable std::vector<double> reach_;
};

}  // namespace apart
