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
// With bounds, once the table holds `guide_after` states, a beam `guide_width` wide ranked by
// cost plus the bound runs; no state above its plan's cost is stored from then on (guided_limit),
// and the search stays the same search below that line.
// `symmetry` takes, of interchangeable parts (interchangeable.h), only the lowest-numbered one
// still there: one state per count of each kind instead of one per subset (issue 16).
#include "planning/bench_problem.h"
#include "planning/independent_groups.h"
#include "planning/interchangeable.h"
#include "planning/lower_bounds.h"
#include "planning/search_clock.h"
#include "planning/solver.h"
#include "planning/solvers.h"

#include <atomic>
#include <deque>
#include <future>
#include <limits>
#include <queue>
#include <stdexcept>
#include <unordered_map>

#include <tsl/robin_map.h>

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

// Best-first: a state, its cheapest arrival (the parent by its place in the table), and whether it has been expanded.
struct Node {
  Key key;
  double cost;
  uint32_t parent;
  StepChoice choice;
  bool closed = false;
};
// The best-first table finds a state's node through an open-addressing hash table (robin-map): the
// node-based std::unordered_map was a third of the toolhead's proof, a cache miss per pointer.
// Its slots move as it grows, so it holds places in the node list, not nodes.
struct MixedKeyHash {
  size_t operator()(const Key& k) const {  // KeyHash's bits mixed (its low bits follow the sets' low bits only)
    uint64_t h = KeyHash()(k);
    h ^= h >> 33, h *= 0xFF51AFD7ED558CCDULL, h ^= h >> 33, h *= 0xC4CEB9FE1A85EC53ULL, h ^= h >> 33;
    return h;
  }
};
using NodeIndex = tsl::robin_map<Key, uint32_t, MixedKeyHash, std::equal_to<Key>, std::allocator<std::pair<Key, uint32_t>>, true>;

// The exact solver's guiding beam (a beam ranked by cost plus the bound, beam_solver.cpp) on a
// thread of its own, so that it runs on the second core while the search goes on. The search
// takes its plan at a fixed count of states, waiting there if need be, so that what the search
// stores, and so its figures, are the same run to run; where the search ends first the beam is
// cancelled and nothing of it is used.
class GuidingBeam {
 public:
  GuidingBeam() = default;
  GuidingBeam(const GuidingBeam&) = delete;
  GuidingBeam& operator=(const GuidingBeam&) = delete;
  ~GuidingBeam() { cancel_ = true; }  // then result_ waits for the thread: it stops within a depth

  void start(const Problem& problem, const SolveOptions& options, double seconds_used, size_t width) {
    options_.budget = options.budget;
    if (options.budget.seconds > 0) options_.budget.seconds = std::max(1e-3, options.budget.seconds - seconds_used);
    options_.cancel = &cancel_;
    result_ = std::async(std::launch::async, [this, &problem, width] {
      const SolverInfo& beam = find_solver("beam");
      return beam.make(Params(beam.params, {{"width", std::to_string(width)}, {"bound", "1"}}, "beam"))->solve(problem, options_);
    });
    started_ = true;
  }
  bool started() const { return started_; }
  bool taken() const { return taken_; }
  std::optional<Plan> take() {
    taken_ = true;
    return result_.get().plan;
  }

 private:
  std::atomic<bool> cancel_{false};
  SolveOptions options_;  // the beam's: the search's budget less what it used, no messages
  bool started_ = false, taken_ = false;
  std::future<SolveResult> result_;
};

class ExactSolver : public Solver {
 public:
  explicit ExactSolver(const Params& p)
      : max_states_(static_cast<size_t>(p.integer("max_states"))),
        bounds_(p.boolean("bounds")),
        incumbent_(p.boolean("incumbent")),
        guide_width_(static_cast<size_t>(p.integer("guide_width"))),
        guide_after_(static_cast<size_t>(p.integer("guide_after"))),
        decompose_(p.boolean("decompose")),
        symmetry_(p.boolean("symmetry")) {}

  SolveResult solve(const Problem& problem, const SolveOptions& options) override {
    SearchClock clock(options, "exact");
    SolveResult result;
    incumbent_plan_.reset();
    Stats& st = result.stats;
    if (every_plan_costs_the_same(problem)) return any_plan(problem, result, clock);
    if (decompose_ && problem.objective().kind == ObjectiveKind::removals && !problem.subassemblies() &&
        !problem.connected_required())
      if (std::vector<Mask> groups = independent_groups(problem); groups.size() > 1) return by_groups(problem, groups, options, result, clock);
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
    if (bounds_) return best_first(problem, options, result, clock, best);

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
  // A beam ranked by cost plus the bound (beam_solver.cpp) usually ends at or near the optimum
  // (the toolhead: 2.476 at width 2048, 2.478 at 256, where the 32-wide beam by cost alone gives
  // 2.562). No state above its plan's cost is kept, which on the toolhead took the search from
  // 23 million states and 7.9 GB to 1.9 GB. Only above, never at: the search still finds the plan
  // it finds without the line (the states it takes, in their order, are those at or below it),
  // so its plans and figures stay as they were. The beam's work grows with its width and the cube
  // of the parts (a spanning tree per state kept, a depth per part): 10^8 / parts^3 wide at most,
  // so narrower beyond 46 parts and none beyond 232. It runs on the second core beside the search
  // (GuidingBeam).
  size_t guide_width(const Problem& problem) const {
    const double parts = static_cast<double>(problem.part_count());
    const size_t width = std::min<size_t>(guide_width_, static_cast<size_t>(1e8 / (parts * parts * parts + 1)));
    return width < 8 || problem.subassemblies() ? 0 : width;  // subassembly steps: no bound to guide it
  }

  // The guiding beam's plan, waited for: its cost is the line (+inf without one).
  double take_guide(GuidingBeam& guide, Stats& st) {
    guided_plan_ = guide.take();
    if (!guided_plan_) return std::numeric_limits<double>::infinity();
    st.counters["guided_beam_cost"] = guided_plan_->cost;
    // The beam and the search add the same step costs in other orders: the line sits the sums'
    // rounding above the plan's cost, so a state the search takes is never cut for an ulp.
    return guided_plan_->cost + 1e-9 * std::max(1.0, guided_plan_->cost);
  }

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
  // A child's bound is computed when it is made, from its parent's spanning tree (the children of
  // a state differ from it by one part): a child that cannot beat the best plan is never stored
  // or queued, so memory holds the states below the best plan only, and each queued entry is a
  // state's own f (on the toolhead a bound taken later, when the state came up, was computed for
  // nearly every child anyway, and each state was queued twice).
  SolveResult& best_first(const Problem& problem, const SolveOptions& options, SolveResult& result, SearchClock& clock, double best) {
    Stats& st = result.stats;
    guided_plan_.reset();
    double limit = std::numeric_limits<double>::infinity();  // the guiding beam's line, once the table is large
    GuidingBeam guide;
    const size_t width = guide_width(problem);
    BoundOptions bound_options;
    bound_options.tools = bound_options.travel = bound_options.removals = true;
    const RemainingBound bound(problem, bound_options);
    const bool by_direction = problem.direction_matters();
    struct Queued {
      double f, g;
      uint64_t order;  // ties: first queued first, so runs repeat exactly
      uint32_t node;   // the queue may hold a state again, cheaper: the stale copies are skipped
      bool operator>(const Queued& o) const { return f != o.f ? f > o.f : order > o.order; }
    };
    std::priority_queue<Queued, std::vector<Queued>, std::greater<>> open;
    std::deque<Node> nodes;  // grows without moving what it holds
    NodeIndex index;
    const double root_bound = bound(problem.all(), std::nullopt);
    nodes.push_back(Node{Key{{}, {}, 0}, 0, 0, {0, 0}});
    index.emplace(nodes[0].key, 0);
    open.push({root_bound, 0, 0, 0});
    uint64_t order = 1;
    size_t taken = 0;
    std::optional<uint32_t> goal;
    auto stop = [&](StopReason why) {
      st.stopped_by = why;
      st.lower_bound = std::min(best, open.empty() ? best : open.top().f);
      if (guide.started() && !guide.taken()) take_guide(guide, st);  // its plan may be the best there is
    };
    while (!open.empty()) {
      if (open.top().f >= best) break;  // nothing queued can beat the best plan: it is optimal
      const Queued q = open.top();
      open.pop();
      if (nodes[q.node].closed || q.g > nodes[q.node].cost) continue;  // a cheaper copy was taken already
      if (StopReason why = clock.over_budget(++taken); why != StopReason::finished) {
        open.push(q);  // still open: its bound counts
        stop(why);
        return finish_best_first(problem, nodes, goal, result, clock);
      }
      nodes[q.node].closed = true;
      const Key key = nodes[q.node].key;  // a copy: the node list grows below
      const Mask remaining = problem.all() - key.removed;
      std::optional<StepChoice> previous;
      if (key.last) previous = nodes[q.node].choice;
      if (problem.done(remaining)) {
        best = q.g, goal = q.node;
        ++st.solutions_found;
        if (st.seconds_to_first < 0) st.seconds_to_first = clock.seconds();
        st.seconds_to_best = clock.seconds();
        break;
      }
      ++st.nodes_expanded;
      clock.report(st.nodes_expanded, best);
      ++st.feasibility_tests;
      bound.expand(remaining);
      for (const StepChoice& c : choices(problem, remaining)) {
        const double g = q.g + problem.step_cost(previous, c);
        if (g >= best) {
          ++st.branches_pruned;
          continue;
        }
        // The bound before the table: most children cannot beat the best plan and need no
        // look-up, and the bound's floor rules out most of them without joining the tree's
        // pieces again.
        const Mask child_remaining = remaining - moving_mask(c);
        auto ruled_out = [&](double f) { return f >= best || f > limit; };
        if (ruled_out(std::max(q.f, g + bound.child_floor(child_remaining, c)))) {
          ++st.branches_pruned;
          continue;
        }
        const double f = std::max(q.f, g + bound.child(child_remaining, c));  // consistent bounds: never below the parent's f
        if (ruled_out(f)) {
          ++st.branches_pruned;
          continue;
        }
        Key child{key.removed | moving_mask(c), moving_mask(c), by_direction ? static_cast<uint32_t>(c.cell) : 0u};
        const size_t hash = MixedKeyHash()(child);
        auto it = index.find(child, hash);
        Node* known = it != index.end() ? &nodes[it->second] : nullptr;
        if (known && (known->closed || g >= known->cost)) continue;
        uint32_t at;
        if (known) {
          known->cost = g, known->parent = q.node, known->choice = c;
          at = it->second;
        } else {
          if (nodes.size() >= max_states_ || nodes.size() >= std::numeric_limits<uint32_t>::max()) {
            stop(StopReason::state_guard);
            return finish_best_first(problem, nodes, goal, result, clock);
          }
          at = static_cast<uint32_t>(nodes.size());
          index.emplace_hint(it, child, at);
          nodes.push_back(Node{std::move(child), g, q.node, c});
          // Small searches end before the beam would pay for itself: it starts once the table
          // holds guide_after states, and from twice as many no state above its plan is stored.
          if (width && !guide.started() && nodes.size() >= guide_after_) guide.start(problem, options, clock.seconds(), width);
          if (guide.started() && !guide.taken() && nodes.size() >= 2 * guide_after_) limit = take_guide(guide, st);
        }
        open.push({f, g, order++, at});
      }
    }
    st.proven_optimal = true;
    return finish_best_first(problem, nodes, goal, result, clock);
  }

  SolveResult& finish_best_first(const Problem& problem, const std::deque<Node>& nodes, const std::optional<uint32_t>& goal,
                                 SolveResult& result, SearchClock& clock) {
    result.stats.counters["states"] = static_cast<double>(nodes.size());
    if (goal) {
      std::vector<StepChoice> choices;
      for (uint32_t at = *goal; at != 0; at = nodes[at].parent) choices.insert(choices.begin(), nodes[at].choice);
      result.plan = make_plan(problem, choices);
    } else if (incumbent_plan_ || guided_plan_) {
      // Nothing cheaper than the first best plan, or stopped: the cheapest plan known.
      result.plan = !guided_plan_ || (incumbent_plan_ && incumbent_plan_->cost <= guided_plan_->cost) ? incumbent_plan_ : guided_plan_;
    }
    result.stats.seconds = clock.seconds();
    return result;
  }

  // The fewest removals, group by group (independent_groups.h): each group with a target is a
  // problem of its own (its parts and the fixed ones), searched without the others; the plan is
  // the groups' plans one after another, its cost their sum. Proven where every group's is; a
  // stopped group's lower bound adds up with the others' optima.
  SolveResult& by_groups(const Problem& problem, const std::vector<Mask>& groups, const SolveOptions& options, SolveResult& result,
                         SearchClock& clock) {
    Stats& st = result.stats;
    ExactSolver alone = *this;
    alone.decompose_ = false;
    std::vector<StepChoice> steps;
    bool planned = true, proven = true;
    double lower = 0;
    size_t searched = 0;
    for (const Mask& group : groups) {
      if (!group.intersects(problem.targets())) continue;  // nothing there needs to go
      ++searched;
      const PartOfProblem part = part_of_problem(problem, group | problem.fixed(), problem.fixed());
      SolveOptions own = options;
      if (options.budget.seconds > 0) own.budget.seconds = std::max(1e-3, options.budget.seconds - clock.seconds());
      if (options.budget.nodes > 0) own.budget.nodes = options.budget.nodes > st.nodes_expanded ? options.budget.nodes - st.nodes_expanded : 1;
      const SolveResult r = alone.solve(*part.problem, own);
      st.nodes_expanded += r.stats.nodes_expanded, st.branches_pruned += r.stats.branches_pruned;
      st.feasibility_tests += r.stats.feasibility_tests;
      proven = proven && r.stats.proven_optimal;
      if (r.stats.stopped_by != StopReason::finished) st.stopped_by = r.stats.stopped_by;
      if (!r.plan) {
        planned = false;
        if (r.stats.proven_optimal) break;  // a target of this group can never leave: no plan at all, proven
        continue;
      }
      lower += r.stats.proven_optimal ? r.plan->cost : r.stats.lower_bound.value_or(0);
      for (const PlanStep& step : plan_in_whole(part, *r.plan).steps) steps.push_back(step.choice());
    }
    st.counters["independent_groups"] = static_cast<double>(searched);
    st.proven_optimal = proven;
    if (planned) {
      result.plan = make_plan(problem, steps);
      st.solutions_found = 1;
      st.seconds_to_first = st.seconds_to_best = clock.seconds();
      if (!proven) st.lower_bound = std::min(lower, result.plan->cost);
    }
    st.seconds = clock.seconds();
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
  bool bounds_, incumbent_;
  size_t guide_width_, guide_after_;
  bool decompose_;
  bool symmetry_;
  InterchangeableParts kinds_;
  std::optional<Plan> incumbent_plan_, guided_plan_;
};

}  // namespace

SolverInfo exact_solver_info() {
  return {"exact",
          "certified optimum: dynamic programming over removed sets (breadth-first for removals)",
          {{ParamSpec::Type::integer, "max_states", "memory guard: states stored at most", 2e7, 1, 1e9},
           {ParamSpec::Type::boolean, "bounds", "drop states whose cost plus an admissible bound reaches the best plan (tools, travel, removals)", 1, 0, 1},
           {ParamSpec::Type::integer, "guide_width", "with bounds: a beam this wide (at most 10^8 / parts^3, none below 8), ranked by cost plus the bound, sets the line above which no state is kept (0: none)", 1024, 0, 1e6},
           {ParamSpec::Type::integer, "guide_after", "with bounds: states stored before the guiding beam runs", 1e5, 0, 1e9},
           {ParamSpec::Type::boolean, "decompose", "fewest removals: search each group of parts that never block one another's on its own (independent_groups.h)", 1, 0, 1},
           {ParamSpec::Type::boolean, "incumbent", "start from the cheaper of greedy's and a 32-wide beam search's plan as the best so far", 1, 0, 1},
           {ParamSpec::Type::boolean, "symmetry", "of interchangeable parts (same tool, role and blocking) take only the lowest-numbered one left", 1, 0, 1}},
          [](const Params& p) { return std::make_unique<ExactSolver>(p); },
          {.proves_optimality = true}};
}

}  // namespace apart
