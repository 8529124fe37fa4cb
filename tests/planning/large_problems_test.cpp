// Planning beyond one machine word of parts: every solver on problems of 70 to 1,000 parts, with
// answers that are known (a forced order) or checked by the validator, and the sets of parts that
// straddle word boundaries.
#include "datasets/random_precedence.h"
#include "planning/plan_report.h"
#include "planning/precedence_problem.h"
#include "planning/solver.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace apart {
namespace {

// A stack of n parts along z, part i resting on part i - 1: part i is blocked upwards by i + 1
// and sideways (x) by its neighbours, so the only plan takes the top first. Tools
// alternate, so the costa objective has tool changes to count.
Problem stack_problem(size_t n, ObjectiveKind kind, const std::vector<std::string>& targets = {}, Mask fixed = Mask()) {
  std::vector<std::string> names;
  for (size_t i = 0; i < n; ++i) names.push_back("s" + std::to_string(i));
  auto table = std::make_shared<BlockingTable>(names, std::vector<DirectionCell>{{0, {0, 0, 1}}, {0, {1, 0, 0}}}, false);
  for (size_t i = 0; i + 1 < n; ++i) table->add_blocker(i, 0, Scope::global, i + 1);
  for (size_t i = 0; i + 1 < n; ++i) table->add_blocker(i, 1, Scope::global, i + 1), table->add_blocker(i + 1, 1, Scope::global, i);
  Objective o;
  o.kind = kind;
  o.start_tool = "g";
  std::vector<std::string> tools;
  std::vector<std::array<double, 3>> points;
  for (size_t i = 0; i < n; ++i) tools.push_back(i % 2 ? "s" : "g"), points.push_back({0, 0, 0.01 * static_cast<double>(i)});
  Mask target_mask;
  for (const std::string& t : targets) target_mask.insert(static_cast<size_t>(std::find(names.begin(), names.end(), t) - names.begin()));
  return Problem(table, Scope::global, fixed, target_mask, o, tools, points);
}

std::vector<std::string> top_down(size_t n, size_t down_to = 0) {
  std::vector<std::string> out;
  for (size_t i = n; i-- > down_to;) out.push_back("s" + std::to_string(i));
  return out;
}

std::vector<std::string> removed(const Problem& p, const Plan& plan) {
  std::vector<std::string> out;
  for (const PlanStep& s : plan.steps) out.push_back(p.part_names()[s.part]);
  return out;
}

TEST(LargeProblems, EverySolverFindsTheOnlyOrderOfA130PartStack) {
  for (ObjectiveKind kind : {ObjectiveKind::costa, ObjectiveKind::removals}) {
    const Problem p = stack_problem(130, kind);
    for (const SolverInfo& s : solver_registry()) {
      if (s.name == "mwp" || s.name == "pie") continue;  // selective: below, with a target
      SolveOptions options;
      options.budget.seconds = 60;
      SolveResult r = solve_and_validate(s.name, {}, p, options);
      ASSERT_TRUE(r.plan) << s.name << " " << objective_name(kind);
      EXPECT_EQ(removed(p, *r.plan), top_down(130)) << s.name;
      if (s.capabilities.proves_optimality) EXPECT_TRUE(r.stats.proven_optimal) << s.name;
    }
  }
}

TEST(LargeProblems, WavePropagationReachesATargetBelow100Parts) {
  // Target s30 of a 100-part stack: everything above it goes first, the parts below stay.
  const Problem p = stack_problem(100, ObjectiveKind::removals, {"s30"});
  for (const char* solver : {"mwp", "pie", "exact", "bnb"}) {
    SolveResult r = solve_and_validate(solver, {}, p, {});
    ASSERT_TRUE(r.plan) << solver;
    EXPECT_EQ(removed(p, *r.plan), top_down(100, 30)) << solver;
  }
}

TEST(LargeProblems, PlanJsonNamesPartsBeyondTheFirstWord) {
  const Problem p = stack_problem(70, ObjectiveKind::removals);
  SolveResult r = solve_and_validate("greedy", {}, p, {});
  nlohmann::json j = plan_json(p, r);
  ASSERT_EQ(j["plan"]["steps"].size(), 70u);
  EXPECT_EQ(j["plan"]["steps"][0]["part"], "s69");
  EXPECT_EQ(j["plan"]["steps"][0]["moving"], nlohmann::json({"s69"}));
}

// A thousand parts of random precedence: the heuristics plan it and the validator accepts their
// plans; the searches stop within their budgets with a bound, not an error.
TEST(LargeProblems, AThousandRandomPartsArePlannedOrStoppedWithinBudget) {
  datasets::RandomPrecedenceOptions ro;
  ro.parts = 1000;
  ro.density = 0.002;
  ro.seed = 3;
  ProblemOptions po;
  const Problem p = make_problem(datasets::random_precedence(ro), po);
  EXPECT_EQ(p.all().count(), 1000u);
  const std::map<std::string, std::map<std::string, std::string>> heuristics{{"greedy", {}}, {"beam", {{"width", "2"}}}};
  for (const auto& [solver, params] : heuristics) {
    SolveResult r = solve_and_validate(solver, params, p, {});
    ASSERT_TRUE(r.plan) << solver;
    EXPECT_EQ(r.plan->steps.size(), 1000u) << solver;
  }
  for (const char* solver : {"exact", "bnb"}) {
    SolveOptions options;
    options.budget.nodes = 500;
    SolveResult r = solve_and_validate(solver, {}, p, options);
    EXPECT_EQ(r.stats.stopped_by, StopReason::node_limit) << solver;
    ASSERT_TRUE(r.stats.lower_bound) << solver;
    EXPECT_GE(*r.stats.lower_bound, 0) << solver;
  }
}

// Past 4,096 parts the problem keeps its blockers as lists (planning/blocker_rows.h): a
// 5,000-part stack still has its only order, from greedy, beam and the validator, and its
// residue after every free part has gone is empty; with the top part fixed, everything stays.
TEST(LargeProblems, PastFourThousandPartsTheListedBlockersGiveTheOnlyOrder) {
  const size_t n = 5000;
  const Problem p = stack_problem(n, ObjectiveKind::removals);
  ASSERT_GT(n, BlockerRows::mask_parts);
  for (const char* solver : {"greedy", "beam"}) {
    SolveResult r = solve_and_validate(solver, {}, p, {});
    ASSERT_TRUE(r.plan) << solver;
    EXPECT_EQ(removed(p, *r.plan), top_down(n)) << solver;
  }
  EXPECT_TRUE(p.stuck_residue().empty());
  EXPECT_EQ(p.blockers_of(10, 0), Mask::single(11));
  EXPECT_EQ(p.blockers_of(10, 1), Mask::single(9) | Mask::single(11));
  const Problem held = stack_problem(n, ObjectiveKind::removals, {}, Mask::single(n - 1));
  EXPECT_EQ(held.stuck_residue(), Mask::first_n(n));
  EXPECT_FALSE(solve_and_validate("greedy", {}, held, {}).plan);
}

}  // namespace
}  // namespace apart
