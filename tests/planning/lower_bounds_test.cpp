// The searches' admissible bounds (planning/lower_bounds.h, planning/tool_change_bound.h) against
// the true cost still to pay, found by trying every order from every state of small problems.
#include "planning/lower_bounds.h"
#include "planning/solver.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <set>

namespace apart {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The least cost from `remaining` after `last` over every plan, by memoised recursion.
class CostToGo {
 public:
  explicit CostToGo(const Problem& problem) : problem_(problem) {}
  double operator()(const Mask& remaining, const std::optional<StepChoice>& last) {
    if (problem_.done(remaining)) return 0;
    const auto key = std::make_tuple(remaining.word(0), last ? last->part : SIZE_MAX, last ? last->cell : SIZE_MAX);
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    double best = kInfinity;
    for (const StepChoice& c : problem_.choices(remaining))
      best = std::min(best, problem_.step_cost(last, c) + (*this)(remaining - moving_mask(c), c));
    return memo_[key] = best;
  }

 private:
  const Problem& problem_;
  std::map<std::tuple<uint64_t, size_t, size_t>, double> memo_;
};

// Every state reachable from the start, with the step that led there.
void for_each_state(const Problem& problem, const std::function<void(const Mask&, const std::optional<StepChoice>&)>& visit) {
  std::set<std::tuple<uint64_t, size_t, size_t>> seen;
  std::function<void(const Mask&, const std::optional<StepChoice>&)> walk = [&](const Mask& remaining, const std::optional<StepChoice>& last) {
    if (!seen.insert({remaining.word(0), last ? last->part : SIZE_MAX, last ? last->cell : SIZE_MAX}).second) return;
    visit(remaining, last);
    if (problem.done(remaining)) return;
    for (const StepChoice& c : problem.choices(remaining)) walk(remaining - moving_mask(c), c);
  };
  walk(problem.all(), std::nullopt);
}

// The distinct tools other than the current one that the targets left need: the bound before the
// abstraction, to show where the abstraction says more.
size_t distinct_tools_needed(const Problem& problem, const Mask& remaining, const std::optional<StepChoice>& last) {
  std::set<std::string> tools;
  for (size_t p : parts_of(remaining & problem.targets()))
    if (problem.tools()[p] != problem.tool_before(last)) tools.insert(problem.tools()[p]);
  return tools.size();
}

TEST(LowerBounds, NeverAboveTheCostToGoAndConsistentAlongEveryStep) {
  std::mt19937 rng(37);
  const ObjectiveKind kinds[] = {ObjectiveKind::costa, ObjectiveKind::tool_changes, ObjectiveKind::removals};
  size_t states = 0, stronger = 0;
  for (int i = 0; i < 450; ++i) {
    const Problem problem = test::random_planning_problem(rng, kinds[i % 3]);
    const RemainingBound bound(problem, BoundOptions{true, true, true});
    CostToGo cost_to_go(problem);
    const double unit = problem.objective().kind == ObjectiveKind::costa ? problem.objective().tool_change_penalty : 1.0;
    for_each_state(problem, [&](const Mask& remaining, const std::optional<StepChoice>& last) {
      ++states;
      const double h = bound(remaining, last), truth = cost_to_go(remaining, last);
      const std::string what = "problem " + std::to_string(i) + " at " + mask_to_string(remaining, problem.part_names());
      if (truth < kInfinity) EXPECT_LE(h, truth + 1e-12) << what;
      for (const StepChoice& c : problem.choices(remaining))
        EXPECT_LE(h, problem.step_cost(last, c) + bound(remaining - moving_mask(c), c) + 1e-12) << what << " then " << problem.part_names()[c.part];
      if (problem.objective().kind == ObjectiveKind::tool_changes && h > static_cast<double>(distinct_tools_needed(problem, remaining, last)) * unit)
        ++stronger;
    });
  }
  EXPECT_GT(states, 5000u);
  EXPECT_GT(stronger, 50u);  // the abstraction is more than one change per tool
}

// A child's bound from its parent's spanning tree (expand, then child_floor and child) is the
// bound itself, up to the order of the sums; the floor is never above it, and where the part
// held pieces of the tree together it is below (so both paths are exercised).
TEST(LowerBounds, AChildsBoundFromItsParentsTreeIsTheBoundItself) {
  std::mt19937 rng(3701);
  size_t children = 0, rejoined = 0, refused = 0;
  for (int i = 0; i < 300; ++i) {
    const Problem problem = test::random_planning_problem(rng, ObjectiveKind::costa);
    const RemainingBound bound(problem, BoundOptions{true, true, true});
    for_each_state(problem, [&](const Mask& remaining, const std::optional<StepChoice>&) {
      if (problem.done(remaining)) return;
      const std::vector<StepChoice> steps = problem.choices(remaining);
      bound.expand(remaining);
      for (size_t k = 0; k < steps.size(); ++k) {
        const StepChoice& c = steps[k];
        const Mask after = remaining - moving_mask(c);
        const double direct = bound(after, c);
        const std::string what = "problem " + std::to_string(i) + " at " + mask_to_string(remaining, problem.part_names()) +
                                 " then " + problem.part_names()[c.part];
        if (k % 2 == 0) {  // the floor first, then the rest of the same sum
          const double floor = bound.child_floor(after, c), full = bound.child(after, c);
          EXPECT_LE(floor, full) << what;
          EXPECT_NEAR(full, direct, 1e-12 * std::max(1.0, direct)) << what;
          rejoined += floor < full - 1e-12;
        } else {
          EXPECT_NEAR(bound.child(after, c), direct, 1e-12 * std::max(1.0, direct)) << what;
        }
        ++children;
      }
      // Not a child of the state expanded: refused, never a wrong bound.
      // (Where the tree is built: single-part steps, targets left on both sides. The tree is of the
      // targets, so another set of the same targets is the same child to it.)
      if (remaining.count() > 2 && !steps.empty() && !problem.subassemblies() && remaining.intersects(problem.targets())) {
        const Mask elsewhere = problem.all() - Mask::single(remaining.first()) - Mask::single(remaining.next(remaining.first()));
        const Mask child_targets = (remaining - moving_mask(steps.front())) & problem.targets();
        if (elsewhere.intersects(problem.targets()) && !((elsewhere & problem.targets()) == child_targets)) {
          EXPECT_THROW(bound.child(elsewhere, steps.front()), std::logic_error) << mask_to_string(remaining, problem.part_names());
          ++refused;
        }
      }
    });
  }
  EXPECT_GT(children, 5000u);
  EXPECT_GT(rejoined, 200u);
  EXPECT_GT(refused, 200u);
}

// Where the abstraction keeps every part that can move, it is the problem itself: its value at
// the start is the fewest tool changes of any plan.
TEST(ToolChangeBound, HoldingEveryPartItIsTheFewestChanges) {
  std::mt19937 rng(2026);
  size_t compared = 0;
  for (int i = 0; i < 400; ++i) {
    const Problem problem = test::random_planning_problem(rng, ObjectiveKind::tool_changes);
    const ToolChangeBound changes(problem);
    if (changes.parts().size() != (problem.all() - problem.fixed()).count()) continue;
    const double optimum = CostToGo(problem)(problem.all(), std::nullopt);
    if (optimum == kInfinity) continue;
    EXPECT_EQ(changes.changes(problem.all(), problem.objective().start_tool), optimum) << "problem " << i;
    ++compared;
  }
  EXPECT_GT(compared, 60u);
}

// The toolhead's hot end, cut down: the heat break (a wrench part) leaves upwards once the
// heatsink is off, which the bowden coupler (wrench) holds, or downwards once the heater block is
// off, which the nozzle (wrench) holds. From the gripper the best is wrench (coupler, nozzle),
// gripper (heatsink, heater block), wrench (heat break): 3 changes. Counting tools says 1.
TEST(ToolChangeBound, TheHotEndsDisjunctionForcesThreeChanges) {
  const std::vector<std::string> names{"coupler", "heatsink", "heat break", "heater block", "nozzle"};
  auto table = std::make_shared<BlockingTable>(names, std::vector<DirectionCell>{{0, {0, 0, 1}}, {1, {0, 0, -1}}}, false);
  const size_t up = 0, down = 1;
  auto blocks = [&](size_t part, size_t cell, std::vector<size_t> by) {
    for (size_t b : by) table->add_blocker(part, cell, Scope::global, b);
  };
  blocks(0, down, {1, 2, 3, 4});
  blocks(1, up, {0}), blocks(1, down, {2, 3, 4});
  blocks(2, up, {0, 1}), blocks(2, down, {3, 4});
  blocks(3, up, {0, 1, 2}), blocks(3, down, {4});
  blocks(4, up, {0, 1, 2, 3});
  Objective objective;
  objective.start_tool = "gripper";
  const std::vector<std::string> tools{"wrench", "gripper", "wrench", "gripper", "wrench"};
  const Problem problem(table, Scope::global, Mask(), Mask(), objective, tools, std::vector<std::array<double, 3>>(5, {0, 0, 0}));
  EXPECT_EQ(ToolChangeBound(problem).changes(problem.all(), "gripper"), 3u);
  EXPECT_EQ(distinct_tools_needed(problem, problem.all(), std::nullopt), 1u);
  const double penalty = objective.tool_change_penalty;
  EXPECT_EQ(RemainingBound(problem, BoundOptions{true, true, true})(problem.all(), std::nullopt), 3 * penalty);
  const SolveResult r = make_solver("exact", {})->solve(problem, SolveOptions{});
  ASSERT_TRUE(r.plan);
  EXPECT_TRUE(r.stats.proven_optimal);
  EXPECT_EQ(r.plan->cost, 3 * penalty);
}

}  // namespace
}  // namespace apart
