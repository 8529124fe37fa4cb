// Giri 2019's genetic algorithm: the decoder's cuts and fitness by hand on small assemblies, and
// the solver against the exact oracle on random problems (valid plans, never better than the
// optimum), seeded and deterministic.
#include "datasets/random_precedence.h"
#include "planning/edge_cut_decoder.h"
#include "planning/plan_report.h"
#include "planning/precedence_problem.h"
#include "planning/solver.h"
#include "precedence/and_or.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <iostream>

namespace apart {
namespace {

// base (fixed) <- bottom <- top: a stack, each part leaves upwards once the one above is gone.
Problem stack_problem() {
  std::string file = test::write_file("stack.yaml", R"(precedence: 1
parts: [base, bottom, top]
fixed: [base]
directions: {up: [0, 0, 1], down: [0, 0, -1]}
removal:
  bottom: [{after: [top], along: [up]}, {after: [base, top], along: [down]}]
  top: [{after: [], along: [up]}, {after: [bottom], along: [down]}]
)");
  return make_problem(load_precedence(file), ProblemOptions{});
}

TEST(GiriDecoder, ContactGraphAndFitnessByHand) {
  Problem p = stack_problem();
  std::vector<ContactEdge> edges = contact_edges(p);
  // base-bottom (the base holds bottom from below), bottom-top.
  ASSERT_EQ(edges, (std::vector<ContactEdge>{{0, 1}, {1, 2}}));
  GiriWeights w;
  // Cut bottom-top first: top leaves {bottom, top} (it is free): legal. Then base-bottom:
  // bottom leaves. No illegal cut: fitness TC1 = 2 * 20.
  DecodedChromosome good = decode_chromosome(p, edges, {1, 0}, w);
  EXPECT_EQ(good.violations, 0u);
  EXPECT_EQ(good.fitness(), 40);
  EXPECT_EQ(operations_text(p, good), "top -> bottom");
  // Cut base-bottom first: {bottom, top} would leave the base together (legal as a
  // subassembly: nothing blocks them upwards); then bottom-top splits a two-part subassembly.
  DecodedChromosome split = decode_chromosome(p, edges, {0, 1}, w);
  EXPECT_EQ(split.violations, 0u);
  EXPECT_EQ(operations_text(p, split), "Sa{bottom,top} & base -> bottom,top");
  EXPECT_FALSE(main_assembly_steps(p, split));  // not without subassembly steps
  Problem with = p;
  with.allow_subassemblies(true);
  auto steps = main_assembly_steps(with, split);
  ASSERT_TRUE(steps);
  EXPECT_EQ(steps->size(), 1u);
  EXPECT_EQ(validate_plan(with, make_plan(with, *steps)), "");
}

TEST(GiriDecoder, IllegalCutCostsK1ByPosition) {
  // top is held by a lid that only leaves downwards through the base: the first cut may not free it.
  std::string file = test::write_file("held.yaml", R"(precedence: 1
parts: [base, part, lid]
fixed: [base]
directions: {up: [0, 0, 1]}
removal:
  part: [{after: [lid], along: [up]}]
  lid: [{after: [base], along: [up]}]
)");
  Problem p = make_problem(load_precedence(file), ProblemOptions{});
  std::vector<ContactEdge> edges = contact_edges(p);
  ASSERT_EQ(edges, (std::vector<ContactEdge>{{0, 2}, {1, 2}}));  // base-lid, part-lid
  // Cutting part-lid first isolates part, blocked by lid: illegal at s1 = 1, k1 = (2 - 1) * 2.
  DecodedChromosome d = decode_chromosome(p, edges, {1, 0}, GiriWeights{});
  EXPECT_EQ(d.violations, 2u);  // then lid cannot leave the base either
  EXPECT_EQ(d.tc2, -2.0);       // -(2-1)*2 - (2-2)*2
  EXPECT_EQ(d.fitness(), 38);
  EXPECT_FALSE(main_assembly_steps(p, d));
}

TEST(GeneticSolver, NeverBetterThanExactValidAndDeterministic) {
  size_t problems = 0, optimal = 0, found = 0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    datasets::RandomPrecedenceOptions ro;
    ro.parts = 5 + seed % 5;
    ro.seed = seed;
    ro.density = 0.15;
    ProblemOptions o;
    o.objective.kind = seed % 2 ? ObjectiveKind::removals : ObjectiveKind::costa;
    Problem p = make_problem(datasets::random_precedence(ro), o);
    ++problems;
    SolveResult exact = make_solver("exact", {})->solve(p, {});
    ASSERT_TRUE(exact.plan);
    SolveOptions so;
    so.seed = seed;
    SolveResult ga = make_solver("ga", {{"generations", "30"}})->solve(p, so);
    SolveResult again = make_solver("ga", {{"generations", "30"}})->solve(p, so);
    ASSERT_EQ(ga.plan.has_value(), again.plan.has_value());
    if (!ga.plan) continue;
    ++found;
    EXPECT_EQ(validate_plan(p, *ga.plan), "") << seed;
    EXPECT_GE(ga.plan->cost, exact.plan->cost - 1e-12) << seed;
    EXPECT_EQ(sequence_text(p, *again.plan), sequence_text(p, *ga.plan)) << seed;
    optimal += ga.plan->cost <= exact.plan->cost + 1e-12;
  }
  std::cout << "[ ga       ] " << problems << " random problems: found " << found << ", optimal " << optimal << "\n";
  EXPECT_GT(found, problems / 2);
}

// The repair: a cut that cannot be made yet waits. Here the contact graph is a path base - lid -
// part (lid lies on part, base touches lid from below), so every first cut either moves the
// subassembly {lid, part} or isolates part under lid: both wait, then are cut as given; the
// paper's reading finds no plan, the completed one takes lid, then part.
TEST(GiriDecoder, RepairDefersCutsAndCompletesThePlan) {
  std::string file = test::write_file("lid-repair.yaml", R"(precedence: 1
parts: [base, part, lid]
fixed: [base]
directions: {up: [0, 0, 1], down: [0, 0, -1]}
removal:
  part: [{after: [lid], along: [up, down]}]
  lid: [{after: [], along: [up]}, {after: [base], along: [down]}]
)");
  Problem p = make_problem(load_precedence(file), ProblemOptions{});
  std::vector<ContactEdge> edges = contact_edges(p);
  ASSERT_EQ(edges, (std::vector<ContactEdge>{{0, 2}, {1, 2}}));  // base-lid, part-lid
  std::vector<size_t> repaired;
  DecodedChromosome d = decode_chromosome(p, edges, {0, 1}, GiriWeights{}, &repaired);
  EXPECT_EQ(repaired, (std::vector<size_t>{0, 1}));
  EXPECT_FALSE(main_assembly_steps(p, d));
  auto steps = main_assembly_steps(p, d, true);
  ASSERT_TRUE(steps);
  Plan plan = make_plan(p, *steps);
  EXPECT_EQ(validate_plan(p, plan), "");
  EXPECT_EQ(sequence_text(p, plan), "lid, part");
}

// Issue 16's target: with the repair the GA plans >= 95 % of 20-part random problems (every one
// has a plan by construction); the paper's decoding hardly any. The gap to the optimum is in
// papers/giri2019/ga-vs-exact.md (random 20, random 30).
TEST(GeneticSolver, RepairFindsPlansOnTwentyPartProblems) {
  size_t problems = 0, found = 0, found_paper = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    datasets::RandomPrecedenceOptions ro;
    ro.parts = 20;
    ro.seed = seed;
    ro.density = 0.15;
    Problem p = make_problem(datasets::random_precedence(ro), ProblemOptions{});
    ++problems;
    SolveOptions so;
    so.seed = seed;
    SolveResult ga = make_solver("ga", {})->solve(p, so);
    SolveResult paper = make_solver("ga", {{"repair", "0"}})->solve(p, so);
    found_paper += paper.plan.has_value();
    if (!ga.plan) continue;
    ++found;
    EXPECT_EQ(validate_plan(p, *ga.plan), "") << seed;
  }
  std::cout << "[ ga       ] 20-part problems: repair found " << found << " of " << problems << ", the paper's decoding "
            << found_paper << "\n";
  EXPECT_GE(found * 100, problems * 95);
}

TEST(GeneticSolver, ParametersAreCheckedAndTheSeedMatters) {
  EXPECT_THROW(make_solver("ga", {{"pcross", "1.5"}}), std::invalid_argument);
  EXPECT_THROW(make_solver("ga", {{"population", "1"}}), std::invalid_argument);
  datasets::RandomPrecedenceOptions ro;
  ro.parts = 9;
  ro.density = 0.1;
  ProblemOptions o;
  Problem p = make_problem(datasets::random_precedence(ro), o);
  std::set<double> costs;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    SolveOptions so;
    so.seed = seed;
    SolveResult r = make_solver("ga", {{"generations", "3"}, {"population", "6"}})->solve(p, so);
    if (r.plan) costs.insert(r.plan->cost);
  }
  EXPECT_GT(costs.size(), 1u);  // different seeds explore differently
}

}  // namespace
}  // namespace apart
