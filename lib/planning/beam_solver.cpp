// beam: breadth-first over depths keeping the `width` cheapest partial plans (ties by the order
// they were made, so the result is deterministic); partial plans reaching the same state
// (removed set, last step) keep the cheapest. A baseline between greedy (width 1) and exact.
// With `bound`, the beam keeps the least cost so far plus the admissible bound on what is left
// (lower_bounds.h; beyond Costa 2018): a partial plan that has put off its long moves no longer
// looks cheap. The exact solver takes such a beam's plan as the line above which no state is kept.
#include "planning/lower_bounds.h"
#include "planning/search_clock.h"
#include "planning/solvers.h"

#include <algorithm>
#include <limits>
#include <map>

namespace apart {
namespace {

class BeamSolver : public Solver {
 public:
  explicit BeamSolver(const Params& p) : width_(static_cast<size_t>(p.integer("width"))), guided_(p.boolean("bound")) {}

  SolveResult solve(const Problem& problem, const SolveOptions& options) override {
    SearchClock clock(options, "beam");
    SolveResult result;
    struct Partial {
      Mask remaining;
      double cost;
      std::vector<StepChoice> steps;
    };
    std::optional<RemainingBound> bound;
    if (guided_) bound.emplace(problem, BoundOptions{true, true, true});
    std::vector<Partial> beam{{problem.all(), 0, {}}};
    std::optional<Partial> best;
    while (!beam.empty()) {
      // Children as (parent, step) until they are kept: their steps are copied only then.
      struct Child {
        Mask remaining;
        double cost;
        size_t parent;
        StepChoice step;
        double rank;  // what the beam keeps the least of: cost so far, or cost plus the bound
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
        if (guided_) bound->expand(b.remaining);
        for (const StepChoice& c : problem.choices(b.remaining)) {
          Child child{b.remaining - moving_mask(c), b.cost + problem.step_cost(previous, c), bi, c, 0};
          child.rank = guided_ ? child.cost + bound->child(child.remaining, c) : child.cost;
          auto key = std::make_pair(child.remaining, std::make_pair(moving_mask(c), problem.direction_matters() ? c.cell : 0));
          auto [it, inserted] = index.try_emplace(key, next.size());
          if (inserted) next.push_back(std::move(child));
          else if (child.cost < next[it->second].cost) next[it->second] = std::move(child);
        }
      }
      std::stable_sort(next.begin(), next.end(), [](const Child& a, const Child& b) { return a.rank < b.rank; });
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
  bool guided_;
};

}  // namespace

SolverInfo beam_solver_info() {
  return {"beam",
          "baseline: beam search keeping the cheapest partial plans per depth",
          {{ParamSpec::Type::integer, "width", "partial plans kept per depth", 8, 1, 1e7},
           {ParamSpec::Type::boolean, "bound", "keep the least cost so far plus the admissible bound on what is left (lower_bounds.h), not the least cost so far", 0, 0, 1}},
          [](const Params& p) { return std::make_unique<BeamSolver>(p); },
          {.proves_optimality = false}};
}

}  // namespace apart
