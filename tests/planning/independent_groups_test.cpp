// Independent groups (planning/independent_groups.h) and the exact solver's search group by group
// for the fewest removals, against the whole searched at once and the plain layers.
#include "planning/bench_problem.h"
#include "planning/independent_groups.h"
#include "planning/solver.h"

#include <gtest/gtest.h>

#include <random>

namespace apart {
namespace {

// Parts in blocks that block only within themselves, and a fixed part that may block anyone (it
// joins nothing); random targets. Blocks of one part are groups of their own.
Problem blocks_problem(std::mt19937& rng, ObjectiveKind kind) {
  std::uniform_int_distribution<int> coin(0, 99);
  std::vector<size_t> block;
  const size_t blocks = 1 + rng() % 3;
  for (size_t b = 0; b < blocks; ++b)
    for (size_t k = 0, size = 1 + rng() % 4; k < size; ++k) block.push_back(b);
  const size_t n = block.size() + 1, fixed = n - 1;  // the last part fixed
  std::vector<std::string> names;
  for (size_t p = 0; p < n; ++p) names.push_back("p" + std::to_string(p));
  std::vector<DirectionCell> cells{{0, {0, 0, 1}}, {1, {1, 0, 0}}, {2, {0, -1, 0}}};
  auto table = std::make_shared<BlockingTable>(names, cells, false);
  for (size_t c = 0; c < cells.size(); ++c)
    for (size_t p = 0; p < fixed; ++p) {
      for (size_t q = 0; q < fixed; ++q)
        if (q != p && block[q] == block[p] && coin(rng) < 45) table->add_blocker(p, c, Scope::global, q);
      if (coin(rng) < 15) table->add_blocker(p, c, Scope::global, fixed);
    }
  Objective o;
  o.kind = kind;
  o.start_tool = "a";
  std::vector<std::string> tools;
  std::vector<std::array<double, 3>> points;
  for (size_t p = 0; p < n; ++p) tools.push_back(coin(rng) < 50 ? "a" : "b"), points.push_back({coin(rng) / 100.0, coin(rng) / 100.0, 0});
  Mask targets;
  for (size_t p = 0; p < fixed; ++p)
    if (coin(rng) < 35) targets.insert(p);
  if (!targets) targets.insert(0);
  return Problem(table, Scope::global, Mask::single(fixed), targets, o, tools, points);
}

bool relates(const Problem& problem, size_t p, size_t q) {
  for (size_t c = 0; c < problem.table().cell_count(); ++c)
    if (problem.blockers_of(p, c).has(q) || problem.blockers_of(q, c).has(p)) return true;
  return false;
}

// A partition of the parts that can move, with no blocking across groups, each group connected by
// blocking (checked by a walk of the test's own).
TEST(IndependentGroups, AreTheConnectedClassesOfTheBlockingRelation) {
  std::mt19937 rng(4711);
  size_t several = 0;
  for (int i = 0; i < 300; ++i) {
    const Problem problem = blocks_problem(rng, ObjectiveKind::removals);
    const std::vector<Mask> groups = independent_groups(problem);
    Mask all;
    for (const Mask& g : groups) {
      EXPECT_FALSE(g.intersects(all)) << i;
      all |= g;
      Mask reached = Mask::single(g.first()), frontier = reached;
      while (frontier) {
        Mask next;
        for (size_t p : parts_of(frontier))
          for (size_t q : parts_of(g - reached))
            if (relates(problem, p, q)) next.insert(q);
        reached |= next, frontier = next;
      }
      EXPECT_EQ(reached, g) << i << ": a group that does not hang together";
      for (const Mask& h : groups)
        if (!(h == g))
          for (size_t p : parts_of(g))
            for (size_t q : parts_of(h)) EXPECT_FALSE(relates(problem, p, q)) << i << ": p" << p << " and p" << q;
    }
    EXPECT_EQ(all, problem.all() - problem.fixed()) << i;
    several += groups.size() > 1;
  }
  EXPECT_GT(several, 150u);
}

SolveResult solve(const Problem& problem, const std::map<std::string, std::string>& params) {
  SolveResult r = make_solver("exact", params)->solve(problem, SolveOptions{});
  if (r.plan) EXPECT_EQ(validate_plan(problem, *r.plan), "");
  return r;
}

// The fewest removals is the sum of the groups' fewest: searched group by group, as one search,
// and by the plain layers, the same optimum (and the same feasibility).
TEST(ExactSolver, TheFewestRemovalsGroupByGroupAreTheWholesOptimum) {
  std::mt19937 rng(1301);
  size_t compared = 0, decomposed = 0, fewer = 0;
  for (int i = 0; i < 300; ++i) {
    const Problem problem = blocks_problem(rng, ObjectiveKind::removals);
    const SolveResult by_groups = solve(problem, {});
    const SolveResult whole = solve(problem, {{"decompose", "0"}});
    const SolveResult plain = solve(problem, {{"decompose", "0"}, {"bounds", "0"}, {"incumbent", "0"}});
    EXPECT_TRUE(by_groups.stats.proven_optimal) << i;
    ASSERT_EQ(by_groups.plan.has_value(), plain.plan.has_value()) << i;
    ASSERT_EQ(whole.plan.has_value(), plain.plan.has_value()) << i;
    if (by_groups.stats.counters.count("independent_groups")) ++decomposed;
    if (!plain.plan) continue;
    EXPECT_EQ(by_groups.plan->cost, plain.plan->cost) << i;
    EXPECT_EQ(whole.plan->cost, plain.plan->cost) << i;
    fewer += by_groups.stats.nodes_expanded < whole.stats.nodes_expanded;
    ++compared;
  }
  EXPECT_GT(compared, 150u);
  EXPECT_GT(decomposed, 100u);
  EXPECT_GT(fewer, 20u);
}

// Why the other objectives are searched whole: four free parts, tools a, b, a, b, start with a.
// Each part is a group of its own, and the groups' fewest tool changes add up to 2 (each b part
// alone needs a change), where the whole needs 1 (both a parts, then both b parts).
TEST(ExactSolver, ToolChangesAreNotTheSumOfTheGroups) {
  const std::vector<std::string> names{"a1", "b1", "a2", "b2"};
  auto table = std::make_shared<BlockingTable>(names, std::vector<DirectionCell>{{0, {0, 0, 1}}}, false);
  Objective o;
  o.kind = ObjectiveKind::tool_changes;
  o.start_tool = "a";
  const Problem problem(table, Scope::global, Mask(), Mask(), o, {"a", "b", "a", "b"}, std::vector<std::array<double, 3>>(4, {0, 0, 0}));
  const std::vector<Mask> groups = independent_groups(problem);
  ASSERT_EQ(groups.size(), 4u);
  double sum = 0;
  for (const Mask& g : groups) {
    const PartOfProblem part = part_of_problem(problem, g, Mask());
    const SolveResult r = solve(*part.problem, {});
    ASSERT_TRUE(r.plan);
    sum += r.plan->cost;
  }
  EXPECT_EQ(sum, 2);
  const SolveResult whole = solve(problem, {});
  ASSERT_TRUE(whole.plan);
  EXPECT_TRUE(whole.stats.proven_optimal);
  EXPECT_EQ(whole.plan->cost, 1);
  EXPECT_EQ(whole.stats.counters.count("independent_groups"), 0u);
}

}  // namespace
}  // namespace apart
