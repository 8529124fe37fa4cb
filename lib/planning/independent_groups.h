// Parts that never block one another fall apart into independent groups: join p and q where
// either blocks the other along some cell (the problem's scope), and each connected class of the
// parts that can move is a group. Fixed parts join nothing: they never move, so a cell they block
// is closed to a part whatever else is gone. Removing a part of one group then never frees or
// blocks a part of another, so any order of one group's plan interleaved with another's is a plan.
//
// For the fewest removals the optimum is the sum of the groups' optima, each from its own search
// (exact_solver.cpp, `decompose`): states add up over the groups instead of multiplying. For the
// other objectives it is not: a step's travel and tool change depend on the step before it, which
// may belong to another group (two groups with the same two tools interleave to save changes),
// so there the groups are searched together (ExactSolver tests show both).
#pragma once

#include "planning/problem.h"

#include <vector>

namespace apart {

// The groups, each a set of parts that are not fixed, in order of their lowest part. One group
// where everything hangs together (or nothing can move: none).
std::vector<Mask> independent_groups(const Problem& problem);

}  // namespace apart
