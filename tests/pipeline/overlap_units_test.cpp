// Overlap triage's last class (pipeline/overlap_units.h): parts that interpenetrate with no joint
// to explain it become one unit each, with the exact volume; intended overlaps stay parts; names
// elsewhere follow the unit; and a plan comes out where the refusal stood.
#include "pipeline/overlap_units.h"

#include "geometry/check_assembly.h"
#include "geometry/joints.h"
#include "model/assembly_io.h"
#include "pipeline/pipeline.h"
#include "planning/solver.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

using test::input_error_of;

// a and b interpenetrate (a unit cube of overlap); c touches nothing; d is threaded into c
// through it (an intended overlap: a joint, not a unit). e sits on a.
const char* kFive = R"(units: mm
parts:
  - name: a
    box: [[0, 0, 0], [2, 2, 2]]
  - name: b
    box: [[1, 1, 1], [3, 3, 3]]
  - name: c
    box: [[10, 0, 0], [12, 2, 2]]
  - name: d
    box: [[10.5, 0.5, 1], [11.5, 1.5, 4]]
  - name: e
    box: [[0, 0, 2], [1, 1, 3]]
annotations:
  - {threaded: [d, c]}
  - {threaded: [e, b]}
)";

std::vector<std::string> names(const Assembly& a) {
  std::vector<std::string> out;
  for (const Part& p : a.parts) out.push_back(p.name);
  return out;
}

// A connector whose pins go through a board (named so, a thin plate) leaves along the board's
// normal on the side its body stands; a clip on a part springs off; a plate not named a board,
// or a part not named a clip, stays a unit with what it overlaps.
TEST(OverlapUnits, PinsInABoardAndAClipAreJointsNotUnits) {
  Assembly a = parse_assembly(R"(units: mm
parts:
  - {name: Main PCB, box: [[0, 0, 0], [50, 20, 1.6]]}
  - {name: connector, box: [[10, 5, -0.5], [20, 10, 8]]}
  - {name: buzzer, box: [[30, 5, -6], [36, 10, 0.5]]}
  - {name: heater, box: [[100, 0, 0], [110, 10, 10]]}
  - {name: spring clip, box: [[99.5, 2, 2], [110.5, 8, 8]]}
  - {name: plate, box: [[200, 0, 0], [250, 20, 1.6]]}
  - {name: peg, box: [[210, 5, -0.5], [220, 10, 8]]}
)", "pins.yaml");
  ASSERT_EQ(merge_unexplained_overlaps(a, {}, nullptr), 1u);
  EXPECT_EQ(a.overlap_units[0].parts, (std::vector<std::string>{"plate", "peg"}));
  auto find = [&](const std::string& kind, const std::string& first) {
    for (const Annotation& an : a.annotations)
      if (an.kind == kind && an.first == first) return std::optional<Annotation>(an);
    return std::optional<Annotation>();
  };
  const auto connector = find("fit", "connector"), buzzer = find("fit", "buzzer"), clip = find("clip", "spring clip");
  ASSERT_TRUE(connector && buzzer && clip);
  EXPECT_EQ(connector->second, "Main PCB");
  EXPECT_EQ(*connector->axis, (Vec3{0, 0, 1}));  // its body above the board
  EXPECT_EQ(*buzzer->axis, (Vec3{0, 0, -1}));    // below
  EXPECT_EQ(clip->second, "heater");
  EXPECT_FALSE(clip->axis);
}

TEST(OverlapUnits, AnUnexplainedPairBecomesOneUnitWithItsExactVolume) {
  Assembly a = parse_assembly(kFive, "five.yaml");
  std::vector<std::string> said;
  Reporter report;
  report.on_message = [&](const std::string& stage, const std::string& text) {
    if (stage == "overlaps") said.push_back(text);
  };
  ASSERT_EQ(merge_unexplained_overlaps(a, report, nullptr), 1u);
  EXPECT_EQ(names(a), (std::vector<std::string>{"a+b", "c", "d", "e"})) << "the threaded pair d, c stays two parts";
  ASSERT_EQ(a.overlap_units.size(), 1u);
  EXPECT_EQ(a.overlap_units[0].name, "a+b");
  EXPECT_EQ(a.overlap_units[0].parts, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(a.overlap_units[0].volume(), 1);  // [1,2]^3, exactly
  EXPECT_EQ(a.parts[0].solids.size(), 2u);
  EXPECT_EQ(a.parts[0].placed_solids, a.parts[0].solids) << "in assembly coordinates";
  // e was threaded into b, now into the unit.
  EXPECT_TRUE(std::any_of(a.annotations.begin(), a.annotations.end(),
                          [](const Annotation& n) { return n.kind == "threaded" && n.first == "e" && n.second == "a+b"; }));
  EXPECT_EQ(unit_of(a, "b"), "a+b");
  EXPECT_EQ(unit_of(a, "c"), "c");
  ASSERT_FALSE(said.empty());
  EXPECT_NE(said.front().find("'a' and 'b' (1 mm^3"), std::string::npos) << said.front();
  CheckOptions check;
  check.contacts = false;
  for (const Overlap& o : check_assembly(a, check).overlaps) EXPECT_TRUE(o.intended) << a.parts[o.first].name << " " << a.parts[o.second].name;
}

TEST(OverlapUnits, AChainOfPairsIsOneUnitAndAnAnnotationInsideItIsLeftOut) {
  Assembly a = parse_assembly(R"(units: mm
parts:
  - name: p
    box: [[0, 0, 0], [2, 1, 1]]
  - name: q
    box: [[1, 0, 0], [4, 1, 1]]
  - name: r
    box: [[3, 0, 0], [6, 1, 1]]
  - name: s
    box: [[6, 0, 0], [7, 1, 1]]
targets: [r]
)",
                              "chain.yaml");
  a.annotations.push_back({"fit", "p", "r", 0, Vec3{1, 0, 0}});  // between two parts of one unit: meaningless now
  ASSERT_EQ(merge_unexplained_overlaps(a, {}, nullptr), 1u);
  EXPECT_EQ(names(a), (std::vector<std::string>{"p+q+r", "s"})) << "s only touches r";
  EXPECT_EQ(a.overlap_units[0].volume(), 2);  // p-q and q-r, one each
  EXPECT_TRUE(a.annotations.empty());
  EXPECT_EQ(a.targets, (std::vector<std::string>{"p+q+r"}));
}

// A screw threaded into the base through a plate whose hole is tight: no unit, a second threaded
// joint on the same axis (the plate stays until the screw is out).
TEST(OverlapUnits, AScrewThroughATightHoleClampsThePartInsteadOfJoiningIt) {
  Assembly a = parse_assembly(R"(units: mm
parts:
  - name: base
    box: [[0, 0, 0], [4, 4, 2]]
  - name: plate
    box: [[0, 0, 2], [4, 4, 3]]
  - name: screw
    box: [[1.5, 1.5, 1], [2.5, 2.5, 4]]
annotations:
  - {threaded: [screw, base], axis: [0, 0, 1]}
)",
                              "clamp.yaml");
  std::vector<std::string> said;
  Reporter report;
  report.on_message = [&](const std::string&, const std::string& text) { said.push_back(text); };
  EXPECT_EQ(merge_unexplained_overlaps(a, report, nullptr), 0u);
  EXPECT_EQ(names(a), (std::vector<std::string>{"base", "plate", "screw"}));
  ASSERT_EQ(a.annotations.size(), 2u);
  EXPECT_EQ(a.annotations[1].kind, "threaded");
  EXPECT_EQ(a.annotations[1].first, "screw");
  EXPECT_EQ(a.annotations[1].second, "plate");
  EXPECT_EQ(a.annotations[1].axis, (std::optional<Vec3>(Vec3{0, 0, 1})));
  ASSERT_EQ(said.size(), 1u);
  EXPECT_NE(said[0].find("'screw' (screwed into 'base') passes through 'plate' (1 mm^3"), std::string::npos) << said[0];
  // Without an axis the thread's way out is unknown: the overlap stays unexplained, a unit.
  a = parse_assembly(R"(units: mm
parts:
  - {name: base, box: [[0, 0, 0], [4, 4, 2]]}
  - {name: plate, box: [[0, 0, 2], [4, 4, 3]]}
  - {name: screw, box: [[1.5, 1.5, 1], [2.5, 2.5, 4]]}
annotations:
  - {threaded: [screw, base]}
)",
                     "clamp.yaml");
  EXPECT_EQ(merge_unexplained_overlaps(a, {}, nullptr), 1u);
  EXPECT_EQ(names(a), (std::vector<std::string>{"base", "plate+screw"}));
}

TEST(OverlapUnits, NothingToDoWithoutUnexplainedOverlaps) {
  Assembly a = load_assembly(test::dataset("box-stack/assembly.yaml"));
  const std::vector<std::string> before = names(a);
  EXPECT_EQ(merge_unexplained_overlaps(a, {}, nullptr), 0u);
  EXPECT_EQ(names(a), before);
  EXPECT_TRUE(a.overlap_units.empty());
}

TEST(OverlapUnits, ThePipelinePlansWithTheUnitWhereItRefusedBefore) {
  PipelineOptions o;
  o.input.path = test::write_file("five.yaml", kFive);
  o.table.directions = DirectionSet::cube;
  o.problem.objective.kind = ObjectiveKind::removals;
  EXPECT_NE(input_error_of([&] { load_problem(o); }).find("overlapping part pair"), std::string::npos) << "refused by default";
  o.input.overlaps_as_units = true;
  o.problem.fixed = {"b"};  // a member names its unit
  const LoadedProblem loaded = load_problem(o);
  ASSERT_TRUE(loaded.problem && loaded.assembly);
  EXPECT_EQ(loaded.problem->part_names(), (std::vector<std::string>{"a+b", "c", "d", "e"}));
  const SolveResult exact = solve_and_validate("exact", {}, *loaded.problem, {});
  ASSERT_TRUE(exact.plan);
  std::vector<std::string> order;
  for (const PlanStep& s : exact.plan->steps) order.push_back(loaded.problem->part_names()[s.part]);
  EXPECT_EQ(order.size(), 3u) << "the unit stays as the fixed part; c, d and e leave";
  EXPECT_EQ(std::find(order.begin(), order.end(), "a+b"), order.end());
  EXPECT_LT(std::find(order.begin(), order.end(), "d") - order.begin(), std::find(order.begin(), order.end(), "c") - order.begin())
      << "the screw d before the part c it holds";
  certify_solution(loaded, exact);
}

// A cover x drawn into the fixed frame f (seated: it leaves only along +y) and into the block y
// (an unexplained overlap). As one unit with y, it leaves f only along +y, where the lid g holds
// y: no plan (proven). Read as passing through each other, x lifts off along +y and y slides out
// along +x; the plan is certified on the geometry with the reading applied.
TEST(OverlapUnits, WhereTheUnitsLeaveNoPlanTheOverlapsReadAsPassingThroughDo) {
  PipelineOptions o;
  o.input.path = test::write_file("cover.yaml", R"(units: mm
parts:
  - {name: f, box: [[0, 0, 0], [10, 10, 10]]}
  - {name: y, box: [[10, 0, 0], [20, 10, 10]]}
  - {name: x, box: [[-5, 8, 0], [15, 12, 10]]}
  - {name: g, box: [[15, 10, 0], [25, 12, 10]]}
annotations:
  - {fit: [x, f], axis: [0, 1, 0]}
)");
  o.table.directions = DirectionSet::axes;
  o.problem.objective.kind = ObjectiveKind::removals;
  o.problem.fixed = {"f", "g"};
  o.input.overlaps_as_units = true;
  const LoadedProblem units = load_problem(o);
  EXPECT_EQ(units.problem->part_names(), (std::vector<std::string>{"f", "y+x", "g"}));
  const SolveResult none = solve_and_validate("exact", {}, *units.problem, {});
  EXPECT_FALSE(none.plan);
  EXPECT_TRUE(none.stats.proven_optimal);
  certify_solution(units, none);

  o.input.overlaps_as_units = false;
  o.input.overlaps_pass = true;
  const LoadedProblem passing = load_problem(o);
  EXPECT_EQ(passing.problem->part_names(), (std::vector<std::string>{"f", "y", "x", "g"}));
  ASSERT_EQ(passing.assembly->passing_overlaps.size(), 1u);
  EXPECT_EQ(passing.assembly->passing_overlaps[0].volume, 5 * 2 * 10) << "exact";
  for (size_t c = 0; c < passing.table->cell_count(); ++c)
    for (Scope scope : {Scope::global, Scope::local}) {
      EXPECT_FALSE(passing.table->blocks(2, 1, c, scope)) << "x never blocks y, cell " << c;
      EXPECT_FALSE(passing.table->blocks(1, 2, c, scope)) << "y never blocks x, cell " << c;
      EXPECT_TRUE(passing.table->blocks(0, 2, c, scope) == (passing.table->cells()[c].representative != Vec3{0, 1, 0}))
          << "the frame holds x but along its fit's axis, cell " << c;
    }
  const SolveResult plan = solve_and_validate("exact", {}, *passing.problem, {});
  ASSERT_TRUE(plan.plan);
  ASSERT_EQ(plan.plan->steps.size(), 2u);
  for (const PlanStep& s : plan.plan->steps) {
    const std::string& part = passing.problem->part_names()[s.part];
    const Vec3 along = passing.table->cells()[s.cell].representative;
    EXPECT_EQ(along, part == "x" ? (Vec3{0, 1, 0}) : (Vec3{1, 0, 0})) << part;
  }
  certify_solution(passing, plan);
  o.input.overlaps_pass = false;  // refused, as by default
  EXPECT_NE(input_error_of([&] { load_problem(o); }).find("overlapping part pair"), std::string::npos);
}

// A unit is no fastener, whatever its members are named: inspect infers the joints again on the
// assembly as planned, and a unit "M3 screw+block" must not read as a screw with no partner.
TEST(OverlapUnits, AUnitIsNoFastenerWhateverItsMembersAreNamed) {
  Assembly a = parse_assembly(R"(units: mm
parts:
  - {name: M3 screw, box: [[0, 0, 0], [2, 2, 10]]}
  - {name: block, box: [[1, 1, 1], [5, 5, 5]]}
  - {name: plate, box: [[20, 0, 0], [30, 10, 2]]}
)", "unit-screw.yaml");
  ASSERT_EQ(merge_unexplained_overlaps(a, {}, nullptr), 1u);
  ASSERT_EQ(a.parts[0].name, "M3 screw+block");
  CheckOptions check;
  check.contacts = false;
  const JointInference joints = infer_joints(a, check_assembly(a, check));
  EXPECT_TRUE(joints.joints.empty());
  EXPECT_TRUE(joints.unpaired.empty()) << joints.unpaired.front();
}

// With units on the mesh engine the table comes from one run on the passing reading, its rows
// merged (blocking/table_merge.h): it must be the table the engine builds on the units
// themselves, cell by cell, both scopes; and the passing reading's table the one it builds there.
TEST(OverlapUnits, TheUnitsTableFromThePassingReadingsRunIsTheUnitsOwn) {
  for (const char* text : {kFive, R"(units: mm
parts:
  - {name: f, box: [[0, 0, 0], [10, 10, 10]]}
  - {name: y, box: [[10, 0, 0], [20, 10, 10]]}
  - {name: x, box: [[-5, 8, 0], [15, 12, 10]]}
  - {name: g, box: [[15, 10, 0], [25, 12, 10]]}
  - {name: z, box: [[18, 2, 2], [22, 4, 4]]}
annotations:
  - {fit: [x, f], axis: [0, 1, 0]}
  - {threaded: [z, y], axis: [1, 0, 0]}
)"}) {
    PipelineOptions o;
    o.input.path = test::write_file("merged.yaml", text);
    o.input.overlaps_as_units = true;
    for (DirectionSet set : {DirectionSet::axes, DirectionSet::cube}) {
      o.table.directions = set;
      const LoadedProblem loaded = load_problem(o);
      ASSERT_TRUE(loaded.passing) << "units on the mesh engine keep the passing reading";
      ASSERT_FALSE(loaded.assembly->overlap_units.empty());
      const BlockingTable own = build_table(*loaded.assembly, o.table, "merged.yaml");
      EXPECT_TRUE(*loaded.table == own) << "the merged rows are the units' own table";
      const BlockingTable passing = build_table(loaded.passing->assembly, o.table, "merged.yaml");
      EXPECT_TRUE(*loaded.passing->table == passing);
      EXPECT_FALSE(loaded.passing->assembly.passing_overlaps.empty());
      const LoadedProblem again = passing_problem(loaded, o);
      EXPECT_EQ(again.problem->part_count(), loaded.passing->assembly.parts.size());
      PipelineOptions fixing = o;
      fixing.problem.fixed = {loaded.assembly->overlap_units[0].name};
      const LoadedProblem fixed = passing_problem(loaded, fixing);
      EXPECT_EQ(fixed.problem->fixed().count(), loaded.assembly->overlap_units[0].parts.size()) << "the unit's name: its parts";
    }
  }
}

}  // namespace
}  // namespace apart
