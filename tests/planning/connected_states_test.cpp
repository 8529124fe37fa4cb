// Connected states (issue 14, item 4): no step leaves parts floating. The box stack, whose
// geometry lets the bottom box slide out from under the others, comes apart top down; every
// solver that can keep the constraint does (its plans re-checked), the others refuse; exact and
// bnb reach the optimum of a brute force over every removal order on random problems, whose
// connectivity the test decides with its own union-find; a clearance does not take the
// contacts away (they are recorded before it).
#include "blocking/mesh_table.h"
#include "model/assembly_io.h"
#include "pipeline/pipeline.h"
#include "pipeline/assembly_problem.h"
#include "pipeline/bench_plans.h"
#include "pipeline/input_defaults.h"
#include "planning/floating_why_not.h"
#include "planning/solver.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace apart {
namespace {

std::vector<std::string> order_of(const Problem& p, const Plan& plan) {
  std::vector<std::string> out;
  for (const PlanStep& s : plan.steps) out.push_back(p.step_name(s.choice()));
  return out;
}

Problem box_stack(bool connected) {
  Assembly a = load_assembly(test::dataset("box-stack/assembly.yaml"));
  auto table = std::make_shared<const BlockingTable>(build_mesh_table(a, axis_directions(3)));
  ProblemOptions o;
  o.connected = connected;
  return make_problem(a, table, o);
}

TEST(ConnectedStates, TheBoxStackComesApartTopDown) {
  // Free of the constraint, the bottom box slides out sideways first and leaves two in the air.
  const SolveResult free = solve_and_validate("exact", {}, box_stack(false), {});
  ASSERT_TRUE(free.plan);
  EXPECT_EQ(order_of(box_stack(false), *free.plan).front(), "bottom");
  const Problem p = box_stack(true);
  for (const char* solver : {"exact", "bnb", "greedy", "beam"}) {
    const SolveResult r = solve_and_validate(solver, {}, p, {});
    ASSERT_TRUE(r.plan) << solver;
    EXPECT_EQ(order_of(p, *r.plan), (std::vector<std::string>{"top", "middle", "bottom"})) << solver;
  }
  // A plan that leaves parts floating is refused by the validator.
  EXPECT_NE(validate_plan(p, *free.plan).find("leaves parts floating"), std::string::npos);
  for (const char* solver : {"mwp", "pie", "ga"})
    EXPECT_THROW(solve_and_validate(solver, {}, p, {}), std::invalid_argument) << solver;
}

TEST(ConnectedStates, AClearanceKeepsTheContactsItTakesAway) {
  PipelineOptions o;
  o.input.path = test::dataset("box-stack/assembly.yaml");
  o.input.clearance = Rational(1, 10);
  o.table.directions = DirectionSet::axes;
  o.problem.connected = true;
  LoadedProblem loaded = load_problem(o);
  ASSERT_TRUE(loaded.problem && loaded.assembly);
  EXPECT_EQ(loaded.assembly->touching_before_clearance.size(), 3u);  // base-bottom, bottom-middle, middle-top
  const SolveResult r = solve_and_validate("exact", {}, *loaded.problem, {});
  ASSERT_TRUE(r.plan);
  EXPECT_EQ(order_of(*loaded.problem, *r.plan), (std::vector<std::string>{"top", "middle", "bottom"}));
  o.problem.connected = false;  // not asked for: not computed
  EXPECT_TRUE(load_problem(o).assembly->touching_before_clearance.empty());
}

// Random problems of typed parts (blocking, tools, points and contacts by a rule of the types, so
// that copies are interchangeable), one in three with one contact dropped.
Problem random_connected_problem(std::mt19937& rng, ObjectiveKind kind) {
  std::uniform_int_distribution<int> coin(0, 99);
  const size_t n = static_cast<size_t>(coin(rng) % 4 + 3), types = static_cast<size_t>(coin(rng) % 3 + 2), cells = static_cast<size_t>(coin(rng) % 3 + 1);
  std::vector<size_t> type(n);
  for (size_t p = 0; p < n; ++p) type[p] = p < types ? p : static_cast<size_t>(coin(rng)) % types;
  std::vector<std::string> names;
  for (size_t p = 0; p < n; ++p) names.push_back("p" + std::to_string(p));
  std::vector<DirectionCell> cell_list;
  for (size_t c = 0; c < cells; ++c) cell_list.push_back({0, Vec3{static_cast<int>(c) + 1, 1, 0}});
  auto table = std::make_shared<BlockingTable>(names, cell_list, false);
  std::vector<std::vector<std::vector<int>>> rule(types, std::vector<std::vector<int>>(types, std::vector<int>(cells)));
  std::vector<std::vector<int>> touch(types, std::vector<int>(types));
  for (size_t a = 0; a < types; ++a)
    for (size_t b = 0; b < types; ++b) {
      for (size_t c = 0; c < cells; ++c) rule[a][b][c] = coin(rng) < 25;
      touch[a][b] = touch[b][a] = coin(rng) < 55;
    }
  for (size_t c = 0; c < cells; ++c)
    for (size_t p = 0; p < n; ++p)
      for (size_t b = 0; b < n; ++b)
        if (b != p && rule[type[b]][type[p]][c]) table->add_blocker(p, c, Scope::global, b);
  std::vector<Mask> near(n);
  for (size_t p = 0; p < n; ++p)
    for (size_t q = p + 1; q < n; ++q)
      if (touch[type[p]][type[q]]) near[p].insert(q), near[q].insert(p);
  if (coin(rng) < 33) {
    const size_t p = static_cast<size_t>(coin(rng)) % n;
    if (near[p]) {
      const size_t q = near[p].first();
      near[p].erase(q), near[q].erase(p);
    }
  }
  Objective o;
  o.kind = kind;
  o.start_tool = "t0";
  std::vector<std::string> tools;
  std::vector<std::array<double, 3>> points;
  for (size_t p = 0; p < n; ++p) {
    tools.push_back("t" + std::to_string(type[p] % 2));
    points.push_back({0.1 * static_cast<double>(type[p]), 0.05 * static_cast<double>(type[p] % 2), 0});
  }
  Mask fixed;
  if (coin(rng) < 60) fixed.insert(0);
  Problem problem(table, Scope::global, fixed, Mask(), o, tools, points);
  problem.require_connected(near);
  return problem;
}

// Groups without a fixed part, by union-find over the contacts among `remaining`.
size_t floating_by_union_find(const Problem& p, const std::vector<bool>& remaining) {
  const size_t n = p.part_count();
  std::vector<size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (size_t a = 0; a < n; ++a)
    for (size_t b = 0; b < n; ++b)
      if (remaining[a] && remaining[b] && p.neighbours()[a].has(b)) parent[root(a)] = root(b);
  std::vector<bool> anchored(n, false), seen(n, false);
  for (size_t a = 0; a < n; ++a)
    if (remaining[a] && p.fixed().has(a)) anchored[root(a)] = true;
  size_t floating = 0;
  for (size_t a = 0; a < n; ++a)
    if (remaining[a] && !seen[root(a)]) seen[root(a)] = true, floating += !anchored[root(a)];
  return floating;
}

// The cheapest order of the movable parts in which each part is free in some cell of those
// still there and no step raises the number of floating groups; none if there is none.
std::optional<double> brute_force_optimum(const Problem& p) {
  std::vector<size_t> order;
  for (size_t q = 0; q < p.part_count(); ++q)
    if (!p.fixed().has(q)) order.push_back(q);
  std::optional<double> best;
  do {
    std::vector<bool> remaining(p.part_count(), true);
    Mask left = p.all();
    std::optional<StepChoice> previous;
    double cost = 0;
    bool ok = true;
    for (size_t q : order) {
      std::optional<size_t> cell;
      for (size_t c = 0; c < p.table().cell_count() && !cell; ++c)
        if (!p.blockers_of(q, c).intersects(left)) cell = c;
      if (!cell) { ok = false; break; }
      const size_t before = floating_by_union_find(p, remaining);
      remaining[q] = false;
      if (floating_by_union_find(p, remaining) > before) { ok = false; break; }
      const StepChoice step{q, *cell};
      cost += p.step_cost(previous, step);
      previous = step;
      left.erase(q);
    }
    if (ok && (!best || cost < *best)) best = cost;
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

TEST(ConnectedStates, ExactAndBnbReachTheBruteForceOptimum) {
  std::mt19937 rng(14);
  const ObjectiveKind kinds[] = {ObjectiveKind::removals, ObjectiveKind::tool_changes, ObjectiveKind::costa};
  size_t feasible = 0, infeasible = 0;
  for (int i = 0; i < 150; ++i) {
    const Problem p = random_connected_problem(rng, kinds[i % 3]);
    const std::optional<double> truth = brute_force_optimum(p);
    (truth ? feasible : infeasible)++;
    for (const auto& [solver, params] : std::vector<std::pair<std::string, std::map<std::string, std::string>>>{
             {"exact", {}}, {"exact", {{"bounds", "0"}, {"incumbent", "0"}, {"symmetry", "0"}}}, {"bnb", {}}, {"bnb", {{"symmetry", "0"}}}}) {
      const SolveResult r = solve_and_validate(solver, params, p, {});
      ASSERT_TRUE(r.stats.proven_optimal) << solver << " problem " << i;
      ASSERT_EQ(r.plan.has_value(), truth.has_value()) << solver << " problem " << i;
      if (truth) EXPECT_NEAR(r.plan->cost, *truth, 1e-9) << solver << " problem " << i;
    }
    for (const char* heuristic : {"greedy", "beam"}) solve_and_validate(heuristic, {}, p, {});  // any plan is validated
  }
  EXPECT_GT(feasible, 60u);
  EXPECT_GT(infeasible, 5u);  // the constraint does cut plans off
}

TEST(ConnectedStates, TheDeadEndNamesWhatEachStepWouldLeaveFloating) {
  // Where the search proves no connected plan while every part could leave, the explanation is a
  // state every order of which ends, and per step possible there what it would leave floating,
  // both checked here by the union-find above; where a plan exists there is nothing to explain.
  std::mt19937 rng(35);
  size_t explained = 0;
  for (int i = 0; i < 300; ++i) {
    const Problem p = random_connected_problem(rng, ObjectiveKind::removals);
    const SolveResult r = solve_and_validate("exact", {}, p, {});
    const std::optional<FloatingDeadEnd> end = floating_dead_end(p);
    if (r.plan || p.never_removable()) {
      if (r.plan) EXPECT_FALSE(end) << "problem " << i;
      continue;
    }
    ASSERT_TRUE(end) << "problem " << i;
    ++explained;
    EXPECT_TRUE(end->complete);
    EXPECT_TRUE(p.choices(end->remaining).empty()) << "a dead end allows no step";
    ASSERT_FALSE(end->steps.empty()) << "some part could leave there";
    std::vector<bool> here(p.part_count());
    for (size_t q = 0; q < p.part_count(); ++q) here[q] = end->remaining.has(q);
    for (const FloatingStep& s : end->steps) {
      EXPECT_TRUE(p.free_in(s.step.part, s.step.cell, end->remaining));
      std::vector<bool> after = here;
      after[s.step.part] = false;
      EXPECT_GT(floating_by_union_find(p, after), floating_by_union_find(p, here)) << "problem " << i;
      EXPECT_TRUE(s.floating) << "names the parts";
      EXPECT_FALSE(s.floating.has(s.step.part));
    }
  }
  EXPECT_GT(explained, 5u);
}

TEST(ConnectedStates, ABareInputsFallbacksTakeTheHangingPartWithItsHolderThenDropTheRule) {
  // The ADXL mount's shape: the mount hangs on the plate alone, and the plate covers it, so every
  // order of single parts leaves the mount in the air. With subassembly steps the two leave
  // together; without connected states the plate goes first.
  auto table = std::make_shared<BlockingTable>(std::vector<std::string>{"carriage", "plate", "mount"},
                                               std::vector<DirectionCell>{{0, Vec3{0, 0, 1}}}, false);
  table->add_blocker(2, 0, Scope::global, 1);  // the plate is in the mount's way
  Objective o;
  o.kind = ObjectiveKind::removals;
  Problem p(table, Scope::global, Mask::single(0), Mask(), o, {"", "", ""}, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}});
  p.require_connected({Mask::single(1), Mask::single(0) | Mask::single(2), Mask::single(1)});  // carriage - plate - mount
  SolveResult r = solve_and_validate("bnb", {}, p, {});
  ASSERT_FALSE(r.plan);
  ASSERT_TRUE(r.stats.proven_optimal);
  const std::optional<FloatingDeadEnd> end = floating_dead_end(p);
  ASSERT_TRUE(end);
  ASSERT_EQ(end->steps.size(), 1u);
  EXPECT_EQ(p.step_name(end->steps[0].step), "plate");
  EXPECT_EQ(end->steps[0].floating, Mask::single(2));
  Problem together = p;
  ASSERT_TRUE(allow_subassemblies_after_proof(together, r));
  r = solve_and_validate("bnb", {}, together, {});
  ASSERT_TRUE(r.plan);
  ASSERT_EQ(r.plan->steps.size(), 1u);
  EXPECT_EQ(together.step_name(r.plan->steps[0].choice()), "{plate, mount}");
  EXPECT_FALSE(allow_subassemblies_after_proof(together, r)) << "only after a proof that none exists";
  Problem loose = p;
  r = solve_and_validate("bnb", {}, loose, {});
  ASSERT_TRUE(drop_connected_without_plan(loose, r));
  EXPECT_FALSE(loose.connected_required());
  r = solve_and_validate("bnb", {}, loose, {});
  ASSERT_TRUE(r.plan);
  EXPECT_EQ(order_of(loose, *r.plan), (std::vector<std::string>{"plate", "mount"}));
  EXPECT_FALSE(drop_connected_without_plan(loose, r));
  // A search stopped by its budget with no plan drops them too: a plan must come out.
  Problem stopped = p;
  SolveOptions one_node;
  one_node.budget.nodes = 1;
  r = solve_and_validate("bnb", {}, stopped, one_node);
  ASSERT_FALSE(r.plan);
  ASSERT_FALSE(r.stats.proven_optimal);
  EXPECT_TRUE(drop_connected_without_plan(stopped, r));
}

TEST(ConnectedStates, ABenchPlanDropsTheDefaultRuleOnlyWhereNoOrderKeepsIt) {
  // A subassembly {held, a, x} taken out whole: x touches only a and is in its way along cell 0,
  // where the held part blocks x; along cell 1 the held part blocks a. So a must go first and
  // leaves x floating, and the two cannot leave together either. With connected states a
  // default, the bench plans again without them: a, then x; asked for, they stay and no plan is.
  auto table = std::make_shared<BlockingTable>(std::vector<std::string>{"base", "held", "a", "x"},
                                               std::vector<DirectionCell>{{0, Vec3{0, 0, 1}}, {1, Vec3{1, 0, 0}}}, false);
  table->add_blocker(3, 0, Scope::global, 2);
  table->add_blocker(3, 0, Scope::global, 1);
  table->add_blocker(2, 1, Scope::global, 1);
  table->add_blocker(3, 1, Scope::global, 2);
  Objective o;
  o.kind = ObjectiveKind::removals;
  LoadedProblem loaded;
  loaded.table = table;
  loaded.problem.emplace(table, Scope::global, Mask::single(0), Mask(), o, std::vector<std::string>(4), std::vector<std::array<double, 3>>(4));
  const Mask b0 = Mask::single(0), b1 = Mask::single(1), b2 = Mask::single(2), b3 = Mask::single(3);
  loaded.problem->require_connected({b1, b0 | b2, b1 | b3, b2});
  Plan whole;  // one step that takes the three out together (the bench's input, not searched here)
  whole.steps.push_back({1, b1 | b2 | b3, 0, Vec3{0, 0, 1}});
  auto solve = [](const Problem& p) { return solve_and_validate("bnb", {}, p, {}); };
  const std::vector<BenchPlan> loose = plan_benches(loaded, whole, solve, {}, /*may_drop_connected=*/true);
  ASSERT_EQ(loose.size(), 1u);
  EXPECT_EQ(loose[0].bench.held, 1u);
  ASSERT_TRUE(loose[0].result.plan);
  EXPECT_FALSE(loose[0].bench.problem->connected_required());
  EXPECT_EQ(order_of(*loose[0].bench.problem, *loose[0].result.plan), (std::vector<std::string>{"a", "x"}));
  const std::vector<BenchPlan> kept = plan_benches(loaded, whole, solve, {}, /*may_drop_connected=*/false);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_FALSE(kept[0].result.plan);
  EXPECT_TRUE(kept[0].result.stats.proven_optimal);
}

TEST(ConnectedStates, ASelectivePlansBenchReachesItsTargetsOnly) {
  // Selective disassembly: a subassembly {held, a, x, y} taken out to reach x, which a covers;
  // on the bench a and then x leave, y stays with the held part. A group without a target to
  // reach gets no bench plan.
  auto table = std::make_shared<BlockingTable>(std::vector<std::string>{"base", "held", "a", "x", "y"},
                                               std::vector<DirectionCell>{{0, Vec3{0, 0, 1}}}, false);
  table->add_blocker(3, 0, Scope::global, 2);
  Objective o;
  o.kind = ObjectiveKind::removals;
  LoadedProblem loaded;
  loaded.table = table;
  loaded.problem.emplace(table, Scope::global, Mask::single(0), Mask::single(3), o, std::vector<std::string>(5), std::vector<std::array<double, 3>>(5));
  Plan whole;
  whole.steps.push_back({1, Mask::single(1) | Mask::single(2) | Mask::single(3) | Mask::single(4), 0, Vec3{0, 0, 1}});
  auto solve = [](const Problem& p) { return solve_and_validate("bnb", {}, p, {}); };
  const std::vector<BenchPlan> benches = plan_benches(loaded, whole, solve);
  ASSERT_EQ(benches.size(), 1u);
  ASSERT_TRUE(benches[0].result.plan);
  EXPECT_EQ(order_of(*benches[0].bench.problem, *benches[0].result.plan), (std::vector<std::string>{"a", "x"}));
  whole.steps[0].moving = Mask::single(1) | Mask::single(2) | Mask::single(4);
  EXPECT_TRUE(plan_benches(loaded, whole, solve).empty());
}

}  // namespace
}  // namespace apart
