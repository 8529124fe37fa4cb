// Interchangeable parts: parts a solver may treat as one kind, so that it searches over how many
// of a kind are gone instead of over orderings of equals (issue 16; identical screws, nuts and
// washers of real products).
//
// Parts p and q are interchangeable when swapping them maps the problem onto itself: the same
// tool, the same role (fixed, target, fastener), for the costa objective the same reference point,
// and equivalent blocking. What "equivalent" has to cover is what the objective sees:
// - removals and tool changes see only whether a part can leave a state, which is decided by its
//   minimal blocker sets over all cells (a cell whose blockers include another cell's blockers is
//   never the only way out). Swapping p and q must map p's minimal sets onto q's and every other
//   part's onto its own;
// - direction changes see the cell, so there the swap must map the blockers cell by cell;
// - where states must stay connected, the swap must also map who touches whom.
// Where subassemblies may move, nothing is reduced (their reach sets are not covered here).
//
// Why this keeps the optimum: such a swap maps states to states of equal cost to go, so from any
// state, removing one present part of a kind costs the same as removing another. A search that
// takes only the lowest-numbered present part of each kind sees each multiset of kinds once and
// still reaches an optimal plan; swaps of this kind compose (p~q and q~r give p~r), so the kinds
// are classes. The same solid up to a motion is not required: equal blocking is what the plan
// depends on, and geometry that differs in a way the table cannot see does not change a plan.
#pragma once

#include "planning/problem.h"

#include <string>
#include <vector>

namespace apart {

class InterchangeableParts {
 public:
  InterchangeableParts() = default;  // no classes
  explicit InterchangeableParts(const Problem& problem);

  // Classes of two or more parts, each in part order; classes in order of their first part.
  const std::vector<std::vector<size_t>>& classes() const { return classes_; }
  bool any() const { return !classes_.empty(); }
  size_t parts_in_classes() const;
  // Why nothing could be reduced, where the problem rules it out ("" otherwise).
  const std::string& not_applicable() const { return not_applicable_; }

  // Drops the single-part choices of parts that have a lower-numbered part of their class still
  // in `remaining` (a search that keeps to this sees remaining sets that are, in every class, the
  // last members: one state per count).
  void keep_one_per_class(std::vector<StepChoice>& choices, const Mask& remaining) const;
  bool redundant(const StepChoice& choice, const Mask& remaining) const;  // what that drops
  std::string describe(const std::vector<std::string>& names) const;  // "{bolt0, bolt1}, {nut0, nut1}"

 private:
  std::vector<std::vector<size_t>> classes_;
  std::vector<size_t> class_of_;  // npos: in no class
  std::string not_applicable_;
};

}  // namespace apart
