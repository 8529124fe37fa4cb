// exact: the certified optimum by dynamic programming over removed sets, layer by layer (one
// removal per layer). A state is the set removed so far and what the cost of the next step
// depends on: the last part (its reference point and tool) and, for direction changes, the last
// direction. Costs are non-negative, so states no cheaper than the best finished plan are
// dropped; with unit costs (removals) the first layer that finishes is optimal (breadth-first).
// A memory guard stops beyond `max_states` stored states (stop reason "states", the best plan so
// far if any, not proven). Where every complete plan costs the same (removals of every part, one
// per step) the first plan found is the optimum: no layers are built.
// Beyond plain dynamic programming, each switchable: `incumbent` starts the best plan as the
// cheaper of greedy's and a 32-wide beam search's (states no cheaper are dropped); `bounds` makes
// the search best-first on cost + an admissible bound on what is left (lower_bounds.h), see
// best_first. Neither can drop a state that leads to a cheaper plan, so the result is still the
// optimum; `bounds: 0, incumbent: 0` is the plain layers, the oracle the tests check them against.
// `symmetry` takes, of interchangeable parts (interchangeable.h), only the lowest-numbered one
// still there: one state per count of each kind instead of one per subset (issue 16).
#include "planning/interchangeable.h"
#include "planning/lower_bounds.h"
#include "planning/search_clock.h"
#include "planning/solver.h"
#include "planning/solvers.h"

#include <limits>
#include <queue>
#include <stdexcept>
#include <unordered_map>

namespace apart {
namespace {

struct Key {
  Mask removed;
  Mask last;           // what the last step moved; empty: nothing removed yet
  uint32_t last_cell;  // its cell, where the objective depends on the direction
  friend bool operator==(const Key&, const Key&) = default;
};
struct KeyHash {
  size_t operator()(const Key& k) const {
    // Over the first words as it was over machine-word masks (same table order, same ties).
    uint64_t h = k.removed.word(0) * 0x9E3779B97F4A7C15ULL ^ (k.last.word(0) * 0xC2B2AE3D27D4EB4FULL) ^ k.last_cell;
    for (size_t i = 1; i < std::max(k.removed.word_count(), k.last.word_count()); ++i)
      h = (h ^ (k.removed.word(i) * 0x9E3779B97F4A7C15ULL) ^ (k.last.word(i) * 0xC2B2AE3D27D4EB4FULL)) * 0xFF51AFD7ED558CCDULL;
    return std::hash<uint64_t>()(h);
  }
};
struct Entry {
  double cost;
  Key parent;
  StepChoice choice;
};

struct State {  // best-first: a state's cheapest arrival, and whether it has been expanded
  Entry entry;
  bool closed = false;
};

class ExactSolver : public Solver {
 public:
  explicit ExactSolver(const Params& p)
      : max_states_(static_cast<size_t>(p.integer("max_states"))),
        bounds_(p.boolean("bounds")),
        incumbent_(p.boolean("incumbent")),
        symmetry_(p.boolean("symmetry")) {}

  SolveResult solve(const Problem& problem, const SolveOptions& options) override {
    SearchClock clock(options, "exact");
    SolveResult result;
    incumbent_plan_.reset();
    Stats& st = result.stats;
    if (every_plan_costs_the_same(problem)) return any_plan(problem, result, clock);
    kinds_ = symmetry_ ? InterchangeableParts(problem) : InterchangeableParts();
    if (kinds_.any()) {
      st.counters["interchangeable_classes"] = static_cast<double>(kinds_.classes().size());
      st.counters["interchangeable_parts"] = static_cast<double>(kinds_.parts_in_classes());
    }
    const bool by_direction = problem.direction_matters();

    double best = std::numeric_limits<double>::infinity();
    if (incumbent_) {
      // The cheaper of greedy's plan and a beam search's (32 wide): the closer the first best is
      // to the optimum, the more states the bounds drop.
      // They run within the budget: the node budget is theirs too, the time budget is shared.
      SolveOptions quiet;
      quiet.budget = options.budget;
      const SolverInfo& beam = find_solver("beam");
      std::vector<SolveResult> heuristics{find_solver("greedy").make(Params())->solve(problem, quiet)};
      if (options.budget.seconds > 0) quiet.budget.seconds = std::max(1e-3, options.budget.seconds - clock.seconds());
      heuristics.push_back(beam.make(Params(beam.params, {{"width", "32"}}, "beam"))->solve(problem, quiet));
      for (const SolveResult& r : heuristics)
        if (r.plan && r.plan->cost < best) {
          best = r.plan->cost, incumbent_plan_ = r.plan;
          st.solutions_found = 1;
          st.seconds_to_first = st.seconds_to_best = clock.seconds();
        }
    }
    if (bounds_) return best_first(problem, result, clock, best);

    std::vector<std::unordered_map<Key, Entry, KeyHash>> layers(1);
    layers[0][Key{{}, {}, 0}] = Entry{0, Key{{}, {}, 0}, {0, 0}};
    size_t stored = 1;
    std::optional<std::pair<size_t, Key>> best_at;
    const bool unit_costs = problem.objective().kind == ObjectiveKind::removals;
    for (size_t depth = 0; !layers[depth].empty(); ++depth) {
      layers.emplace_back();
      auto& next = layers[depth + 1];
      for (const auto& [key, entry] : layers[depth]) {
        if (entry.cost >= best) continue;
        Mask remaining = problem.all() - key.removed;
        if (problem.done(remaining)) {
          best = entry.cost, best_at = {depth, key};
          if (st.seconds_to_first < 0) st.seconds_to_first = clock.seconds();
          st.seconds_to_best = clock.seconds();
          ++st.solutions_found;
          continue;
        }
        ++st.nodes_expanded;
        if (StopReason why = clock.over_budget(st.nodes_expanded); why != StopReason::finished) {
          st.stopped_by = why;
          st.lower_bound = frontier_bound(layers[depth], best);
          return finish(problem, layers, best_at, result, clock);
        }
        clock.report(st.nodes_expanded, best);
        std::optional<StepChoice> previous;
        if (key.last) previous = entry.choice;
        ++st.feasibility_tests;
        for (const StepChoice& c : choices(problem, remaining)) {
          double cost = entry.cost + problem.step_cost(previous, c);
          if (cost >= best) {
            ++st.branches_pruned;
            continue;
          }
          Key child{key.removed | moving_mask(c), moving_mask(c), by_direction ? static_cast<uint32_t>(c.cell) : 0u};
          auto [it, inserted] = next.try_emplace(child, Entry{cost, key, c});
          if (inserted && ++stored > max_states_) {
            // A guard, not an error: the best plan so far (if any) comes back, not proven.
            st.stopped_by = StopReason::state_guard;
            st.counters["states"] = static_cast<double>(stored);
            st.lower_bound = frontier_bound(layers[depth], best);
            return finish(problem, layers, best_at, result, clock);
          }
          if (!inserted && cost < it->second.cost) it->second = Entry{cost, key, c};
        }
      }
      if (unit_costs && best_at) break;  // breadth-first: the first finishing layer is optimal
    }
    st.proven_optimal = true;
    return finish(problem, layers, best_at, result, clock);
  }

 private:
  std::vector<StepChoice> choices(const Problem& problem, const Mask& remaining) const {
    std::vector<StepChoice> out = problem.choices(remaining);
    kinds_.keep_one_per_class(out, remaining);
    return out;
  }

  // With bounds: best-first (A*) on cost so far + admissible bound. The bounds are consistent
  // (a step's cost is at least the drop of the bound: the spanning tree from the next part plus
  // the step's travel spans the one from here, and a tool the bound counted is paid for or still
  // counted), so the first finished state taken from the queue is optimal and no state needs
  // expanding twice; states are merged as in the layers. A stop's lower bound is the least
  // cost + bound still queued.
  SolveResult& best_first(const Problem& problem, SolveResult& result, SearchClock& clock, double best) {
    Stats& st = result.stats;
    BoundOptions bound_options;
    bound_options.tools = bound_options.travel = bound_options.removals = true;
    const RemainingBound bound(problem, bound_options);
    const bool by_direction = problem.direction_matters();
    using Node = std::pair<const Key, State>;  // a state in the map: nodes never move
    struct Queued {
      double f, g;
      uint64_t order;  // ties: first queued first, so runs repeat exactly
      Node* node;      // not a copy of the key: the queue holds several entries per state
      bool bounded;    // f holds the state's own bound; else its parent's f, which is no more
      bool operator>(const Queued& o) const { return f != o.f ? f > o.f : order > o.order; }
    };
    std::priority_queue<Queued, std::vector<Queued>, std::greater<>> open;
    std::unordered_map<Key, State, KeyHash> states;
    const Key root{{}, {}, 0};
    Node* root_node = &*states.try_emplace(root, State{Entry{0, root, {0, 0}}}).first;
    open.push({bound(problem.all(), std::nullopt), 0, 0, root_node, true});
    uint64_t order = 1;
    size_t taken = 0;
    std::optional<Key> goal;
    auto stop = [&](StopReason why) {
      st.stopped_by = why;
      st.lower_bound = std::min(best, open.empty() ? best : open.top().f);
    };
    while (!open.empty()) {
      if (open.top().f >= best) break;  // nothing queued can beat the best plan: it is optimal
      Queued q = open.top();
      open.pop();
      State& s = q.node->second;
      const Key& key = q.node->first;
      if (s.closed || q.g > s.entry.cost) continue;  // a cheaper copy was taken already
      // The budget counts states taken from the queue, bounded or expanded: both are the work.
      if (StopReason why = clock.over_budget(++taken); why != StopReason::finished) {
        open.push(q);  // still open: its bound counts
        stop(why);
        return finish_best_first(problem, states, goal, result, clock);
      }
      const Mask remaining = problem.all() - key.removed;
      std::optional<StepChoice> previous;
      if (key.last) previous = s.entry.choice;
      if (!q.bounded) {
        // Bounds are computed when a state is first taken, not for every child made (a spanning
        // tree costs the square of the parts): consistent bounds never fall below the parent's f.
        const double f = q.g + bound(remaining, previous);
        if (f >= best) {
          ++st.branches_pruned;
          continue;
        }
        q.f = std::max(q.f, f), q.bounded = true;
        if (!open.empty() && q.f > open.top().f) {
          open.push(q);
          continue;
        }
      }
      s.closed = true;
      if (problem.done(remaining)) {
        best = q.g, goal = key;
        ++st.solutions_found;
        if (st.seconds_to_first < 0) st.seconds_to_first = clock.seconds();
        st.seconds_to_best = clock.seconds();
        break;
      }
      ++st.nodes_expanded;
      clock.report(st.nodes_expanded, best);
      ++st.feasibility_tests;
      for (const StepChoice& c : choices(problem, remaining)) {
        const double g = q.g + problem.step_cost(previous, c);
        const double f = std::max(q.f, g);
        if (f >= best) {
          ++st.branches_pruned;
          continue;
        }
        Key child{key.removed | moving_mask(c), moving_mask(c), by_direction ? static_cast<uint32_t>(c.cell) : 0u};
        auto [it, inserted] = states.try_emplace(std::move(child), State{Entry{g, key, c}});
        if (!inserted) {
          if (it->second.closed || g >= it->second.entry.cost) continue;
          it->second.entry = Entry{g, key, c};
        } else if (states.size() > max_states_) {
          st.counters["states"] = static_cast<double>(states.size());
          stop(StopReason::state_guard);
          return finish_best_first(problem, states, goal, result, clock);
        }
        open.push({f, g, order++, &*it, false});
      }
    }
    st.proven_optimal = true;
    return finish_best_first(problem, states, goal, result, clock);
  }

  SolveResult& finish_best_first(const Problem& problem, const std::unordered_map<Key, State, KeyHash>& states,
                                 const std::optional<Key>& goal, SolveResult& result, SearchClock& clock) {
    if (goal) {
      std::vector<StepChoice> choices;
      for (Key key = *goal; !key.removed.empty();) {
        const Entry& e = states.at(key).entry;
        choices.insert(choices.begin(), e.choice);
        key = e.parent;
      }
      result.plan = make_plan(problem, choices);
    } else if (incumbent_plan_) {
      result.plan = incumbent_plan_;  // nothing cheaper than the first best plan
    }
    result.stats.seconds = clock.seconds();
    return result;
  }

  // Removals, every part to go, one part per step: every complete plan has one step per
  // non-fixed part, so the first one found is optimal, and the breadth-first layers (all subsets
  // of the parts) would be work for nothing.
  static bool every_plan_costs_the_same(const Problem& problem) {
    return problem.objective().kind == ObjectiveKind::removals && !problem.selective() && !problem.subassemblies() &&
           !problem.connected_required();  // connected states: a greedy order can end where no step is allowed
  }

  // Removal only frees parts, so taking any removable part until none is left finds a complete
  // plan exactly when one exists (Problem::never_removable decides the same): proven either way.
  SolveResult& any_plan(const Problem& problem, SolveResult& result, SearchClock& clock) {
    Stats& st = result.stats;
    std::vector<StepChoice> choices;
    Mask remaining = problem.all();
    while (!problem.done(remaining)) {
      ++st.nodes_expanded, ++st.feasibility_tests;
      const std::vector<StepChoice> options = problem.choices(remaining);
      if (options.empty()) break;
      choices.push_back(options.front());
      remaining -= moving_mask(options.front());
    }
    if (problem.done(remaining)) {
      result.plan = make_plan(problem, choices);
      st.solutions_found = 1;
      st.seconds_to_first = st.seconds_to_best = clock.seconds();
    }
    st.proven_optimal = true;
    st.counters["every_plan_costs_the_same"] = 1;
    result.stats.seconds = clock.seconds();
    return result;
  }

  // Stopped while expanding layer `depth`: a plan not found yet has at least `depth` steps
  // (shorter ones have all been met) and so passes through a state of that layer, whose cost it
  // cannot undercut (costs are non-negative). So the optimum is at least the least of those
  // costs, or the best plan found.
  static double frontier_bound(const std::unordered_map<Key, Entry, KeyHash>& layer, double best) {
    double bound = best;
    for (const auto& [key, entry] : layer) bound = std::min(bound, entry.cost);
    return bound;
  }

  SolveResult& finish(const Problem& problem, const std::vector<std::unordered_map<Key, Entry, KeyHash>>& layers,
                      const std::optional<std::pair<size_t, Key>>& best_at, SolveResult& result, SearchClock& clock) {
    if (best_at) {
      std::vector<StepChoice> choices;
      Key key = best_at->second;
      for (size_t depth = best_at->first; depth > 0; --depth) {
        const Entry& e = layers[depth].at(key);
        choices.insert(choices.begin(), e.choice);
        key = e.parent;
      }
      result.plan = make_plan(problem, choices);
    } else if (incumbent_plan_) {
      result.plan = incumbent_plan_;  // nothing cheaper than greedy's plan
    }
    result.stats.seconds = clock.seconds();
    return result;
  }

  size_t max_states_;
  bool bounds_, incumbent_, symmetry_;
  InterchangeableParts kinds_;
  std::optional<Plan> incumbent_plan_;
};

}  // namespace

SolverInfo exact_solver_info() {
  return {"exact",
          "certified optimum: dynamic programming over removed sets (breadth-first for removals)",
          {{ParamSpec::Type::integer, "max_states", "memory guard: states stored at most", 2e7, 1, 1e9},
           {ParamSpec::Type::boolean, "bounds", "drop states whose cost plus an admissible bound reaches the best plan (tools, travel, removals)", 1, 0, 1},
           {ParamSpec::Type::boolean, "incumbent", "start from the cheaper of greedy's and a 32-wide beam search's plan as the best so far", 1, 0, 1},
           {ParamSpec::Type::boolean, "symmetry", "of interchangeable parts (same tool, role and blocking) take only the lowest-numbered one left", 1, 0, 1}},
          [](const Params& p) { return std::make_unique<ExactSolver>(p); },
          {.proves_optimality = true}};
}

}  // namespace apart
