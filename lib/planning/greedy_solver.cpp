// greedy: the cheapest feasible step each time (ties by part order) until the targets are gone;
// the plan Costa 2018's best-first search reaches first, computed without a search.
#include "planning/cheapest_free.h"
#include "planning/free_parts.h"
#include "planning/search_clock.h"
#include "planning/solvers.h"

namespace apart {
namespace {

class GreedySolver : public Solver {
 public:
  SolveResult solve(const Problem& problem, const SolveOptions& options) override {
    SearchClock clock(options, "greedy");
    SolveResult result;
    Mask remaining = problem.all();
    std::vector<StepChoice> taken;
    // One choice per part: the free parts kept up to date (the same choices, in the same part
    // order, as problem.choices, without asking every part again after each step).
    // The cheapest of them found without asking each one again either (planning/cheapest_free.h).
    std::optional<FreeParts> free;
    std::optional<CheapestFree> cheapest;
    if (problem.one_choice_per_part()) free.emplace(problem), cheapest.emplace(problem);
    while (!problem.done(remaining)) {
      ++result.stats.nodes_expanded;
      ++result.stats.feasibility_tests;
      std::optional<StepChoice> previous = taken.empty() ? std::nullopt : std::optional<StepChoice>(taken.back());
      std::optional<StepChoice> pick;
      if (free) {
        for (size_t p : free->take_newly_free()) cheapest->add(p);
        if (const std::optional<size_t> p = cheapest->cheapest(previous)) pick = StepChoice{*p, *free->first_free_cell(*p)};
      } else {
        double pick_cost = 0;
        for (const StepChoice& c : problem.choices(remaining)) {
          double cost = problem.step_cost(previous, c);
          if (!pick || cost < pick_cost) pick = c, pick_cost = cost;
        }
      }
      if (!pick) break;  // stuck: no plan along this path
      taken.push_back(*pick);
      remaining -= moving_mask(*pick);
      if (free)
        for (size_t p : parts_of(moving_mask(*pick))) free->remove(p), cheapest->remove(p);
    }
    if (problem.done(remaining)) {
      result.plan = make_plan(problem, taken);
      result.stats.solutions_found = 1;
      result.stats.seconds_to_first = result.stats.seconds_to_best = clock.seconds();
    }
    result.stats.seconds = clock.seconds();
    return result;
  }
};

}  // namespace

SolverInfo greedy_solver_info() {
  return {"greedy", "baseline: the cheapest feasible step each time", {}, [](const Params&) { return std::make_unique<GreedySolver>(); },
          {.proves_optimality = false}};
}

}  // namespace apart
