// The plan report is the library's: the plan, how it was made (to make it again) and its text.
#include "core/input_file.h"
#include "core/stable_hash.h"
#include "reports/plan_document.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <sstream>

namespace apart {
namespace {

TEST(PlanDocument, HoldsThePlanAndHowItWasMade) {
  PipelineOptions o;
  o.input.path = test::dataset("box-stack/assembly.yaml");
  o.table.directions = DirectionSet::axes;
  const LoadedProblem loaded = load_problem(o);
  const SolveResult result = solve_and_validate("exact", {}, *loaded.problem, {});
  PlanProvenance how;
  how.path = o.input.path;
  how.given = {{"directions", {"axes"}}, {"solver", {"exact"}}};
  how.solver = "exact";
  const nlohmann::json plain = plan_document_json(planned_input(loaded), result, how);
  EXPECT_EQ(plain["plan"]["steps"].size(), 3u);
  EXPECT_EQ(plain["solver"], "exact");
  EXPECT_EQ(plain["objective"], "costa");
  const std::string bytes = read_input_file(o.input.path, "input file");
  EXPECT_EQ(plain["input"]["file"], o.input.path);
  EXPECT_EQ(plain["input"]["bytes"], bytes.size());
  EXPECT_EQ(plain["input"]["fnv1a64"], stable_hash(bytes));  // a changed file reads as changed
  EXPECT_EQ(plain["input"]["options"]["directions"], nlohmann::json({"axes"}));
  EXPECT_FALSE(plain["input"].contains("defaults"));
  EXPECT_FALSE(plain.contains("units") || plain.contains("note"));
  // The defaults a bare STEP input took are recorded apart from what was given.
  how.defaults = {{"joints", {"inferred"}, "joints inferred"}};
  how.default_time_limit = 15;
  how.default_params = {"tool_bound=1"};
  how.note = "a note";
  const nlohmann::json with = plan_document_json(planned_input(loaded), result, how);
  EXPECT_EQ(with["input"]["defaults"]["joints"], nlohmann::json({"inferred"}));
  EXPECT_EQ(with["input"]["defaults"]["time_limit"], nlohmann::json({"15"}));
  EXPECT_EQ(with["input"]["defaults"]["params"], nlohmann::json({"tool_bound=1"}));
  EXPECT_EQ(with["note"], "a note");
  std::ostringstream text;
  print_plan_document(text, planned_input(loaded), result, how);
  EXPECT_EQ(text.str().rfind("plan for " + loaded.source + ": solver exact, objective costa, 4 parts, 6 directions\n\n", 0), 0u);
  EXPECT_NE(text.str().find("total cost"), std::string::npos);
}

}  // namespace
}  // namespace apart
