// Inserts left in their host (pipeline/seated_inserts.h): the insert's solids join the host's, a
// screw threaded into the insert holds the host, the plan has no step for the insert, an insert
// seated only by its overlap (no axis) needs none, and `inserts: remove` plans as before.
#include "pipeline/seated_inserts.h"

#include "model/assembly_io.h"
#include "pipeline/pipeline.h"
#include "planning/solver.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

using test::input_error_of;

// A plate with an insert pressed into its top (their overlap is the insert's knurl) and a screw
// in the insert; the screw's shank runs on into the plate below the insert (modelled in its hole).
// A cover beside them on the plate lifts off whenever.
const char* kPlate = R"(units: mm
parts:
  - {name: plate, box: [[0, 0, 0], [20, 20, 5]]}
  - {name: M3 heat-set insert, box: [[8, 8, 2], [12, 12, 5]]}
  - {name: M3 screw, box: [[9, 9, 1], [11, 11, 9]]}
  - {name: cover, box: [[14, 0, 5], [20, 20, 7]]}
annotations:
  - {fit: [M3 heat-set insert, plate], axis: [0, 0, 1]}
  - {threaded: [M3 screw, M3 heat-set insert], axis: [0, 0, 1]}
  - {threaded: [M3 screw, plate], axis: [0, 0, 1]}
)";

std::vector<std::string> step_names(const LoadedProblem& loaded, const Plan& plan) {
  std::vector<std::string> out;
  for (const PlanStep& s : plan.steps) out.push_back(loaded.problem->part_names()[s.part]);
  return out;
}

TEST(SeatedInserts, AnInsertStaysInItsHostAndItsScrewHoldsTheHost) {
  PipelineOptions o;
  o.input.path = test::write_file("insert-plate.yaml", kPlate);
  o.table.directions = DirectionSet::cube;
  o.problem.objective.kind = ObjectiveKind::removals;
  o.problem.fixed = {"plate"};
  o.input.inserts_stay = true;
  const LoadedProblem stay = load_problem(o);
  ASSERT_TRUE(stay.problem && stay.assembly);
  EXPECT_EQ(stay.problem->part_names(), (std::vector<std::string>{"plate", "M3 screw", "cover"}));
  const Part& plate = stay.assembly->parts[*stay.assembly->find("plate")];
  EXPECT_EQ(plate.placed_solids.size(), 2u) << "the insert's solid is the plate's";
  ASSERT_EQ(stay.assembly->seated_inserts.size(), 1u);
  EXPECT_EQ(stay.assembly->seated_inserts[0].insert, "M3 heat-set insert");
  EXPECT_EQ(stay.assembly->seated_inserts[0].host, "plate");
  for (const Annotation& a : stay.assembly->annotations) {
    EXPECT_NE(a.first, "M3 heat-set insert") << "no annotation names the insert any more";
    EXPECT_NE(a.second, "M3 heat-set insert");
  }
  const SolveResult exact = solve_and_validate("exact", {}, *stay.problem, {});
  ASSERT_TRUE(exact.plan);
  std::vector<std::string> steps = step_names(stay, *exact.plan);
  std::sort(steps.begin(), steps.end());
  EXPECT_EQ(steps, (std::vector<std::string>{"M3 screw", "cover"})) << "the insert is left in the plate";
  certify_solution(stay, exact);

  o.input.inserts_stay = false;  // as before: the insert is a part, heated out after its screw
  const LoadedProblem removed = load_problem(o);
  EXPECT_EQ(removed.problem->part_names().size(), 4u);
  const SolveResult again = solve_and_validate("exact", {}, *removed.problem, {});
  ASSERT_TRUE(again.plan);
  const std::vector<std::string> order = step_names(removed, *again.plan);
  ASSERT_EQ(order.size(), 3u);
  EXPECT_LT(std::find(order.begin(), order.end(), "M3 screw"), std::find(order.begin(), order.end(), "M3 heat-set insert"));
  EXPECT_TRUE(removed.assembly->seated_inserts.empty());
}

// Seated by its overlap alone (a mesh gives no cylinder, so no axis): the fit cannot be applied
// and the overlap stays unexplained, refused; left in its host it needs no axis.
TEST(SeatedInserts, AnInsertSeatedByItsOverlapNeedsNoAxis) {
  PipelineOptions o;
  o.input.path = test::write_file("insert-overlap.yaml", R"(units: mm
parts:
  - {name: bracket, box: [[0, 0, 0], [20, 20, 5]]}
  - {name: threaded insert-1, box: [[8, 8, 2], [12, 12, 6]]}
  - {name: cap, box: [[30, 0, 0], [32, 2, 2]]}
)");
  o.table.directions = DirectionSet::cube;
  o.problem.objective.kind = ObjectiveKind::removals;
  o.input.infer_joints = true;
  EXPECT_NE(input_error_of([&] { load_problem(o); }).find("overlapping part pair"), std::string::npos)
      << "planned out, the insert's overlap has no axis to leave along";
  o.input.inserts_stay = true;
  std::vector<std::string> said;
  Reporter report;
  report.on_message = [&](const std::string& stage, const std::string& text) {
    if (stage == "inserts" && text.find(" stays in ") != std::string::npos) said.push_back(text);
  };
  const LoadedProblem stay = load_problem(o, "", report);
  ASSERT_TRUE(stay.problem);
  EXPECT_EQ(stay.problem->part_names(), (std::vector<std::string>{"bracket", "cap"}));
  ASSERT_EQ(stay.assembly->seated_inserts.size(), 1u);
  EXPECT_EQ(stay.assembly->seated_inserts[0].overlap, 48) << "4 x 4 x 3 mm^3, exact";
  ASSERT_EQ(said.size(), 1u);
  EXPECT_NE(said[0].find("'threaded insert-1' stays in 'bracket' ('threaded insert-1' is named an insert and overlaps 'bracket'"),
            std::string::npos)
      << said[0];
}

}  // namespace
}  // namespace apart
