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

  // The same bound for the children of one state, faster: expand(parent's remaining) builds the
  // targets' spanning tree once, and child(child's remaining, step) takes the step's part out of
  // it instead of building a tree per child. By the cut property the tree's other edges stay in a
  // minimum spanning tree of the rest, so only the pieces the part joined are joined again, by
  // their cheapest edges (none to join where the part is a leaf). The value is the same spanning
  // tree weight as operator()'s, summed in another order.
  void expand(const Mask& remaining) const;
  double child(const Mask& remaining, const StepChoice& step) const;
  // Never above child(remaining, step), in time linear in the parts: the tree's edges that do not
  // meet the part, without joining its pieces again. A search rules most children out on it
  // alone; child(remaining, step) right after it finishes the same sum.
  double child_floor(const Mask& remaining, const StepChoice& step) const;

 private:
  static constexpr size_t max_matrix_parts = 1024;  // the distances as a matrix up to this (8 MB)
  double tools_bound(const Mask& remaining, const Mask& left, const std::optional<StepChoice>& last) const;
  double travel_bound(const Mask& left, const std::optional<StepChoice>& last) const;
  double nearest(const Mask& left, const std::optional<StepChoice>& last) const;
  void check_child(const Mask& left, const StepChoice& step) const;
  double tree_kept(size_t part) const;  // the expanded tree's edges away from `part`
  double rejoin() const;                // what joins the pieces tree_kept left
  double prim(double* tree_weights, int* tree_parents) const;  // over members_, with the tree
  const Problem& problem_;
  BoundOptions options_;
  std::optional<ToolChangeBound> changes_;
  std::vector<uint32_t> tool_of_;   // each part's tool as an index; the start tool's is start_tool_
  uint32_t start_tool_ = 0;
  std::vector<Mask> tool_targets_;  // per tool index, the targets that need it
  std::vector<size_t> abstract_tool_of_;  // each tool index as changes_ numbers it
  std::vector<double> distance_;   // (parts + start)^2, as Problem::travel computes them
  mutable std::vector<size_t> members_;
  mutable std::vector<double> reach_;
  // The expanded state: its targets, their tree (parent and edge weight per member; the first is
  // the root), each part's place among the members (-1: none), pieces' labels while a part is out.
  mutable bool expanded_ = false;
  mutable Mask expanded_left_;
  mutable double expanded_tree_ = 0;
  mutable std::vector<size_t> tree_members_;
  mutable std::vector<size_t> tree_order_, order_, out_, piece_start_, by_piece_;
  mutable size_t pieces_ = 0, floor_part_ = Mask::npos;
  mutable double floor_rest_ = 0, floor_tree_ = 0;  // child_floor's tools + nearest, and its tree
  mutable std::vector<int> tree_parent_, member_of_, piece_, from_;
  mutable std::vector<double> tree_weight_, between_;
};

}  // namespace apart
