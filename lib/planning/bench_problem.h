// A subassembly a step took out whole, as a problem of its own: the subassembly taken apart on
// the bench (complete disassembly, one of its parts held), so that a plan with subassembly steps
// still separates every part (the ADXL module that slides off its plate in one piece, the hot end
// swapped whole). The literature's subassembly steps end there (Wilson's reach sets, Costa 2018's
// two-handed steps); the bench plans are apart's, for users who recycle or repair the module.
#pragma once

#include "planning/plan.h"
#include "planning/problem.h"

#include <memory>
#include <vector>

namespace apart {

// Some of a problem's parts as a problem of their own.
struct PartOfProblem {
  std::vector<size_t> parts;  // the whole's index of each of its parts, in the whole's order
  std::shared_ptr<Problem> problem;
};

// The parts of `group` alone: the same cells, scope, objective, tools and reference points;
// blocking among them only (the rest is gone); `fixed` (some of them, no target) fixed; the
// whole's targets among them where it is selective (reached, not the rest taken off), else every
// part not fixed; contacts among them where the whole keeps states connected; single parts only.
PartOfProblem part_of_problem(const Problem& whole, const Mask& group, const Mask& fixed);

struct BenchProblem : PartOfProblem {
  size_t held = 0;  // the part held, by the whole's index
};

// The parts of `group` (two or more) alone, `held` (one of them, no target) fixed, as above
// (pipeline/bench_plans.h allows subassembly steps after a proof that none exists, as the whole's
// plan did).
BenchProblem bench_problem(const Problem& whole, const Mask& group, size_t held);

// A plan of the part, by the whole's part indices.
Plan plan_in_whole(const PartOfProblem& part, const Plan& plan);

}  // namespace apart
