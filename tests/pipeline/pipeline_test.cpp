// The library pipeline: the same Problem as the stages called by hand, unsound solids refused
// with a message naming the part (never a crash inside CGAL), the option schema's parsers shared
// by flags and config keys, and no output of its own: everything goes to the Reporter.
#include "blocking/certify.h"
#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"
#include "geometry/convex_pieces.h"
#include "geometry/internal/solid_checks.h"
#include "model/check_topology.h"
#include "model/assembly_io.h"
#include "pipeline/option_schema.h"
#include "pipeline/pipeline.h"
#include "pipeline/assembly_problem.h"
#include "planning/solver.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <set>
#include <sstream>

namespace apart {
namespace {

using test::dataset;
using test::input_error_of;

// A closed tetrahedron with one face turned the wrong way: consistently oriented nowhere.
TriangleMesh flipped_tetrahedron() {
  TriangleMesh m = test::tetrahedron();
  std::swap(m.triangles[3][1], m.triangles[3][2]);
  return m;
}

Assembly one_part(const TriangleMesh& mesh, bool declared_convex) {
  Assembly a;
  a.source = "flipped.yaml";
  Part p;
  p.name = "wedge";
  p.solids.push_back(mesh);
  p.convex_pieces = declared_convex;
  a.parts.push_back(p);
  Part q;
  q.name = "block";
  q.solids.push_back(box_mesh({5, 5, 5}, {6, 6, 6}));
  q.convex_pieces = true;
  a.parts.push_back(q);
  place_geometry(a);
  return a;
}

TEST(Pipeline, GivesTheProblemTheStagesGiveByHand) {
  PipelineOptions o;
  o.input.path = dataset("screw-two-plates/assembly.yaml");
  o.table.directions = DirectionSet::cube;
  o.problem.objective.kind = ObjectiveKind::removals;
  o.problem.targets = {"top_plate"};
  LoadedProblem loaded = load_problem(o);
  ASSERT_TRUE(loaded.problem && loaded.assembly);

  Assembly a = load_assembly(o.input.path);
  auto table = std::make_shared<const BlockingTable>(build_mesh_table(a, cube_directions(3)));
  Problem by_hand = make_problem(a, table, o.problem);
  ASSERT_EQ(loaded.table->cell_count(), table->cell_count());
  for (size_t p = 0; p < table->part_count(); ++p)
    for (size_t c = 0; c < table->cell_count(); ++c)
      EXPECT_EQ(loaded.table->blockers(p, c, Scope::global), table->blockers(p, c, Scope::global)) << p << " " << c;
  SolveResult a1 = solve_and_validate("exact", {}, *loaded.problem, {});
  SolveResult a2 = solve_and_validate("exact", {}, by_hand, {});
  ASSERT_TRUE(a1.plan && a2.plan);
  EXPECT_EQ(a1.plan->cost, 2);  // the screw, then the top plate
  EXPECT_EQ(a1.plan->cost, a2.plan->cost);
}

// "Proven infeasible" is re-checked by the greedy pass: a false proof on a problem that has a plan
// is an internal error, never printed; a true one (Giri's rod, one part at a time) passes.
TEST(Pipeline, AFalseProofOfInfeasibilityIsCaught) {
  PipelineOptions o;
  o.input.path = dataset("screw-two-plates/assembly.yaml");
  o.table.directions = DirectionSet::cube;
  const LoadedProblem feasible = load_problem(o);
  SolveResult claimed;
  claimed.stats.proven_optimal = true;  // "no plan exists"
  EXPECT_THROW(certify_solution(feasible, claimed), CertificationError);
  o.input.path = dataset("giri2019-connecting-rod/assembly.yaml");
  o.table.directions = DirectionSet::axes;
  const LoadedProblem rod = load_problem(o);
  EXPECT_NO_THROW(certify_solution(rod, claimed));
  SolveResult unproven;  // a budget ran out: nothing was claimed
  EXPECT_NO_THROW(certify_solution(feasible, unproven));
}

TEST(Pipeline, PrecedenceFilesGoStraightToAProblem) {
  PipelineOptions o;
  o.input.path = dataset("srinivasan2000/fig01-test-assembly.yaml");
  LoadedProblem loaded = load_problem(o);
  EXPECT_FALSE(loaded.assembly);
  ASSERT_TRUE(loaded.problem);
  EXPECT_GT(loaded.problem->part_count(), 0u);
  o.threaded = {{"C1", "C2"}};
  EXPECT_NE(input_error_of([&] { load_problem(o); }).find("threaded annotations need geometry"), std::string::npos);
}

// A vertex no triangle uses (left by the fins repair on the DIN mount's screws, or listed in a
// mesh file) crashed CGAL's Nef construction in the convex decomposition, after every check had
// passed: the Boolean operations now leave such vertices out. Same pieces, same overlap volume.
TEST(Pipeline, AVertexNoTriangleUsesIsLeftOutOfTheBooleanOperations) {
  // An L prism as one solid: its outline extruded, from the overlap tests' shape.
  Assembly a = load_assembly(test::write_file("isolated.yaml", R"(units: mm
parts:
  - name: ell
    mesh: {vertices: [[0,0,0],[2,0,0],[2,1,0],[1,1,0],[1,2,0],[0,2,0],[0,0,1],[2,0,1],[2,1,1],[1,1,1],[1,2,1],[0,2,1]],
           faces: [[0,5,4,3,2,1],[6,7,8,9,10,11],[0,1,7,6],[1,2,8,7],[2,3,9,8],[3,4,10,9],[4,5,11,10],[5,0,6,11]]}
)"));
  const std::vector<ConvexPiece> before = decompose_solid(a.parts[0].placed_solids[0]);
  TriangleMesh with_isolated = a.parts[0].placed_solids[0];
  with_isolated.vertices.push_back({7, 7, 7});
  ASSERT_TRUE(check_mesh_topology(with_isolated).empty());
  const std::vector<ConvexPiece> after = decompose_solid(with_isolated);
  // As sets: the order of CGAL's Nef output may differ from run to run.
  auto vertex_sets = [](const std::vector<ConvexPiece>& pieces) {
    std::set<std::set<std::string>> out;
    for (const ConvexPiece& p : pieces) {
      std::set<std::string> vertices;
      for (const Vec3& v : p.vertices) vertices.insert(to_string(v));
      out.insert(vertices);
    }
    return out;
  };
  EXPECT_EQ(after.size(), before.size());
  EXPECT_EQ(vertex_sets(after), vertex_sets(before));
  EXPECT_EQ(internal::overlap_volume(with_isolated, a.parts[0].placed_solids[0]).volume, six_signed_volume(with_isolated) / 6);
}

TEST(Pipeline, UnsoundSolidsAreRefusedBeforeCgalSeesThem) {
  // Called straight, the decomposition refuses instead of crashing inside the Nef construction.
  EXPECT_THROW(decompose_solid(flipped_tetrahedron()), std::invalid_argument);
  for (bool declared : {false, true}) {
    Assembly a = one_part(flipped_tetrahedron(), declared);
    std::string cones = input_error_of([&] { build_cone_table(a, {}); });
    EXPECT_NE(cones.find("part 'wedge' solid 0: inconsistent"), std::string::npos) << cones;
    EXPECT_NE(cones.find("flipped.yaml"), std::string::npos) << cones;
    std::string meshes = input_error_of([&] { build_mesh_table(a, axis_directions(3)); });
    EXPECT_NE(meshes.find("part 'wedge'"), std::string::npos) << meshes;
    std::string pieces = input_error_of([&] { convex_pieces(a.parts[0], 3, a.source); });
    EXPECT_NE(pieces.find("part 'wedge' solid 0"), std::string::npos) << pieces;
  }
  // The sound tetrahedron goes through.
  Assembly sound = one_part(test::tetrahedron(), false);
  EXPECT_GT(build_cone_table(sound, {}).cell_count(), 0u);
}

TEST(Pipeline, NeverWritesToTheTerminalAndReportsThroughTheReporter) {
  std::ostringstream out, err;
  auto* old_out = std::cout.rdbuf(out.rdbuf());
  auto* old_err = std::cerr.rdbuf(err.rdbuf());
  std::vector<std::string> messages;
  size_t progress = 0;
  Reporter report;
  report.on_message = [&](const std::string& stage, const std::string& text) { messages.push_back(stage + ": " + text); };
  report.on_progress = [&](const std::string&, size_t, size_t) { ++progress; };
  PipelineOptions o;
  o.input.path = dataset("box-stack/assembly.yaml");
  o.input.clearance = Rational(1, 100);
  o.table.directions = DirectionSet::axes;
  LoadedProblem loaded = load_problem(o, "", report);
  SolveOptions solve;
  solve.report = report;
  SolveResult r = solve_and_validate("bnb", {}, *loaded.problem, solve);
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  EXPECT_EQ(out.str(), "");
  EXPECT_EQ(err.str(), "");
  EXPECT_TRUE(r.plan);
  bool clearance = false, mesh = false;
  for (const std::string& m : messages) clearance |= m.rfind("clearance: ", 0) == 0, mesh |= m.rfind("mesh engine: ", 0) == 0;
  EXPECT_TRUE(clearance && mesh);
  EXPECT_GE(progress, 6u);  // a direction at a time
}

TEST(OptionSchema, EveryOptionHasAKeyAFlagAndHelp) {
  std::set<std::string> keys, flags;
  for (const OptionSpec& s : pipeline_option_schema()) {
    EXPECT_TRUE(keys.insert(s.key).second) << s.key;
    EXPECT_TRUE(flags.insert(s.flag).second) << s.flag;
    EXPECT_FALSE(s.help.empty()) << s.key;
    EXPECT_EQ(find_option_by_key(s.key), &s);
  }
  for (const OptionShorthand& s : pipeline_option_shorthands()) EXPECT_TRUE(find_option_by_key(s.key)) << s.flag;
}

TEST(OptionSchema, ParsersAreExactAndRefuseBadValuesNamingWhere) {
  auto apply = [](const std::string& key, std::vector<std::string> values) {
    PipelineOptions o;
    find_option_by_key(key)->apply(o, values, "config.yaml:7");
    return o;
  };
  EXPECT_EQ(*apply("clearance", {"1/3"}).input.clearance, Rational(1, 3));
  EXPECT_EQ(*apply("clearance", {"0.1"}).input.clearance, Rational(1, 10));
  EXPECT_EQ(apply("directions", {"cube"}).table.directions, DirectionSet::cube);
  EXPECT_EQ(apply("engine", {"meshes"}).table.engine, Engine::meshes);
  EXPECT_EQ(apply("scope", {"local"}).problem.scope, Scope::local);
  EXPECT_EQ(apply("start", {"1", "2.5", "-3"}).problem.objective.start, (std::array<double, 3>{1, 2.5, -3}));
  EXPECT_EQ(apply("threaded", {"s", "p", "t", "q"}).threaded.size(), 2u);
  EXPECT_TRUE(apply("subassemblies", {"true"}).problem.subassemblies);
  const std::vector<std::pair<std::string, std::vector<std::string>>> bad = {
      {"clearance", {"-1"}}, {"clearance", {"wide"}}, {"penalty", {"nan"}}, {"penalty", {"1e400"}},
      {"penalty", {"-2"}}, {"start", {"nan", "0", "0"}}, {"start", {"inf", "0", "0"}}, {"start", {"1", "2"}},
      {"objective", {"speed"}}, {"scope", {"far"}}, {"engine", {"rays"}}, {"directions", {"no/such/file"}},
      {"repair", {"magic"}}, {"deflection", {"0"}}, {"two_step", {"maybe"}}, {"threaded", {"s"}}};
  for (const auto& entry : bad) {
    const auto& [key, values] = entry;
    std::string e = input_error_of([&] { apply(entry.first, entry.second); });
    EXPECT_EQ(e.rfind("config.yaml:7: ", 0), 0u) << key << ": " << e;
  }
}

TEST(OptionSchema, ParsesDirectionsAsWrittenOrAsPrinted) {
  EXPECT_EQ(parse_direction_text("1,-2,1/3", "x"), (Vec3{1, -2, Rational(1, 3)}));
  EXPECT_EQ(parse_direction_text("(0, 0, 1)", "x"), (Vec3{0, 0, 1}));
  EXPECT_NE(input_error_of([] { parse_direction_text("0,0,0", "--direction"); }).find("zero vector"), std::string::npos);
  EXPECT_NE(input_error_of([] { parse_direction_text("1,2", "--direction"); }).find("needs 'x,y,z'"), std::string::npos);
  EXPECT_NE(input_error_of([] { parse_direction_text("1,2,3,4", "--direction"); }).find("needs 'x,y,z'"), std::string::npos);
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

// Connected states with a contact gap: block `a` rests 1/20 above the fixed base (drawn with a
// gap, so they do not touch) and carries `b`. Selectively removing `a`: without the gap {a, b}
// floats from the start, so taking `a` sideways leaves one floating group as before (one step);
// with a gap of 1/10, a and the base are in contact, so `b` would float once `a` is gone: `b`
// goes first (two steps). Within the gap: a-base (1/20 apart) and a-b (touching).
TEST(ContactGap, PartsWithinTheGapConnect) {
  const std::string file = test::write_file("gap-tower.yaml",
                                            "units: mm\nparts:\n"
                                            "  - {name: base, box: [[0, 0, 0], [10, 10, 1]], fixed: true}\n"
                                            "  - {name: a, box: [[2, 2, \"21/20\"], [8, 8, 2]]}\n"
                                            "  - {name: b, box: [[3, 3, 2], [7, 7, 3]]}\n");
  auto plan = [&](std::optional<Rational> gap, std::vector<std::string>* messages) {
    PipelineOptions o;
    o.input.path = file;
    o.input.contact_gap = gap;
    o.table.directions = DirectionSet::axes;
    o.problem.connected = true;
    o.problem.targets = {"a"};
    o.problem.objective.kind = ObjectiveKind::removals;
    Reporter report;
    report.on_message = [&](const std::string& stage, const std::string& text) { messages->push_back(stage + ": " + text); };
    const LoadedProblem loaded = load_problem(o, "", report);
    const SolveResult r = solve_and_validate("exact", {}, *loaded.problem, {});
    std::vector<std::string> order;
    for (const PlanStep& s : r.plan.value().steps) order.push_back(loaded.problem->part_names().at(s.part));
    return order;
  };
  std::vector<std::string> without, with;
  EXPECT_EQ(plan(std::nullopt, &without), (std::vector<std::string>{"a"}));
  EXPECT_EQ(plan(Rational(1, 10), &with), (std::vector<std::string>{"b", "a"}));
  EXPECT_NE(std::find(with.begin(), with.end(), "contacts: 2 part pairs within the contact gap 0.1 count as in contact"), with.end())
      << ::testing::PrintToString(with);
  // Just under the gap drawn: no contact, as without.
  std::vector<std::string> under;
  EXPECT_EQ(plan(Rational(1, 21), &under), (std::vector<std::string>{"a"}));
}

TEST(KeepTogether, OnlyForStepInput) {
  InputOptions o;
  o.path = dataset("box-stack/assembly.yaml");
  o.keep_together = {"stack"};
  EXPECT_NE(input_error_of([&] { load_input(o); }).find("keep_together names subassemblies of a STEP file"), std::string::npos);
}

TEST(ContactGap, OnlyWithConnectedStates) {
  PipelineOptions o;
  o.input.path = dataset("box-stack/assembly.yaml");
  o.input.contact_gap = Rational(1, 10);
  o.table.directions = DirectionSet::axes;
  EXPECT_NE(input_error_of([&] { load_problem(o); }).find("a contact gap applies to connected states"), std::string::npos);
  o.problem.connected = true;
  EXPECT_EQ(input_error_of([&] { load_problem(o); }), "");
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

// An assembly file may name its targets (selective disassembly, as a precedence file may):
// `targets: [b]` plans b's removal only, --targets wins, and a target is never left out.
TEST(AssemblyTargets, TheFilesTargetsAreRemovedAndTheFlagWins) {
  const std::string file = test::write_file("targets.yaml",
                                            "units: mm\nparts:\n"
                                            "  - {name: base, box: [[0, 0, 0], [10, 10, 1]], fixed: true}\n"
                                            "  - {name: a, box: [[2, 2, 1], [8, 8, 2]]}\n"
                                            "  - {name: b, box: [[3, 3, 2], [7, 7, 3]]}\n"
                                            "targets: [a]\n");
  auto steps = [&](std::vector<std::string> targets, std::vector<std::string> exclude) {
    PipelineOptions o;
    o.input.path = file;
    o.input.exclude = std::move(exclude);
    o.table.directions = DirectionSet::axes;
    o.problem.targets = std::move(targets);
    o.problem.objective.kind = ObjectiveKind::removals;
    const LoadedProblem loaded = load_problem(o);
    const SolveResult r = solve_and_validate("exact", {}, *loaded.problem, {});
    std::vector<std::string> order;
    for (const PlanStep& s : r.plan.value().steps) order.push_back(loaded.problem->part_names().at(s.part));
    return order;
  };
  EXPECT_EQ(steps({}, {}), (std::vector<std::string>{"a"}));  // slid out from under b: a alone, not all of them
  EXPECT_EQ(steps({"b"}, {}), (std::vector<std::string>{"b"}));
  EXPECT_NE(input_error_of([&] { steps({}, {"a"}); }).find("cannot exclude 'a': it is a target of the assembly file"), std::string::npos);
  const std::string bad = test::write_file("bad-target.yaml", "units: mm\nparts:\n  - {name: a, box: [[0, 0, 0], [1, 1, 1]]}\ntargets: [z]\n");
  EXPECT_NE(input_error_of([&] { load_assembly(bad); }).find("bad-target.yaml:4: unknown target part 'z'"), std::string::npos);
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

// The centroid as a rational sum over the tetrahedra (origin, a, b, c), term by term: what
// reference_point computed before it summed integers over a common denominator.
std::array<double, 3> centroid_by_rationals(const Part& part, const Rational& scale) {
  Rational weight = 0;
  Vec3 moment{0, 0, 0};
  for (const TriangleMesh& m : part.placed_solids)
    for (const auto& t : m.triangles) {
      const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
      const Rational v = dot(a, cross(b, c));
      weight += v;
      moment = moment + v * (a + b + c);
    }
  const Vec3 point = Rational(1, 4) / weight * moment;
  return {to_double(point.x * scale), to_double(point.y * scale), to_double(point.z * scale)};
}

TEST(ReferencePoint, TheCentroidIsTheRationalSumsExactly) {
  std::mt19937 rng(29);
  std::vector<std::pair<Vec3, Vec3>> boxes;
  Assembly assembly = test::random_boxes(rng, 12, 10, boxes);
  // Denominators that differ by part and by vertex (3, 7, 2^k), and a rotation's worth of mixing.
  const Rational scales[] = {Rational(1, 3), Rational(2, 7), Rational(5, 8), Rational(11, 21)};
  for (size_t p = 0; p < assembly.parts.size(); ++p)
    for (TriangleMesh& m : assembly.parts[p].solids)
      for (size_t i = 0; i < m.vertices.size(); ++i) {
        Vec3& v = m.vertices[i];
        v = Vec3{v.x * scales[p % 4], v.y * scales[(p + i) % 4] + v.x / 9, v.z * scales[(p + 2) % 4]};
      }
  place_geometry(assembly);
  for (const Part& part : assembly.parts) {
    const std::array<double, 3> fast = reference_point(assembly, part, ReferencePoint::centroid);
    EXPECT_EQ(fast, centroid_by_rationals(part, Rational(1, 1000))) << part.name;
  }
}

}  // namespace
}  // namespace apart
