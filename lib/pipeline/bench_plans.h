// Bench plans (planning/bench_problem.h): after a plan whose steps take subassemblies out whole,
// each subassembly planned apart on its own, its largest part held, by the same solver and
// options: one part at a time, or with subassembly steps where that is proven impossible (their
// own bench plans in turn). Each bench plan is validated on its problem
// and certified on the whole assembly (the mesh engine at its directions, from the
// subassembly's parts).
#pragma once

#include "core/report.h"
#include "pipeline/pipeline.h"
#include "planning/bench_problem.h"
#include "planning/plan.h"

#include <functional>
#include <vector>

namespace apart {

struct BenchPlan {
  size_t after_step = 0;  // the step (from 0) of the plan above that took the subassembly out
  BenchProblem bench;     // its parts and the one held, by the whole problem's indices
  SolveResult result;                // on bench.problem
  std::vector<BenchPlan> benches;    // its own subassembly steps, taken apart in turn
};

// The bench plans of `plan` (a plan of `loaded`'s problem): none where it has no subassembly steps.
// `may_drop_connected`: connected states were a default (pipeline/plan_fallbacks.h), so a bench
// that keeps them by no plan found is planned again without, said.
std::vector<BenchPlan> plan_benches(const LoadedProblem& loaded, const Plan& plan, const std::function<SolveResult(const Problem&)>& solve,
                                    const Reporter& report = {}, bool may_drop_connected = false);

}  // namespace apart
