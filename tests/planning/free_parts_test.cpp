// The free parts kept up to date (planning/free_parts.h) against asking the problem afresh: on
// random blocking tables of 5 to 200 parts (across the 64-part word), after every removal of a
// random order, the free set and each part's first free cell are Problem's; greedy, which uses
// them, gives the plan of the plain loop over Problem::choices.
#include "planning/free_parts.h"
#include "planning/solver.h"

#include <gtest/gtest.h>

#include <random>

namespace apart {
namespace {

// `tools` tools, points on a grid of `spread` steps a side (few steps: many equal distances),
// `penalty` a tool change.
Problem random_problem(std::mt19937& rng, size_t n, size_t cells, double density, ObjectiveKind kind, int tools_count = 2,
                       unsigned spread = 100, double penalty = 0.5) {
  std::vector<std::string> names;
  for (size_t i = 0; i < n; ++i) names.push_back("p" + std::to_string(i));
  std::vector<DirectionCell> directions;
  for (size_t c = 0; c < cells; ++c)  // mixed sizes, so the simplest-first order differs from table order
    directions.push_back({0, {Rational(static_cast<long>(rng() % 3)), Rational(static_cast<long>(rng() % 3)), Rational(1)}});
  auto table = std::make_shared<BlockingTable>(names, directions, false);
  std::bernoulli_distribution blocks(density);
  for (size_t c = 0; c < cells; ++c)
    for (size_t p = 0; p < n; ++p)
      for (size_t q = 0; q < n; ++q)
        if (p != q && blocks(rng)) table->add_blocker(p, c, Scope::global, q);
  Objective o;
  o.kind = kind;
  o.start_tool = "a";
  o.tool_change_penalty = penalty;
  std::vector<std::string> tools;
  std::vector<std::array<double, 3>> points;
  for (size_t i = 0; i < n; ++i)
    tools.push_back(std::string(1, static_cast<char>('a' + rng() % static_cast<unsigned>(tools_count)))),
        points.push_back({0.001 * (rng() % spread), 0.001 * (rng() % spread), 0.001 * (rng() % spread)});
  Mask fixed;
  if (rng() % 2) fixed.insert(rng() % n);
  return Problem(table, Scope::global, fixed, Mask(), o, tools, points);
}

TEST(FreeParts, AgreeWithTheProblemAfterEveryRemoval) {
  std::mt19937 rng(37);
  size_t checks = 0, freed_later = 0;
  for (int round = 0; round < 40; ++round) {
    const size_t n = 5 + rng() % 196, cells = 1 + rng() % 6;
    const Problem problem = random_problem(rng, n, cells, 0.5 / static_cast<double>(n) * (1 + rng() % 8), ObjectiveKind::costa);
    FreeParts free(problem);
    const size_t free_at_start = free.free().count();
    std::vector<size_t> order(n);
    for (size_t i = 0; i < n; ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    for (size_t removed = 0; removed <= n; ++removed) {
      const Mask& remaining = free.remaining();
      for (size_t p = 0; p < n; ++p) {
        const auto expected = remaining.has(p) ? problem.first_free_cell(p, remaining) : std::nullopt;
        EXPECT_EQ(free.free().has(p), expected.has_value() && !problem.fixed().has(p)) << "part " << p << " after " << removed;
        if (expected) {
          EXPECT_EQ(free.first_free_cell(p), expected) << "part " << p << " after " << removed;
        }
        ++checks;
      }
      if (removed < n) free.remove(order[removed]);
    }
    freed_later += n - free_at_start;
  }
  EXPECT_GT(checks, 10000u);
  EXPECT_GT(freed_later, 100u);  // the removals did free parts: the counts were exercised
}

// Greedy as it was written before (the plain loop over Problem::choices), the reference.
std::vector<StepChoice> plain_greedy(const Problem& problem) {
  Mask remaining = problem.all();
  std::vector<StepChoice> taken;
  while (!problem.done(remaining)) {
    std::optional<StepChoice> previous = taken.empty() ? std::nullopt : std::optional<StepChoice>(taken.back());
    std::optional<StepChoice> pick;
    double pick_cost = 0;
    for (const StepChoice& c : problem.choices(remaining)) {
      const double cost = problem.step_cost(previous, c);
      if (!pick || cost < pick_cost) pick = c, pick_cost = cost;
    }
    if (!pick) return {};
    taken.push_back(*pick);
    remaining -= moving_mask(*pick);
  }
  return taken;
}

// Greedy's plan is the plain loop's, step by step (none where it has none); its length.
size_t expect_plain_loop_plan(const Problem& problem, int round) {
  const std::vector<StepChoice> expected = plain_greedy(problem);
  const SolveResult r = make_solver("greedy", {})->solve(problem, {});
  EXPECT_EQ(r.plan.has_value(), !expected.empty()) << "round " << round;
  if (!r.plan || r.plan->steps.size() != expected.size()) {
    EXPECT_TRUE(!r.plan || expected.empty()) << "round " << round << ": " << r.plan->steps.size() << " steps, not " << expected.size();
    return 0;
  }
  for (size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(r.plan->steps[k].part, expected[k].part) << "round " << round << " step " << k;
    EXPECT_EQ(r.plan->steps[k].cell, expected[k].cell) << "round " << round << " step " << k;
  }
  return expected.size();
}

TEST(FreeParts, GreedyGivesThePlanOfThePlainLoop) {
  std::mt19937 rng(38);
  size_t plans = 0;
  for (int round = 0; round < 60; ++round) {
    const size_t n = 5 + rng() % 150;
    const ObjectiveKind kind = round % 3 == 0 ? ObjectiveKind::tool_changes : round % 3 == 1 ? ObjectiveKind::removals : ObjectiveKind::costa;
    const Problem problem = random_problem(rng, n, 1 + rng() % 4, 1.0 / static_cast<double>(n) * (1 + rng() % 4), kind);
    ASSERT_TRUE(problem.one_choice_per_part());
    plans += expect_plain_loop_plan(problem, round) > 0;
  }
  EXPECT_GT(plans, 20u);
}

// Greedy's cheapest free part (planning/cheapest_free.h) against the plain loop where ties are
// the rule: points on a grid of 2 to 6 steps a side (many parts at one distance, and at one
// place), one to four tools, tool changes that cost nothing, a distance step or the default.
TEST(FreeParts, GreedyBreaksTiesAsThePlainLoopDoes) {
  std::mt19937 rng(39);
  size_t plans = 0, steps = 0;
  for (int round = 0; round < 60; ++round) {
    const size_t n = 5 + rng() % 300;
    const double penalty = round % 3 == 0 ? 0.0 : round % 3 == 1 ? 0.001 : 0.5;
    const ObjectiveKind kind = round % 4 == 3 ? ObjectiveKind::tool_changes : ObjectiveKind::costa;
    const Problem problem = random_problem(rng, n, 1 + rng() % 3, 1.0 / static_cast<double>(n) * (1 + rng() % 3), kind,
                                           1 + static_cast<int>(rng() % 4), 2 + static_cast<unsigned>(rng() % 5), penalty);
    const size_t taken = expect_plain_loop_plan(problem, round);
    plans += taken > 0, steps += taken;
  }
  EXPECT_GT(plans, 20u);
  EXPECT_GT(steps, 2000u);
}

}  // namespace
}  // namespace apart
