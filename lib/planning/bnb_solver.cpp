// bnb: Costa et al. 2018, Algorithm 1 (seed 000, section IV). A recursive depth-first search
// that computes the removal steps at each node, sorts them by step cost and takes the cheapest
// first (best-first), so that the first leaf reached is the greedy plan; the cost so far prunes
// every step that cannot beat the best plan found. Steps found feasible at a node are cached
// and reused below it without a new feasibility test (removing parts never blocks others); the
// cache is rebuilt per node, so what a branch learned is dropped on backtracking. Options stop at
// the first solution or below a threshold.
//
// Beyond the paper, each switchable: admissible lower bounds on the remaining cost added to the
// cost so far before comparing with the best (lower_bounds.h), and dominance: a state (removed
// set, last step) reached again at no lower cost is pruned.
//
// And `symmetry`: of interchangeable parts (interchangeable.h) only the lowest-numbered one
// still there is branched on; the others' subtrees are the same up to a swap (on by default).
//
// Ambiguity in the paper: it prunes with f < C where f = H + cost(n); we count each step cut by
// that test as one pruned branch, and each node whose steps were computed as one expansion (the
// paper's 12 nodes for the 12-step first solution of configuration 1 fit this count). With the
// direction-changes objective the options are (part, direction) pairs and the cache is off.
#include "planning/interchangeable.h"
#include "planning/lower_bounds.h"
#include "planning/search_clock.h"
#include "planning/solvers.h"
#include "planning/search_tree.h"

#include <algorithm>
#include <limits>
#include <unordered_map>

namespace apart {
namespace {

struct Settings {
  bool cache, stop_at_first, dominance, symmetry;
  double threshold;  // stop when a plan costs less; 0: off
  BoundOptions bounds;
};

class BranchAndBound : public Solver {
 public:
  explicit BranchAndBound(const Params& p)
      : settings_{p.boolean("cache"), p.boolean("stop_at_first"), p.boolean("dominance"), p.boolean("symmetry"), p.real("threshold"),
                  BoundOptions{p.boolean("tool_bound"), p.boolean("travel_bound"), p.boolean("count_bound")}} {}

  SolveResult solve(const Problem& problem, const SolveOptions& options) override {
    Search search(problem, options, settings_);
    return search.run();
  }

 private:
  struct Search {
    struct Step {
      StepChoice choice;
      double cost;
    };

    const Problem& problem;
    const SolveOptions& options;
    Settings settings;
    SearchClock clock;
    SolveResult result;
    double best = std::numeric_limits<double>::infinity();  // C
    double so_far = 0;                                       // H
    // After a stop: the least (cost so far + admissible bound) over the nodes left unexplored.
    double open_bound = std::numeric_limits<double>::infinity();
    std::vector<StepChoice> applied, best_plan;              // G, B
    Mask remaining;
    bool stop = false;
    std::unordered_map<Mask, std::vector<std::pair<std::pair<Mask, size_t>, double>>> seen;  // dominance: removed -> (last step, H)
    SearchTree tree;
    InterchangeableParts kinds;
    RemainingBound bounds;

    Search(const Problem& p, const SolveOptions& o, const Settings& s)
        : problem(p), options(o), settings(s), clock(o, "bnb"), remaining(p.all()), tree(o.search_tree_limit), bounds(p, s.bounds) {}

    SolveResult run() {
      if (settings.symmetry) kinds = InterchangeableParts(problem);
      if (kinds.any()) {
        result.stats.counters["interchangeable_classes"] = static_cast<double>(kinds.classes().size());
        result.stats.counters["interchangeable_parts"] = static_cast<double>(kinds.parts_in_classes());
      }
      recurse({}, tree.root());
      Stats& st = result.stats;
      if (best < std::numeric_limits<double>::infinity()) result.plan = make_plan(problem, best_plan);
      st.proven_optimal = st.stopped_by == StopReason::finished;
      // Every plan not met yet lies below an unexplored node, whose bound is admissible: the
      // optimum is at least the least of those and the best plan found.
      if (!st.proven_optimal) st.lower_bound = std::min(best, open_bound);
      st.seconds = clock.seconds();
      if (options.search_tree) tree.write_dot(*options.search_tree);
      return result;
    }

    // The admissible bound on what is left to pay from `left` after `step` (0 with bounds off).
    double bound_below(Mask left, const std::optional<StepChoice>& step) const {
      return settings.bounds.any() ? bounds(left, step) : 0.0;
    }

    std::optional<StepChoice> last() const {
      return applied.empty() ? std::nullopt : std::optional<StepChoice>(applied.back());
    }

    bool dominated() {
      std::pair<Mask, size_t> last_key = applied.empty() ? std::pair<Mask, size_t>{Mask(), 0}
                                                         : std::pair<Mask, size_t>{moving_mask(applied.back()), applied.back().cell};
      auto& list = seen[problem.all() - remaining];
      for (auto& [key, cost] : list)
        if (key == last_key) {
          if (so_far >= cost) return true;
          cost = so_far;
          return false;
        }
      list.push_back({last_key, so_far});
      return false;
    }

    // FindDisassemblyPlan(S): `cached` holds steps known feasible at the parent.
    void recurse(const std::vector<StepChoice>& cached, size_t node) {
      Stats& st = result.stats;
      if (problem.done(remaining)) {  // recursion termination
        if (so_far < best) {           // new solution found
          best = so_far, best_plan = applied;
          ++st.solutions_found;
          if (st.seconds_to_first < 0) st.seconds_to_first = clock.seconds();
          st.seconds_to_best = clock.seconds();
          tree.mark_solution(node);
          if (settings.stop_at_first) stop = true, st.stopped_by = StopReason::first_solution;
          if (settings.threshold > 0 && best < settings.threshold) stop = true, st.stopped_by = StopReason::threshold;
        }
        return;
      }
      if (StopReason why = clock.over_budget(st.nodes_expanded + 1); why != StopReason::finished) {
        stop = true, st.stopped_by = why;
        // (so_far is a sum of costs added and taken off again: rounding can take it below 0.)
        open_bound = std::min(open_bound, std::max(0.0, so_far + bound_below(remaining, last())));
        return;
      }
      ++st.nodes_expanded;
      clock.report(st.nodes_expanded, best);
      std::vector<Step> steps = compute_steps(cached);  // u, sorted for best-first
      std::vector<StepChoice> for_children;              // z = S + u
      if (settings.cache && !problem.direction_matters())
        for (const Step& s : steps) for_children.push_back(s.choice);
      // Symmetry after the cache took them all: a part of a kind waits for the lower ones.
      std::erase_if(steps, [&](const Step& s) { return kinds.redundant(s.choice, remaining); });
      for (size_t i = 0; i < steps.size(); ++i) {
        const Step& s = steps[i];
        if (stop) {
          // The steps not taken stay open. A plan below one of them costs at least the cheapest
          // such step more than this node, and at least this node's admissible bound. (A bound
          // per step can be tighter, but 300 spanning trees at each of 300 depths made a stop on
          // 300 parts take 5 s; steps are sorted, so the cheapest is the first not taken.)
          open_bound = std::min(open_bound, std::max(0.0, so_far + std::max(steps[i].cost, bound_below(remaining, last()))));
          return;
        }
        double f = so_far + s.cost;
        remaining -= moving_mask(s.choice);
        applied.push_back(s.choice);
        double bound = bound_below(remaining, s.choice);
        bool prune = !(f + bound < best);  // prune branches
        if (!prune && settings.dominance) {
          double saved = so_far;
          so_far = f;
          prune = dominated();
          so_far = saved;
        }
        size_t child = tree.add(node, problem.step_name(s.choice), f, prune);
        if (prune) {
          ++st.branches_pruned;
        } else {
          so_far = f;
          std::vector<StepChoice> below;
          for (const StepChoice& c : for_children)
            if (!c.moving && !(moving_mask(s.choice).has(c.part))) below.push_back(c);
          recurse(below, child);
          so_far -= s.cost;  // backtracking
        }
        applied.pop_back();
        remaining |= moving_mask(s.choice);
      }
    }

    // ComputeDisassemblySteps(S, q): cached parts keep their direction, the others are tested.
    std::vector<Step> compute_steps(const std::vector<StepChoice>& cached) {
      std::vector<StepChoice> choices;
      if (problem.direction_matters()) {
        ++result.stats.feasibility_tests;
        choices = problem.choices(remaining);
      } else {
        for (size_t p = 0; p < problem.part_count(); ++p) {
          if (!remaining.has(p) || (problem.fixed().has(p))) continue;
          auto hit = std::find_if(cached.begin(), cached.end(), [&](const StepChoice& c) { return c.part == p; });
          if (hit != cached.end()) {
            choices.push_back(*hit);
            continue;
          }
          ++result.stats.feasibility_tests;
          if (auto cell = problem.first_free_cell(p, remaining)) choices.push_back({p, *cell});
        }
        // Subassemblies change with every removal: never cached.
        if (problem.subassemblies())
          for (const StepChoice& s : problem.subassembly_choices(remaining)) choices.push_back(s);
        // Connected states change with every removal too: checked at each node, after the cache.
        problem.drop_floating(choices, remaining);
      }
      std::vector<Step> steps;
      for (const StepChoice& c : choices) steps.push_back({c, problem.step_cost(last(), c)});
      std::stable_sort(steps.begin(), steps.end(), [](const Step& a, const Step& b) { return a.cost < b.cost; });
      return steps;  // SortByStepCost
    }
  };

  Settings settings_;
};

}  // namespace

SolverInfo bnb_solver_info() {
  using T = ParamSpec::Type;
  return {"bnb",
          "Costa 2018 branch-and-bound: best-first depth-first search with step caching; optional bounds and dominance",
          {{T::boolean, "cache", "reuse feasible steps below the node that found them (Costa 2018)", 1, 0, 1},
           {T::boolean, "stop_at_first", "stop at the first solution (the best-first plan)", 0, 0, 1},
           {T::real, "threshold", "stop at the first plan cheaper than this; 0: off", 0, 0, 1e300},
           {T::boolean, "tool_bound", "lower bound: tools still to pick up (beyond the paper)", 0, 0, 1},
           {T::boolean, "travel_bound", "lower bound: spanning tree of the remaining points (beyond the paper)", 0, 0, 1},
           {T::boolean, "count_bound", "lower bound: one unit per remaining target, removals objective (on by default: it proves at the first plan where all plans are equally long)", 1, 0, 1},
           {T::boolean, "dominance", "prune a (removed set, last step) state reached again at no lower cost", 0, 0, 1},
           {T::boolean, "symmetry", "of interchangeable parts (same tool, role and blocking) branch only on the lowest-numbered one left", 1, 0, 1}},
          [](const Params& p) { return std::make_unique<BranchAndBound>(p); },
          {.proves_optimality = true, .search_tree = true}};
}

}  // namespace apart
