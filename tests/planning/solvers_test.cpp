// Every solver against the exact oracle: hand-checked optima, random precedence problems and
// random geometry, infeasible assemblies, determinism, parameters and budgets.
#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"
#include "datasets/families.h"
#include "datasets/random_cells.h"
#include "datasets/random_precedence.h"
#include "planning/precedence_problem.h"
#include "model/assembly_io.h"
#include "pipeline/assembly_problem.h"
#include "planning/plan_report.h"
#include "planning/solver.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <sstream>

namespace apart {
namespace {

SolveResult solve(const std::string& solver, const Problem& problem, const std::map<std::string, std::string>& params = {}) {
  SolveResult r = make_solver(solver, params)->solve(problem, SolveOptions{});
  if (r.plan) {
    std::string invalid = validate_plan(problem, *r.plan);
    EXPECT_EQ(invalid, "") << solver;
  }
  return r;
}

// Three parts on a line at x = 1, 2, 3 m, nothing blocks; tools g, s, g; start at 0 with g.
Problem line_problem(double penalty) {
  auto table = std::make_shared<BlockingTable>(std::vector<std::string>{"p0", "p1", "p2"},
                                               std::vector<DirectionCell>{{0, {0, 0, 1}}}, false);
  Objective o;
  o.tool_change_penalty = penalty;
  o.start_tool = "g";
  return Problem(table, Scope::global, Mask(), Mask(), o, {"g", "s", "g"}, {{{1, 0, 0}, {2, 0, 0}, {3, 0, 0}}});
}

std::string order(const Problem& problem, const SolveResult& r) { return r.plan ? sequence_text(problem, *r.plan) : "none"; }

TEST(Solvers, HandCheckedOptimaOnALine) {
  // Penalty 0.5: p0 p1 p2 travels 3 with 2 changes = 4.0; p0 p2 p1 travels 4 with 1 change = 4.5.
  Problem cheap = line_problem(0.5);
  // Penalty 2: p0 p2 p1 = 4 + 2 = 6 beats p0 p1 p2 = 3 + 4 = 7.
  Problem dear = line_problem(2);
  for (const char* s : {"exact", "bnb"}) {
    SolveResult a = solve(s, cheap), b = solve(s, dear);
    EXPECT_EQ(order(cheap, a), "p0, p1, p2") << s;
    EXPECT_DOUBLE_EQ(a.plan->cost, 4.0) << s;
    EXPECT_EQ(order(dear, b), "p0, p2, p1") << s;
    EXPECT_DOUBLE_EQ(b.plan->cost, 6.0) << s;
    EXPECT_EQ(b.plan->tool_changes, 1u);
    EXPECT_TRUE(a.stats.proven_optimal && b.stats.proven_optimal);
  }
  // Greedy takes the nearest part each time: on points 1, -1.5, 3 (one tool) it goes 1, 3, -1.5
  // (1 + 2 + 4.5 = 7.5); the optimum goes -1.5, 1, 3 (1.5 + 2.5 + 2 = 6).
  auto table = std::make_shared<BlockingTable>(std::vector<std::string>{"p0", "p1", "p2"},
                                               std::vector<DirectionCell>{{0, {0, 0, 1}}}, false);
  Objective o;
  o.start_tool = "g";
  Problem spread(table, Scope::global, Mask(), Mask(), o, {"g", "g", "g"}, {{{1, 0, 0}, {-1.5, 0, 0}, {3, 0, 0}}});
  EXPECT_EQ(order(spread, solve("greedy", spread)), "p0, p2, p1");
  EXPECT_DOUBLE_EQ(solve("greedy", spread).plan->cost, 7.5);
  EXPECT_EQ(order(spread, solve("exact", spread)), "p1, p0, p2");
  EXPECT_DOUBLE_EQ(solve("exact", spread).plan->cost, 6.0);
  EXPECT_DOUBLE_EQ(solve("bnb", spread).plan->cost, 6.0);
}

TEST(Solvers, InterlockedAssemblyHasNoPlanAndSaysWhich) {
  Assembly a = load_assembly(test::dataset("interlocked-three/assembly.yaml"));
  auto table = std::make_shared<const BlockingTable>(build_cone_table(a, {}));
  Problem problem = make_problem(a, table, {});
  for (const SolverInfo& s : solver_registry()) {
    SolveResult r = solve(s.name, problem);
    EXPECT_FALSE(r.plan) << s.name;
  }
  EXPECT_TRUE(solve("exact", problem).stats.proven_optimal);
  EXPECT_EQ(problem.never_removable(), problem.all());
}

// A random precedence problem: each part blocked in each cell by a random subset of the others.
Problem random_problem(std::mt19937& rng, ObjectiveKind kind) { return test::random_planning_problem(rng, kind); }

struct Tally {
  size_t problems = 0, feasible = 0, disagreements = 0;
};

void check_against_exact(const Problem& problem, Tally& tally, const std::string& what) {
  SolveResult oracle = solve("exact", problem);
  ASSERT_TRUE(oracle.stats.proven_optimal);
  ++tally.problems;
  tally.feasible += oracle.plan.has_value();
  const std::vector<std::map<std::string, std::string>> bnb_variants = {
      {}, {{"cache", "0"}}, {{"tool_bound", "1"}, {"travel_bound", "1"}, {"count_bound", "1"}}, {{"dominance", "1"}},
      {{"tool_bound", "1"}, {"travel_bound", "1"}, {"count_bound", "1"}, {"dominance", "1"}}};
  for (const auto& params : bnb_variants) {
    SolveResult r = solve("bnb", problem, params);
    bool agree = r.plan.has_value() == oracle.plan.has_value() &&
                 (!r.plan || std::abs(r.plan->cost - oracle.plan->cost) <= 1e-9 * std::max(1.0, oracle.plan->cost));
    if (!agree) {
      ++tally.disagreements;
      ADD_FAILURE() << what << ": bnb " << Params(find_solver("bnb").params, params, "bnb").describe() << " gives "
                    << (r.plan ? std::to_string(r.plan->cost) : "none") << ", exact "
                    << (oracle.plan ? std::to_string(oracle.plan->cost) : "none");
    }
    EXPECT_TRUE(r.stats.proven_optimal);
  }
  // Removing parts never blocks others, so greedy and beam never get stuck: they find a plan
  // exactly when one exists, and never a cheaper one than the optimum.
  for (const char* baseline : {"greedy", "beam"}) {
    SolveResult r = solve(baseline, problem);
    EXPECT_EQ(r.plan.has_value(), oracle.plan.has_value()) << what << " " << baseline;
    if (r.plan && oracle.plan) {
      EXPECT_GE(r.plan->cost, oracle.plan->cost - 1e-9) << what << " " << baseline;
    }
  }
}

TEST(Solvers, BranchAndBoundEqualsExactOnRandomPrecedence) {
  std::mt19937 rng(2018);
  Tally tally;
  const ObjectiveKind kinds[] = {ObjectiveKind::costa, ObjectiveKind::removals, ObjectiveKind::tool_changes,
                                 ObjectiveKind::direction_changes};
  for (int i = 0; i < 320; ++i) {
    Problem p = random_problem(rng, kinds[i % 4]);
    check_against_exact(p, tally, "random problem " + std::to_string(i));
  }
  std::cout << "[ solvers  ] random precedence: " << tally.problems << " problems (" << tally.feasible
            << " feasible), " << tally.disagreements << " disagreements\n";
  EXPECT_EQ(tally.disagreements, 0u);
  EXPECT_GT(tally.feasible, 100u);
  EXPECT_LT(tally.feasible, tally.problems);  // some infeasible ones were tried too
}

// Two parts that block each other along the only free direction can leave only together.
TEST(Solvers, SubassemblyStepsWhereSinglePartsAreStuck) {
  auto table = std::make_shared<BlockingTable>(std::vector<std::string>{"a", "b", "base"},
                                               std::vector<DirectionCell>{{0, {0, 0, 1}}, {0, {1, 0, 0}}}, false);
  for (Scope s : {Scope::global, Scope::local}) {
    table->add_blocker(0, 0, s, 1), table->add_blocker(1, 0, s, 0);  // along z: a and b hit each other
    table->add_blocker(0, 1, s, 2), table->add_blocker(1, 1, s, 2);  // along x: the base holds both
  }
  Objective o;
  o.start_tool = "g";
  Problem single(table, Scope::global, part_bit(2), Mask(), o, {"g", "g", "g"}, {{{0, 0, 1}, {0, 0, 2}, {0, 0, 0}}});
  EXPECT_FALSE(solve("exact", single).plan);
  Problem pairs = single;
  pairs.allow_subassemblies(true);
  for (const char* s : {"exact", "bnb", "greedy", "beam"}) {
    SolveResult r = solve(s, pairs);
    ASSERT_TRUE(r.plan) << s;
    ASSERT_EQ(r.plan->steps.size(), 1u);
    EXPECT_EQ(pairs.step_name(r.plan->steps[0].choice()), "{a, b}");
    EXPECT_DOUBLE_EQ(r.plan->cost, 1.5);  // travel to the mean point (0, 0, 1.5), no tool change
  }
  // A subassembly step is refused where none is allowed.
  Plan p = make_plan(pairs, {{0, 0, Mask::from_word(0b011)}});
  EXPECT_EQ(validate_plan(pairs, p), "");
  EXPECT_NE(validate_plan(single, p), "");
}

TEST(Solvers, BranchAndBoundEqualsExactWithSubassemblySteps) {
  std::mt19937 rng(31);
  Tally tally;
  for (int i = 0; i < 120; ++i) {
    Problem p = random_problem(rng, i % 2 ? ObjectiveKind::costa : ObjectiveKind::removals);
    p.allow_subassemblies(true);
    check_against_exact(p, tally, "random problem with subassemblies " + std::to_string(i));
  }
  std::cout << "[ solvers  ] with subassembly steps: " << tally.problems << " problems (" << tally.feasible << " feasible), "
            << tally.disagreements << " disagreements\n";
  EXPECT_EQ(tally.disagreements, 0u);
}

// A subassembly step is a minimal set: {a, b} hold each other along z and leave together, c is
// free alone; {a, b, c} leaves along z too but is {a, b}'s step and then c's.
TEST(Solvers, SubassemblyStepsAreMinimalSetsOnly) {
  auto table = std::make_shared<BlockingTable>(std::vector<std::string>{"a", "b", "c", "base"},
                                               std::vector<DirectionCell>{{0, {0, 0, 1}}, {0, {1, 0, 0}}}, false);
  for (Scope s : {Scope::global, Scope::local}) {
    table->add_blocker(0, 0, s, 1), table->add_blocker(1, 0, s, 0);                               // along z: a and b
    for (size_t p : {0, 1, 2}) table->add_blocker(p, 1, s, 3);                                   // along x: the base
  }
  Objective o;
  o.kind = ObjectiveKind::removals;
  Problem p(table, Scope::global, part_bit(3), Mask(), o, {"", "", "", ""}, {{{0, 0, 1}, {0, 0, 2}, {0, 0, 3}, {0, 0, 0}}});
  p.allow_subassemblies(true);
  const Mask abc = Mask::from_word(0b0111), ab = Mask::from_word(0b0011), all = p.all();
  EXPECT_TRUE(p.set_free_in(abc, 0, all));
  EXPECT_FALSE(p.is_subassembly_choice(abc, all));
  EXPECT_TRUE(p.is_subassembly_choice(ab, all));
  EXPECT_NE(validate_plan(p, make_plan(p, {{0, 0, abc}})).find("not a minimal subassembly"), std::string::npos);
  EXPECT_EQ(validate_plan(p, make_plan(p, {{0, 0, ab}, {2, 0}})), "");
  auto split = p.split_into_choices(abc, 0, all);
  ASSERT_TRUE(split);
  ASSERT_EQ(split->size(), 2u);
  EXPECT_EQ(p.step_name((*split)[0]), "{a, b}");
  EXPECT_EQ(p.step_name((*split)[1]), "c");
  EXPECT_EQ(validate_plan(p, make_plan(p, *split)), "");
  EXPECT_DOUBLE_EQ(solve("exact", p).plan->cost, 2.0);
  // With no base, what is left may not leave as a whole: that separates nothing.
  Problem loose(table, Scope::global, Mask(), Mask(), o, {"", "", "", ""}, {{{0, 0, 1}, {0, 0, 2}, {0, 0, 3}, {0, 0, 0}}});
  loose.allow_subassemblies(true);
  const Mask abd = Mask::from_word(0b1011);
  EXPECT_NE(validate_plan(loose, make_plan(loose, {{2, 0}, {0, 0, abd}})), "");
}

// Every solver that takes subassembly steps plans valid ones (minimal sets only) and never below
// the optimum the exact solver proves over them; a plan of larger sets would be cheaper in steps.
TEST(Solvers, EverySolverNoBetterThanExactWithSubassemblySteps) {
  std::mt19937 rng(4242);
  size_t problems = 0, with_sets = 0;
  std::map<std::string, size_t> subassembly_steps;
  for (int i = 0; i < 150; ++i) {
    Problem p = random_problem(rng, i % 3 == 0 ? ObjectiveKind::costa : i % 3 == 1 ? ObjectiveKind::removals
                                                                                    : ObjectiveKind::direction_changes);
    p.allow_subassemblies(true);
    const SolveResult oracle = solve_and_validate("exact", {}, p, {});
    ASSERT_TRUE(oracle.stats.proven_optimal);
    ++problems;
    if (!oracle.plan) continue;
    with_sets += std::any_of(oracle.plan->steps.begin(), oracle.plan->steps.end(), [](const PlanStep& s) { return !s.moving.empty(); });
    for (const SolverInfo& s : solver_registry()) {
      if (!s.capabilities.subassemblies) {
        EXPECT_THROW(solve_and_validate(s.name, {}, p, {}), std::invalid_argument) << s.name;
        continue;
      }
      SolveOptions seeded;
      seeded.seed = static_cast<unsigned>(i);
      SolveResult r;
      ASSERT_NO_THROW(r = solve_and_validate(s.name, s.name == "ga" ? std::map<std::string, std::string>{{"generations", "20"}}
                                                                    : std::map<std::string, std::string>{},
                                             p, seeded))
          << s.name << " on problem " << i;
      if (!r.plan) continue;
      for (const PlanStep& step : r.plan->steps) subassembly_steps[s.name] += !step.moving.empty();
      EXPECT_GE(r.plan->cost, oracle.plan->cost - 1e-9 * std::max(1.0, oracle.plan->cost)) << s.name << " on problem " << i;
      if (r.stats.proven_optimal) {
        EXPECT_NEAR(r.plan->cost, oracle.plan->cost, 1e-9 * std::max(1.0, oracle.plan->cost)) << s.name << " on problem " << i;
      }
    }
  }
  std::cout << "[ solvers  ] subassembly steps allowed: " << problems << " problems, " << with_sets
            << " with a set in the optimum; sets taken:";
  for (const auto& [name, n] : subassembly_steps) std::cout << " " << name << " " << n;
  std::cout << "\n";
  EXPECT_GT(with_sets, 10u);
  EXPECT_GT(subassembly_steps["ga"], 0u);  // the GA's cuts move sets, split into minimal steps
}

TEST(Solvers, BranchAndBoundEqualsExactOnRandomGeometry) {
  std::mt19937 rng(5);
  Tally tally;
  for (int i = 0; i < 24; ++i) {
    Assembly a = datasets::random_assembly(rng, {6, 5, i % 2 == 0, false});
    auto table = std::make_shared<const BlockingTable>(build_mesh_table(a, cube_directions(3)));
    ProblemOptions options;
    options.objective.kind = i % 3 == 0 ? ObjectiveKind::direction_changes : ObjectiveKind::costa;
    for (size_t p = 0; p < a.parts.size(); ++p) a.parts[p].tool = p % 2 ? "screwdriver" : "gripper";
    check_against_exact(make_problem(a, table, options), tally, "random assembly " + std::to_string(i));
  }
  std::cout << "[ solvers  ] random geometry: " << tally.problems << " assemblies (" << tally.feasible
            << " feasible), " << tally.disagreements << " disagreements\n";
  EXPECT_EQ(tally.disagreements, 0u);
}

TEST(Solvers, ShippedDatasetsBranchAndBoundEqualsExact) {
  Tally tally;
  for (const char* name : {"box-stack", "peg-blind-hole", "peg-through-hole", "screw-two-plates", "l-in-slot",
                           "interlocked-three", "2d-peg-in-slot", "2d-interlocked"}) {
    Assembly a = load_assembly(test::dataset(std::string(name) + "/assembly.yaml"));
    auto table = std::make_shared<const BlockingTable>(build_cone_table(a, {}));
    check_against_exact(make_problem(a, table, {}), tally, name);
  }
  EXPECT_EQ(tally.disagreements, 0u);
}

TEST(Solvers, SameSeedSameResult) {
  std::mt19937 rng(99);
  for (int i = 0; i < 10; ++i) {
    Problem p = random_problem(rng, ObjectiveKind::costa);
    for (const SolverInfo& s : solver_registry()) {
      SolveResult a = solve(s.name, p), b = solve(s.name, p);
      EXPECT_EQ(plan_json(p, a)["plan"], plan_json(p, b)["plan"]) << s.name;
      EXPECT_EQ(a.stats.nodes_expanded, b.stats.nodes_expanded) << s.name;
    }
  }
}

TEST(Solvers, BoundsAndDominanceExpandFewerNodes) {
  std::mt19937 rng(7);
  size_t plain = 0, improved = 0;
  for (int i = 0; i < 40; ++i) {
    Problem p = random_problem(rng, ObjectiveKind::costa);
    plain += solve("bnb", p).stats.nodes_expanded;
    improved += solve("bnb", p, {{"tool_bound", "1"}, {"travel_bound", "1"}, {"dominance", "1"}}).stats.nodes_expanded;
  }
  EXPECT_LT(improved, plain);
}

TEST(Solvers, UnknownNamesAndBadParametersAreErrorsListingTheValidOnes) {
  try {
    make_solver("simulated-annealing", {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("valid: beam, bnb, exact, ga, greedy, mwp, pie"), std::string::npos) << e.what();
  }
  try {
    make_solver("bnb", {{"depth", "3"}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cache"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_solver("beam", {{"width", "0"}}), std::invalid_argument);
  EXPECT_THROW(make_solver("beam", {{"width", "2.5"}}), std::invalid_argument);
  EXPECT_THROW(make_solver("bnb", {{"cache", "maybe"}}), std::invalid_argument);
}

TEST(Solvers, NodeBudgetReturnsTheBestSoFarNotProven) {
  std::mt19937 rng(11);
  Problem p = random_problem(rng, ObjectiveKind::costa);
  while (!solve("exact", p).plan || solve("bnb", p).stats.nodes_expanded < 20) p = random_problem(rng, ObjectiveKind::costa);
  SolveOptions options;
  options.budget.nodes = 10;
  SolveResult r = make_solver("bnb", {})->solve(p, options);
  EXPECT_FALSE(r.stats.proven_optimal);
  EXPECT_EQ(r.stats.stopped_by, StopReason::node_limit);
  if (r.plan) {
    EXPECT_EQ(validate_plan(p, *r.plan), "");
  }
}

TEST(Solvers, SearchTreeIsDrawnWithSolutionsAndPrunedBranches) {
  Problem p = line_problem(2);
  std::ostringstream dot;
  SolveOptions options;
  options.search_tree = &dot;
  make_solver("bnb", {})->solve(p, options);
  EXPECT_NE(dot.str().find("digraph search_tree"), std::string::npos);
  EXPECT_NE(dot.str().find("darkgreen"), std::string::npos);
  EXPECT_NE(dot.str().find("red"), std::string::npos);
}

TEST(Validator, RejectsBlockedStepsWrongCostsAndUnfinishedPlans) {
  auto table = std::make_shared<BlockingTable>(std::vector<std::string>{"a", "b"}, std::vector<DirectionCell>{{0, {0, 0, 1}}}, false);
  table->add_blocker(0, 0, Scope::global, 1);  // a is blocked by b
  Objective o;
  Problem p(table, Scope::global, Mask(), Mask(), o, {"g", "g"}, {{{0, 0, 0}, {0, 0, 0}}});
  EXPECT_NE(validate_plan(p, make_plan(p, {{0, 0}, {1, 0}})).find("blocked"), std::string::npos);
  EXPECT_EQ(validate_plan(p, make_plan(p, {{1, 0}, {0, 0}})), "");
  EXPECT_NE(validate_plan(p, make_plan(p, {{1, 0}})).find("targets left"), std::string::npos);
  Plan wrong = make_plan(p, {{1, 0}, {0, 0}});
  wrong.steps[0].cost += 1;
  EXPECT_NE(validate_plan(p, wrong).find("cost"), std::string::npos);
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

// Capabilities are declared, and what a solver cannot do is refused, not ignored.
TEST(SolverCapabilities, RefuseWhatASolverCannotDo) {
  std::ostringstream sink;
  for (const SolverInfo& s : solver_registry()) {
    SolveOptions tree;
    tree.search_tree = &sink;
    SolveOptions trace;
    trace.trace = &sink;
    if (s.capabilities.search_tree) EXPECT_NO_THROW(check_solve_options(s, tree)) << s.name;
    else EXPECT_THROW(check_solve_options(s, tree), std::invalid_argument) << s.name;
    if (s.capabilities.trace) EXPECT_NO_THROW(check_solve_options(s, trace)) << s.name;
    else EXPECT_THROW(check_solve_options(s, trace), std::invalid_argument) << s.name;
  }
  EXPECT_TRUE(find_solver("exact").capabilities.proves_optimality);
  EXPECT_TRUE(find_solver("bnb").capabilities.search_tree);
  EXPECT_FALSE(find_solver("mwp").capabilities.minimises_objective(ObjectiveKind::costa));
  EXPECT_TRUE(find_solver("mwp").capabilities.minimises_objective(ObjectiveKind::removals));
  EXPECT_TRUE(find_solver("ga").capabilities.seeded);
}

// The exact solver's memory guard is a stop reason, not an error.
TEST(ExactSolver, StateGuardStopsWithAReasonNotAnError) {
  Assembly a = datasets::cube_grid(2);
  auto table = std::make_shared<const BlockingTable>(build_cone_table(a, axis_directions(3)));
  Problem problem = make_problem(a, table, ProblemOptions{});
  // Both searches: the plain layers and best-first with bounds (no incumbent, which proves this
  // one at once).
  for (const char* bounds : {"0", "1"}) {
    SolveResult r;
    EXPECT_NO_THROW(r = solve_and_validate("exact", {{"max_states", "3"}, {"bounds", bounds}, {"incumbent", "0"}}, problem, {}));
    EXPECT_EQ(r.stats.stopped_by, StopReason::state_guard) << bounds;
    EXPECT_FALSE(r.stats.proven_optimal);
    EXPECT_STREQ(stop_reason_name(r.stats.stopped_by), "states");
  }
}

// Memory-bounded: a guard stop returns the best plan so far (at least the first best one) with a
// lower bound below it, never an error; the gap closes when the guard allows the search to end.
TEST(ExactSolver, StateGuardReturnsTheBestPlanSoFarAndItsGap) {
  datasets::RandomPrecedenceOptions ro;
  ro.parts = 24;
  ro.seed = 5;
  const Problem p = make_problem(datasets::random_precedence(ro), ProblemOptions{});
  SolveResult guarded = solve_and_validate("exact", {{"max_states", "50"}}, p, {});
  ASSERT_EQ(guarded.stats.stopped_by, StopReason::state_guard);
  ASSERT_TRUE(guarded.plan);
  ASSERT_TRUE(guarded.stats.lower_bound);
  SolveResult full = solve_and_validate("exact", {}, p, {});
  ASSERT_TRUE(full.stats.proven_optimal);
  EXPECT_LE(*guarded.stats.lower_bound, full.plan->cost * (1 + 1e-9));
  EXPECT_GE(guarded.plan->cost, full.plan->cost * (1 - 1e-9));
  EXPECT_GT(*guarded.stats.lower_bound, 0);
}

// The bounds and the first best plan only drop states that cannot lead to a cheaper plan: on
// random problems of every objective, best-first with both gives the plain layers' optimum, and
// either alone does too.
TEST(ExactSolver, BoundsAndIncumbentKeepThePlainOptimum) {
  std::mt19937 rng(91);
  const ObjectiveKind kinds[] = {ObjectiveKind::costa, ObjectiveKind::removals, ObjectiveKind::tool_changes,
                                 ObjectiveKind::direction_changes};
  size_t compared = 0, fewer = 0;
  for (int i = 0; i < 160; ++i) {
    Problem p = random_problem(rng, kinds[i % 4]);
    SolveResult plain = solve("exact", p, {{"bounds", "0"}, {"incumbent", "0"}});
    for (const auto& params : std::vector<std::map<std::string, std::string>>{
             {}, {{"incumbent", "0"}}, {{"bounds", "0"}}, {{"guide_width", "0"}}, {{"incumbent", "0"}, {"guide_width", "8"}, {"guide_after", "0"}}}) {
      SolveResult r = solve("exact", p, params);
      ASSERT_EQ(r.plan.has_value(), plain.plan.has_value()) << i;
      EXPECT_TRUE(r.stats.proven_optimal) << i;
      if (!plain.plan) continue;
      EXPECT_NEAR(r.plan->cost, plain.plan->cost, 1e-9 * std::max(1.0, plain.plan->cost)) << i << " " << params.size();
      ++compared;
      fewer += r.stats.nodes_expanded < plain.stats.nodes_expanded;
    }
  }
  EXPECT_GT(compared, 500u);
  EXPECT_GT(fewer, compared / 2);  // the bounds do work
}

// The guiding beam's line only keeps states out of memory: the search takes the same states in
// the same order and ends at the same plan, step for step, as without it (exact_solver.cpp,
// guided_limit), and stores no more states. Without the first best plan (greedy's and the
// unguided beam's, which on problems this small is often the optimum already), so that the line
// is what keeps states out.
TEST(ExactSolver, TheGuidingBeamsLineChangesNeitherThePlanNorTheStatesTaken) {
  std::mt19937 rng(1031);
  const ObjectiveKind kinds[] = {ObjectiveKind::costa, ObjectiveKind::removals, ObjectiveKind::tool_changes,
                                 ObjectiveKind::direction_changes};
  size_t compared = 0, fewer_states = 0;
  for (int i = 0; i < 200; ++i) {
    Problem p = random_problem(rng, kinds[i % 4]);
    const SolveResult without = solve("exact", p, {{"guide_width", "0"}, {"incumbent", "0"}});
    // The beam from the start, or on its own thread from 10 states and taken at 20 (the same
    // figures on a second run: the search takes it at a fixed count of states).
    const SolveResult with = solve("exact", p, {{"guide_width", "64"}, {"guide_after", i % 2 ? "0" : "10"}, {"incumbent", "0"}});
    const SolveResult again = solve("exact", p, {{"guide_width", "64"}, {"guide_after", i % 2 ? "0" : "10"}, {"incumbent", "0"}});
    EXPECT_EQ(with.stats.counters, again.stats.counters) << i;
    EXPECT_EQ(with.stats.branches_pruned, again.stats.branches_pruned) << i;
    ASSERT_EQ(with.plan.has_value(), without.plan.has_value()) << i;
    if (!without.plan) continue;
    EXPECT_TRUE(with.stats.proven_optimal) << i;
    ASSERT_EQ(with.plan->steps.size(), without.plan->steps.size()) << i;
    for (size_t k = 0; k < with.plan->steps.size(); ++k) {
      EXPECT_EQ(with.plan->steps[k].part, without.plan->steps[k].part) << i << " step " << k;
      EXPECT_EQ(with.plan->steps[k].moving, without.plan->steps[k].moving) << i << " step " << k;
      EXPECT_EQ(with.plan->steps[k].cell, without.plan->steps[k].cell) << i << " step " << k;
    }
    EXPECT_EQ(with.stats.nodes_expanded, without.stats.nodes_expanded) << i;
    if (with.stats.counters.count("states") && without.stats.counters.count("states")) {
      EXPECT_LE(with.stats.counters.at("states"), without.stats.counters.at("states")) << i;
      fewer_states += with.stats.counters.at("states") < without.stats.counters.at("states");
    }
    ++compared;
  }
  EXPECT_GT(compared, 120u);
  EXPECT_GT(fewer_states, compared / 4);  // the line does keep states out
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

// A budget or guard stop proves a lower bound: never above the true optimum (the unbudgeted
// exact solver's), never above the plan returned, and the optimum itself when the search ends.
// Costs are doubles summed in different orders, hence the relative slack of 1e-9 (in the cost,
// not in geometry).
TEST(Solvers, StoppedSearchesProveLowerBoundsNoGreaterThanTheOptimum) {
  std::mt19937 rng(77);
  const ObjectiveKind kinds[] = {ObjectiveKind::costa, ObjectiveKind::removals, ObjectiveKind::tool_changes};
  size_t stopped = 0, positive = 0;
  for (int i = 0; i < 120; ++i) {
    Problem p = random_problem(rng, kinds[i % 3]);
    SolveResult exact = solve("exact", p);
    if (!exact.plan) continue;
    const double optimum = exact.plan->cost;
    for (const auto& [solver, params] : std::vector<std::pair<std::string, std::map<std::string, std::string>>>{
             {"exact", {}}, {"bnb", {}}, {"bnb", {{"tool_bound", "1"}, {"travel_bound", "1"}, {"count_bound", "1"}}}}) {
      for (size_t nodes : {1, 2, 5, 17, 60}) {
        SolveOptions options;
        options.budget.nodes = nodes;
        SolveResult r = solve_and_validate(solver, params, p, options);
        const std::string what = solver + " " + std::to_string(params.size()) + " nodes " + std::to_string(nodes) + " problem " + std::to_string(i);
        ASSERT_TRUE(r.stats.lower_bound.has_value()) << what;
        EXPECT_LE(*r.stats.lower_bound, optimum * (1 + 1e-9) + 1e-12) << what;
        if (r.plan) EXPECT_LE(*r.stats.lower_bound, r.plan->cost * (1 + 1e-9) + 1e-12) << what;
        if (r.stats.proven_optimal) EXPECT_EQ(*r.stats.lower_bound, r.plan->cost) << what;
        else ++stopped, positive += *r.stats.lower_bound > 0;
      }
    }
  }
  EXPECT_GT(stopped, 300u);
  EXPECT_GT(positive, stopped / 2);  // the bounds say something, not only 0
}

TEST(ExactSolver, StateGuardStopProvesALowerBound) {
  Assembly a = datasets::cube_grid(3);
  auto table = std::make_shared<const BlockingTable>(build_cone_table(a, axis_directions(3)));
  ProblemOptions o;
  o.objective.kind = ObjectiveKind::removals;
  o.targets = {a.parts[13].name};  // the centre cube: plans differ in length, the layers run
  Problem problem = make_problem(a, table, o);
  // Removals: a plan not met by the time layer d is being expanded has at least d steps.
  // (Without the interchangeable-parts reduction and the guiding beam's line, either of which fits
  // this search into 80 states.)
  SolveResult r = solve_and_validate("exact", {{"max_states", "80"}, {"symmetry", "0"}, {"guide_width", "0"}}, problem, {});
  ASSERT_EQ(r.stats.stopped_by, StopReason::state_guard);
  ASSERT_TRUE(r.stats.lower_bound);
  EXPECT_GE(*r.stats.lower_bound, 1.0);  // the first layers (1 + 8 corner cubes) fit in 80 states
  SolveResult full = solve("exact", problem);
  ASSERT_TRUE(full.plan);
  EXPECT_LE(*r.stats.lower_bound, full.plan->cost);
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

// Removals of every part, one per step: all complete plans are equally long, so the first one is
// optimal. The exact solver stops there instead of building 2^27 layers of subsets (which ran into
// its 20,000,000-state guard on 26- to 50-part CAD), and bnb's count bound proves it just as fast.
TEST(ExactSolver, EqualCostPlansAreProvenAtTheFirstPlan) {
  Assembly a = datasets::cube_grid(3);
  auto table = std::make_shared<const BlockingTable>(build_cone_table(a, axis_directions(3)));
  ProblemOptions o;
  o.objective.kind = ObjectiveKind::removals;
  Problem problem = make_problem(a, table, o);
  SolveResult exact = solve_and_validate("exact", {}, problem, {});
  ASSERT_TRUE(exact.plan);
  EXPECT_TRUE(exact.stats.proven_optimal);
  EXPECT_EQ(exact.plan->cost, static_cast<double>(problem.targets().count()));
  EXPECT_LE(exact.stats.nodes_expanded, problem.part_count());
  SolveResult bnb = solve_and_validate("bnb", {}, problem, {});
  EXPECT_TRUE(bnb.stats.proven_optimal);
  EXPECT_EQ(bnb.plan->cost, exact.plan->cost);
  EXPECT_LE(bnb.stats.nodes_expanded, 2 * problem.part_count());
  // Selective, the lengths differ: the layers run (and agree with bnb, as everywhere else).
  ProblemOptions selective = o;
  selective.targets = {a.parts[13].name};  // the centre cube
  Problem centre = make_problem(a, table, selective);
  SolveResult layered = solve_and_validate("exact", {}, centre, {});
  EXPECT_EQ(layered.stats.counters.count("every_plan_costs_the_same"), 0u);
  EXPECT_EQ(layered.plan->cost, solve_and_validate("bnb", {}, centre, {}).plan->cost);
}

}  // namespace
}  // namespace apart
