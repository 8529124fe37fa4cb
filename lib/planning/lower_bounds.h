// Admissible lower bounds on the cost still to pay from a search state (beyond Costa 2018, whose
// branch-and-bound prunes on the cost so far only). Each never exceeds the true remaining cost:
//   tools   every tool other than the current one that a remaining target needs is picked up
//           at least once: (distinct such tools) x penalty (x 1 for the tool-changes objective);
//   travel  a path from the current point through all remaining targets is a spanning tree of
//           them, so at least their minimum spanning tree (Prim, exact order of doubles);
//   removals every remaining target is one removal.
// With subassembly steps allowed none holds (one step may take several targets with the start
// tool), and the bound is 0.
#pragma once

#include "planning/problem.h"

namespace apart {

struct BoundOptions {
  bool tools = false, travel = false, removals = false;
  bool any() const { return tools || travel || removals; }
};

double remaining_lower_bound(const Problem& problem, const Mask& remaining, const std::optional<StepChoice>& last,
                             const BoundOptions& options);

}  // namespace apart
