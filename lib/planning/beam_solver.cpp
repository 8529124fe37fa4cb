// beam: breadth-first over depths keeping the `width` cheapest partial plans (ties by the order
// they were made, so the result is deterministic); partial plans reaching the same state
// (removed set, last step) keep the cheapest. A baseline between greedy (width 1) and exact.
#include "planning/search_clock.h"
#include "planning/solvers.h"

#include <algorithm>
#include <limits>
#include <map>

namespace apart {
namespace {

class BeamSolver : public Solver {
 public:
  explicit BeamSolver(const Params& p) : width_(static_cast<size_t>(p.integer("width"))) {}

  SolveResult solve(const Problem& problem, const SolveOptions& options) override {
    SearchClock clock(options, "beam");
    SolveResult result;
    struct Partial {
      Mask remaining;
      double cost;
      std::vector<StepChoice> steps;
    };
    std::vector<Partial> beam{{problem.all(), 0, {}}};
    std::optional<Partial> best;
    while (!beam.empty()) {
      // Children as (parent, step) until they are kept: their steps are copied only then.
      struct Child {
        Mask remaining;
        double cost;
        size_t parent;
        StepChoice step;
      };
      std::vector<Child> next;
      std::map<std::pair<Mask, std::pair<Mask, size_t>>, size_t> index;  // state -> position in next
      for (size_t bi = 0; bi < beam.size(); ++bi) {
        const Partial& b = beam[bi];
        if (problem.done(b.remaining)) {
          if (!best || b.cost < best->cost) {
            best = b;
            ++result.stats.solutions_found;
            if (result.stats.seconds_to_first < 0) result.stats.seconds_to_first = clock.seconds();
            result.stats.seconds_to_best = clock.seconds();
          }
          continue;
        }
        ++result.stats.nodes_expanded;
        ++result.stats.feasibility_tests;
        std::optional<StepChoice> previous = b.steps.empty() ? std::nullopt : std::optional<StepChoice>(b.steps.back());
        for (const StepChoice& c : problem.choices(b.remaining)) {
          Child child{b.remaining - moving_mask(c), b.cost + problem.step_cost(previous, c), bi, c};
          auto key = std::make_pair(child.remaining, std::make_pair(moving_mask(c), problem.direction_matters() ? c.cell : 0));
          auto [it, inserted] = index.try_emplace(key, next.size());
          if (inserted) next.push_back(std::move(child));
          else if (child.cost < next[it->second].cost) next[it->second] = std::move(child);
        }
      }
      std::stable_sort(next.begin(), next.end(), [](const Child& a, const Child& b) { return a.cost < b.cost; });
      if (next.size() > width_) {
        result.stats.branches_pruned += next.size() - width_;
        next.resize(width_);
      }
      std::vector<Partial> kept;
      for (Child& c : next) {
        kept.push_back({std::move(c.remaining), c.cost, beam[c.parent].steps});
        kept.back().steps.push_back(c.step);
      }
      beam = std::move(kept);
      if (StopReason why = clock.over_budget(result.stats.nodes_expanded, 1); why != StopReason::finished) {  // once a depth
        result.stats.stopped_by = why;
        break;
      }
    }
    if (best) result.plan = make_plan(problem, best->steps);
    result.stats.seconds = clock.seconds();
    return result;
  }

 private:
  size_t width_;
};

}  // namespace

SolverInfo beam_solver_info() {
  return {"beam",
          "baseline: beam search keeping the cheapest partial plans per depth",
          {{ParamSpec::Type::integer, "width", "partial plans kept per depth", 8, 1, 1e7}},
          [](const Params& p) { return std::make_unique<BeamSolver>(p); },
          {.proves_optimality = false}};
}

}  // namespace apart
