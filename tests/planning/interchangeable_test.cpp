// Interchangeable parts (issue 16, item 2): which parts the detector puts in one class (bolts
// of a plate, the bolts of a stack), that every swap it allows really maps removability onto
// itself (checked by brute force over every state, not by the detector's own reasoning), and
// that exact and bnb with the reduction reach the optimum of the plain layers, which know
// nothing of it, on random problems with copied parts under all four objectives.
#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"
#include "datasets/families.h"
#include "pipeline/assembly_problem.h"
#include "planning/interchangeable.h"
#include "planning/solver.h"

#include <gtest/gtest.h>

#include <random>

namespace apart {
namespace {

Problem geometry_problem(const Assembly& a, ProblemOptions options = {}) {
  auto table = std::make_shared<const BlockingTable>(build_mesh_table(a, cube_directions(3)));
  return make_problem(a, table, options);
}

TEST(InterchangeableParts, TheBoltsOfEachPlateAreOneKind) {
  ProblemOptions options;
  options.objective.kind = ObjectiveKind::removals;
  const Problem p = geometry_problem(datasets::bolted_plates(3, 4), options);
  const InterchangeableParts kinds(p);
  // Bolts of different plates hold different plates; plates hold their own bolts: no swaps.
  EXPECT_EQ(kinds.describe(p.part_names()),
            "{bolt0_0, bolt0_1, bolt0_2, bolt0_3}, {bolt1_0, bolt1_1, bolt1_2, bolt1_3}, {bolt2_0, bolt2_1, bolt2_2, bolt2_3}");
  EXPECT_EQ(kinds.parts_in_classes(), 12u);
}

TEST(InterchangeableParts, TheBoltsOfAStackAreOneKindButNotByDirection) {
  ProblemOptions options;
  options.objective.kind = ObjectiveKind::tool_changes;
  const Assembly a = datasets::plate_stack(3);
  EXPECT_EQ(InterchangeableParts(geometry_problem(a, options)).describe(geometry_problem(a, options).part_names()),
            "{bolt0, bolt1, bolt2}");
  // Cell by cell the bolts differ (a bolt to the left blocks sideways what one to the right
  // does not), and with direction changes the cell is what a step costs.
  options.objective.kind = ObjectiveKind::direction_changes;
  EXPECT_FALSE(InterchangeableParts(geometry_problem(a, options)).any());
  // Costa: travel tells the bolts apart.
  options.objective.kind = ObjectiveKind::costa;
  const InterchangeableParts costa(geometry_problem(a, options));
  EXPECT_FALSE(costa.any());
  EXPECT_NE(costa.not_applicable().find("travel"), std::string::npos);
  // Subassembly steps are not covered: nothing is reduced, and it says why.
  options.objective.kind = ObjectiveKind::removals;
  options.subassemblies = true;
  const InterchangeableParts sub(geometry_problem(a, options));
  EXPECT_FALSE(sub.any());
  EXPECT_EQ(sub.not_applicable(), "subassembly steps are allowed");
}

// Parts of random types: part b blocks part p along cell c by a random rule of their types, so
// parts of one type are copies; one in four parts then gets extra blockers in a cell that
// already has a smaller way out (removability unchanged, the cell's blockers not).
Problem problem_with_copies(std::mt19937& rng, ObjectiveKind kind) {
  std::uniform_int_distribution<int> coin(0, 99), types_d(2, 5), parts_d(4, 10), cells_d(1, 4);
  const size_t types = static_cast<size_t>(types_d(rng)), n = static_cast<size_t>(parts_d(rng)), cells = static_cast<size_t>(cells_d(rng));
  std::vector<size_t> type(n);
  for (size_t p = 0; p < n; ++p) type[p] = p < types ? p : static_cast<size_t>(coin(rng)) % types;
  std::vector<std::vector<std::vector<bool>>> rule(types, std::vector<std::vector<bool>>(types, std::vector<bool>(cells)));
  const int density = coin(rng) % 40 + 10;
  for (auto& row : rule)
    for (auto& pair : row)
      for (size_t c = 0; c < cells; ++c) pair[c] = coin(rng) < density;
  std::vector<Mask> blockers(cells * n);
  for (size_t c = 0; c < cells; ++c)
    for (size_t p = 0; p < n; ++p)
      for (size_t b = 0; b < n; ++b)
        if (b != p && rule[type[b]][type[p]][c]) blockers[c * n + p].insert(b);
  for (size_t p = 0; p < n; ++p)
    for (size_t c = 0; c < cells && coin(rng) < 25; ++c)
      for (size_t d = 0; d < cells; ++d)
        if (d != c && blockers[d * n + p].subset_of(blockers[c * n + p])) {
          blockers[c * n + p].insert((p + 1 + static_cast<size_t>(coin(rng)) % (n - 1)) % n);
          break;
        }
  std::vector<std::string> names;
  for (size_t p = 0; p < n; ++p) names.push_back("p" + std::to_string(p) + "t" + std::to_string(type[p]));
  std::vector<DirectionCell> cell_list;
  for (size_t c = 0; c < cells; ++c) cell_list.push_back({0, Vec3{static_cast<int>(c) + 1, static_cast<int>(c % 2), 1}});
  auto table = std::make_shared<BlockingTable>(names, cell_list, false);
  for (size_t c = 0; c < cells; ++c)
    for (size_t p = 0; p < n; ++p)
      for (size_t b : parts_of(blockers[c * n + p])) table->add_blocker(p, c, Scope::global, b);
  Objective o;
  o.kind = kind;
  o.tool_change_penalty = coin(rng) / 100.0;
  o.start_tool = "t0";
  std::vector<std::string> tool_of_type;
  std::vector<std::array<double, 3>> point_of_type;
  for (size_t t = 0; t < types; ++t) {
    tool_of_type.push_back("t" + std::to_string(coin(rng) % 3));
    point_of_type.push_back({coin(rng) / 100.0, coin(rng) / 100.0, coin(rng) / 100.0});
  }
  std::vector<std::string> tools;
  std::vector<std::array<double, 3>> points;
  for (size_t p = 0; p < n; ++p) tools.push_back(tool_of_type[type[p]]), points.push_back(point_of_type[type[p]]);
  Mask fixed, targets;
  if (coin(rng) < 30 && std::count(type.begin(), type.end(), type[0]) == 1) fixed.insert(0);
  if (kind == ObjectiveKind::removals || coin(rng) < 25)
    for (size_t t = 0; t < types; ++t)
      if (coin(rng) < 30)
        for (size_t p = 0; p < n; ++p)
          if (type[p] == t && !fixed.has(p)) targets.insert(p);
  return Problem(table, Scope::global, fixed, targets, o, tools, points);
}

// Can `part` leave `remaining` (in the cell, or in some cell)? Straight from the table.
bool free_in(const Problem& p, size_t part, const Mask& remaining, std::optional<size_t> cell) {
  for (size_t c = 0; c < p.table().cell_count(); ++c)
    if ((!cell || *cell == c) && !p.blockers_of(part, c).intersects(remaining)) return true;
  return false;
}

Mask swapped(const Mask& m, size_t a, size_t b) {
  Mask out = m - Mask::single(a) - Mask::single(b);
  if (m.has(a)) out.insert(b);
  if (m.has(b)) out.insert(a);
  return out;
}

TEST(InterchangeableParts, EverySwapItAllowsKeepsWhatCanLeaveEveryState) {
  std::mt19937 rng(16);
  const ObjectiveKind kinds[] = {ObjectiveKind::removals, ObjectiveKind::tool_changes, ObjectiveKind::direction_changes, ObjectiveKind::costa};
  size_t swaps = 0;
  for (int i = 0; i < 120; ++i) {
    const Problem p = problem_with_copies(rng, kinds[i % 4]);
    const InterchangeableParts classes(p);
    const size_t n = p.part_count();
    for (const auto& c : classes.classes())
      for (size_t i1 = 0; i1 < c.size(); ++i1)
        for (size_t i2 = i1 + 1; i2 < c.size(); ++i2) {
          const size_t a = c[i1], b = c[i2];
          ++swaps;
          EXPECT_EQ(p.tools()[a], p.tools()[b]);
          EXPECT_EQ(p.targets().has(a), p.targets().has(b));
          EXPECT_FALSE(p.fixed().has(a) || p.fixed().has(b));
          if (kinds[i % 4] == ObjectiveKind::costa) EXPECT_EQ(p.points()[a], p.points()[b]);
          for (uint64_t s = 0; s < (uint64_t{1} << n); ++s) {
            const Mask state = Mask::from_word(s), image = swapped(state, a, b);
            for (size_t r : parts_of(state - p.fixed())) {  // a fixed part never leaves: no matter
              const size_t r2 = r == a ? b : r == b ? a : r;
              if (p.direction_matters()) {
                for (size_t cell = 0; cell < p.table().cell_count(); ++cell)
                  ASSERT_EQ(free_in(p, r, state, cell), free_in(p, r2, image, cell)) << "problem " << i;
              } else {
                ASSERT_EQ(free_in(p, r, state, std::nullopt), free_in(p, r2, image, std::nullopt)) << "problem " << i;
              }
            }
          }
        }
  }
  EXPECT_GT(swaps, 200u);  // the copies were found, not only passed over
}

TEST(InterchangeableParts, ExactAndBnbWithTheReductionReachThePlainOptimum) {
  std::mt19937 rng(61);
  const ObjectiveKind kinds[] = {ObjectiveKind::removals, ObjectiveKind::tool_changes, ObjectiveKind::direction_changes, ObjectiveKind::costa};
  size_t reduced = 0, feasible = 0;
  for (int i = 0; i < 200; ++i) {
    const Problem p = problem_with_copies(rng, kinds[i % 4]);
    const SolveResult plain = make_solver("exact", {{"bounds", "0"}, {"incumbent", "0"}, {"symmetry", "0"}})->solve(p, {});
    ASSERT_TRUE(plain.stats.proven_optimal);
    reduced += InterchangeableParts(p).any();
    for (const auto& [solver, params] : std::vector<std::pair<std::string, std::map<std::string, std::string>>>{
             {"exact", {}}, {"exact", {{"bounds", "0"}, {"incumbent", "0"}}}, {"bnb", {}}, {"bnb", {{"dominance", "1"}, {"tool_bound", "1"}}}}) {
      const SolveResult r = solve_and_validate(solver, params, p, {});
      ASSERT_TRUE(r.stats.proven_optimal) << solver << " problem " << i;
      ASSERT_EQ(r.plan.has_value(), plain.plan.has_value()) << solver << " problem " << i;
      if (plain.plan) EXPECT_NEAR(r.plan->cost, plain.plan->cost, 1e-9) << solver << " problem " << i;
    }
    feasible += plain.plan.has_value();
  }
  EXPECT_GT(reduced, 120u);
  EXPECT_GT(feasible, 100u);
}

TEST(InterchangeableParts, BoltedPlatesAreProvenWithFarFewerStates) {
  // 3 plates x 4 bolts, the middle plate to reach: without the reduction the searches meet every
  // subset of bolts (orderings, for bnb); with it, counts per plate. (The 100-part case, 11 x 8,
  // is in papers/shootout: minutes apart, too slow for a unit test.)
  ProblemOptions options;
  options.objective.kind = ObjectiveKind::removals;
  options.targets = {"plate1"};
  const Problem small = geometry_problem(datasets::bolted_plates(3, 4), options);
  const SolveResult with = solve_and_validate("exact", {}, small, {});
  const SolveResult without = solve_and_validate("exact", {{"symmetry", "0"}}, small, {});
  ASSERT_TRUE(with.plan && without.plan);
  EXPECT_TRUE(with.stats.proven_optimal && without.stats.proven_optimal);
  EXPECT_EQ(with.plan->cost, 5);
  EXPECT_EQ(without.plan->cost, 5);
  EXPECT_LT(with.stats.nodes_expanded * 10, without.stats.nodes_expanded);
  EXPECT_EQ(with.stats.counters.at("interchangeable_classes"), 3);
  const SolveResult bnb = solve_and_validate("bnb", {}, small, {});
  const SolveResult bnb_plain = solve_and_validate("bnb", {{"symmetry", "0"}}, small, {});
  EXPECT_EQ(bnb.plan->cost, 5);
  EXPECT_EQ(bnb_plain.plan->cost, 5);
  EXPECT_LT(bnb.stats.nodes_expanded * 10, bnb_plain.stats.nodes_expanded);
}

}  // namespace
}  // namespace apart
