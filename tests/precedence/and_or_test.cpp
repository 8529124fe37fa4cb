// AND/OR precedence and the precedence file: hand-derived families, exact round trips, and the
// file answering like the geometry it came from (property test).
#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"
#include "datasets/random_cells.h"
#include "model/assembly_io.h"
#include "pipeline/assembly_problem.h"
#include "planning/precedence_problem.h"
#include "planning/solver.h"
#include "precedence/and_or.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

namespace apart {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Screw through the top plate, threaded into the fixed bottom plate, on the six axes: the top
// plate leaves along x+-, y+- and z+ once the screw is out, and along z- once the bottom plate is
// gone (it slides down the screw's shank: the head is above it); the screw leaves along z+ at once.
TEST(AndOr, ScrewedPlatesFamilies) {
  Assembly a = load_assembly(test::dataset("screw-two-plates/assembly.yaml"));
  BlockingTable t = build_mesh_table(a, axis_directions(3));
  auto f = and_or_precedence(t, Scope::global);
  ASSERT_EQ(f[1].size(), 2u);
  EXPECT_EQ(to_string(f[1][0].blockers, t.part_names()), "{screw}");
  EXPECT_EQ(f[1][0].cells, (std::vector<size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(to_string(f[1][1].blockers, t.part_names()), "{bottom_plate}");
  EXPECT_EQ(f[1][1].cells, (std::vector<size_t>{5}));
  ASSERT_EQ(f[2].size(), 1u);
  EXPECT_TRUE(f[2][0].blockers.none());
  EXPECT_EQ(f[2][0].cells, (std::vector<size_t>{4}));
}

TEST(AndOr, PrecedenceFileRoundTripsExactly) {
  Assembly a = load_assembly(test::dataset("screw-two-plates/assembly.yaml"));
  BlockingTable t = build_mesh_table(a, cube_directions(3));
  std::string first = test::scratch_dir() + "/first.yaml", second = test::scratch_dir() + "/second.yaml";
  save_precedence(first, t, Scope::global, {"bottom_plate"}, {"", "gripper", "hex_key"}, {{{0, 0, 0}, {0.01, 0, 0}, {0, 0.5, 0}}});
  PrecedenceModel m = load_precedence(first);
  EXPECT_EQ(m.fixed, (std::vector<std::string>{"bottom_plate"}));
  EXPECT_EQ(m.tools[2], "hex_key");
  EXPECT_EQ(m.points[1][0], 0.01);
  save_precedence(second, *m.table, Scope::global, m.fixed, m.tools, m.points);
  EXPECT_EQ(read(first), read(second));
  EXPECT_TRUE(is_precedence_file(first));
  EXPECT_FALSE(is_precedence_file(test::dataset("screw-two-plates/assembly.yaml")));
}

// Issue 34: names with quotes, line breaks, backslashes ("p\\x41" was read back as "pA") and YAML
// line separators are written escaped and read back as they were, relations and all.
TEST(AndOr, PrecedenceFileKeepsHostileNames) {
  Assembly a = load_assembly(test::dataset("screw-two-plates/assembly.yaml"));
  const std::vector<std::string> hostile = {"quote\" ] , [ x", "p\\x41", "line\nbreak \u2028 \t\x01"};
  for (size_t p = 0; p < a.parts.size() && p < hostile.size(); ++p) a.parts[p].name = hostile[p];
  BlockingTable t = build_mesh_table(a, cube_directions(3));
  const std::string path = test::scratch_dir() + "/hostile.yaml";
  save_precedence(path, t, Scope::global, {hostile[0]}, {"tool: \"x\"", "", ""}, {});
  PrecedenceModel m = load_precedence(path);
  EXPECT_EQ(m.table->part_names(), t.part_names());
  EXPECT_EQ(m.fixed, (std::vector<std::string>{hostile[0]}));
  EXPECT_EQ(m.tools[0], "tool: \"x\"");
  const std::vector<std::vector<BlockerFamily>> before = and_or_precedence(t, Scope::global), after = and_or_precedence(*m.table, Scope::global);
  ASSERT_EQ(before.size(), after.size());
  for (size_t p = 0; p < before.size(); ++p) {
    ASSERT_EQ(before[p].size(), after[p].size()) << p;
    for (size_t k = 0; k < before[p].size(); ++k) EXPECT_EQ(before[p][k].blockers, after[p][k].blockers) << p;
  }
}

TEST(AndOr, PrecedenceFileErrorsNameTheLine) {
  auto error = [](const std::string& body) {
    std::string path = test::write_file("bad.yaml", body);
    return test::input_error_of([&] { load_precedence(path); });
  };
  const std::string head = "precedence: 1\nparts: [a, b]\ndirections: {up: [0, 0, 1]}\n";
  EXPECT_NE(error(head + "removal:\n  a: [{after: [c], along: [up]}]\n  b: [{along: [up]}]\n").find(":5: unknown part 'c'"), std::string::npos);
  EXPECT_NE(error(head + "removal:\n  a: [{after: [b], along: [down]}]\n  b: [{along: [up]}]\n").find("unknown direction 'down'"), std::string::npos);
  EXPECT_NE(error(head + "removal:\n  a: [{along: [up]}, {after: [b], along: [up]}]\n  b: [{along: [up]}]\n").find("two entries"), std::string::npos);
  EXPECT_NE(error(head + "removal:\n  a: [{along: [up]}]\n").find("'b' has no removal entry"), std::string::npos);
  EXPECT_NE(error(head + "removal:\n  a: [{along: [up], before: [b]}]\n  b: [{along: [up]}]\n").find("unknown key 'before'"), std::string::npos);
}

// A paper's example given only as relations runs through the same solvers.
TEST(AndOr, RelationsOnlyExampleIsPlanned) {
  std::string path = test::write_file("vice.yaml", R"(precedence: 1
parts: [jaw, screw, handle, body]
fixed: [body]
tools: {screw: screwdriver}
points: {jaw: [0.1, 0, 0], screw: [0.2, 0, 0], handle: [0.3, 0, 0]}
directions: {up: [0, 0, 1], out: [1, 0, 0]}
removal:
  handle: [{after: [], along: [out]}]
  screw: [{after: [handle], along: [out]}]
  jaw: [{after: [screw], along: [up]}]
)");
  PrecedenceModel m = load_precedence(path);
  Problem p = make_problem(m, ProblemOptions{});
  SolveResult r = make_solver("exact", {})->solve(p, {});
  ASSERT_TRUE(r.plan);
  EXPECT_EQ(validate_plan(p, *r.plan), "");
  std::vector<std::string> order;
  for (const PlanStep& s : r.plan->steps) order.push_back(p.part_names()[s.part]);
  EXPECT_EQ(order, (std::vector<std::string>{"handle", "screw", "jaw"}));
  // Travel 0.3 + 0.1 + 0.1, tool changes gripper -> screwdriver -> gripper.
  EXPECT_NEAR(r.plan->cost, 0.5 + 2 * 0.5, 1e-12);
}

// Property test: a precedence file written from a geometric table answers every removability
// query like the table, and the solvers find the same optimum on both.
TEST(AndOr, PrecedenceFileAnswersLikeTheGeometry) {
  std::mt19937 rng(4);
  size_t queries = 0, disagreements = 0, assemblies = 0;
  for (int i = 0; i < 30; ++i) {
    Assembly a = datasets::random_assembly(rng, {6, 5, i % 2 == 0, i % 3 == 0});
    auto table = std::make_shared<const BlockingTable>(i % 2 ? build_cone_table(a, {}) : build_mesh_table(a, cube_directions(3)));
    std::string path = test::scratch_dir() + "/random.yaml";
    save_precedence(path, *table, Scope::global, {}, {}, {});
    PrecedenceModel m = load_precedence(path);
    const size_t n = table->part_count();
    std::uniform_int_distribution<unsigned> subset(0, (1u << n) - 1);
    for (int k = 0; k < 60; ++k) {
      PartSet remaining(n, subset(rng));
      for (size_t p = 0; p < n; ++p) {
        ++queries;
        bool geometry = !table->removable(p, remaining).empty(), file = !m.table->removable(p, remaining).empty();
        if (geometry != file) ++disagreements;
      }
    }
    Problem from_geometry = make_problem(a, table, {});
    Problem from_file = make_problem(m, {});
    SolveResult g = make_solver("exact", {{"max_states", "1000000"}})->solve(from_geometry, {});
    ProblemOptions options;
    Problem with_points(m.table, Scope::global, Mask(), Mask(), options.objective, from_geometry.tools(), from_geometry.points());
    SolveResult f = make_solver("exact", {})->solve(with_points, {});
    EXPECT_EQ(g.plan.has_value(), f.plan.has_value());
    if (g.plan && f.plan) EXPECT_NEAR(g.plan->cost, f.plan->cost, 1e-12);
    ++assemblies;
    (void)from_file;
  }
  std::cout << "[ and/or   ] " << assemblies << " assemblies, " << queries << " removability queries, " << disagreements
            << " disagreements\n";
  EXPECT_EQ(disagreements, 0u);
}

}  // namespace
}  // namespace apart
