// The defaults for a bare STEP input (pipeline/input_defaults.h): which inputs get them, that any
// option of the set turns them all off, how they land in the options, and the clearance rule.
#include "pipeline/input_defaults.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

std::vector<std::string> keys(const std::vector<InputDefault>& defaults) {
  std::vector<std::string> out;
  for (const InputDefault& d : defaults) out.push_back(d.key);
  return out;
}

TEST(InputDefaults, ABareStepFileGetsTheSetAndNothingElseDoes) {
  auto none = [](const std::string&) { return false; };
  EXPECT_EQ(keys(bare_step_defaults("x/Model.STEP", none, true)),
            (std::vector<std::string>{"joints", "base", "repair", "clearance", "directions", "overlaps", "inserts", "connected", "contact_gap"}));
  EXPECT_EQ(keys(bare_step_defaults("model.stp", none, false)),
            (std::vector<std::string>{"joints", "repair", "clearance", "directions", "overlaps", "inserts"}))
      << "no base and no connected states where nothing is planned";
  EXPECT_EQ(keys(bare_step_defaults("model.stp", none, true, /*keeps_connected=*/false)),
            (std::vector<std::string>{"joints", "base", "repair", "clearance", "directions", "overlaps", "inserts"}))
      << "no connected states for a solver that cannot keep them";
  for (const char* itself : {"inserts", "connected", "contact_gap"}) {
    std::vector<std::string> rest = {"joints", "base", "repair", "clearance", "directions", "overlaps", "inserts", "connected", "contact_gap"};
    std::erase(rest, std::string(itself));
    EXPECT_EQ(keys(bare_step_defaults("model.stp", [&](const std::string& k) { return k == itself; }, true)), rest)
        << "`" << itself << "` given takes charge of itself only";
  }
  for (const char* other : {"assembly.yaml", "meshes/", "precedence.yaml", "model.step.yaml"})
    EXPECT_TRUE(bare_step_defaults(other, none, true).empty()) << other << " states its own settings";
  for (const std::string& key : bare_step_default_keys())
    EXPECT_TRUE(bare_step_defaults("model.step", [&](const std::string& k) { return k == key; }, true).empty())
        << "giving " << key << " takes charge of them all";
}

TEST(InputDefaults, AppliedThroughTheOptionSchema) {
  PipelineOptions o;
  apply_input_defaults(o, bare_step_defaults("model.step", [](const std::string&) { return false; }, true));
  EXPECT_TRUE(o.input.infer_joints);
  EXPECT_EQ(o.input.repair, (std::vector<std::string>{"all"}));
  EXPECT_TRUE(o.input.clearance_from_chord_error);
  EXPECT_FALSE(o.input.clearance) << "known once the tessellation is";
  EXPECT_EQ(o.table.directions, DirectionSet::cad_and_cube);
  EXPECT_TRUE(o.problem.auto_base);
  EXPECT_TRUE(o.input.overlaps_as_units);
  EXPECT_TRUE(o.input.inserts_stay);
  EXPECT_TRUE(o.problem.connected);
  EXPECT_TRUE(o.input.contact_gap_from_chord_error);
  EXPECT_FALSE(o.input.contact_gap) << "known once the clearance is";
  EXPECT_NE(describe_input_defaults(bare_step_defaults("m.step", [](const std::string&) { return false; }, true)).find("`strict`"),
            std::string::npos);
}

TEST(InputDefaults, TheClearanceIsHalfTheChordErrorRoundedUpToTwoDigits) {
  EXPECT_EQ(clearance_for_chord_error(0.051417), parse_rational("0.026"));  // as1
  EXPECT_EQ(clearance_for_chord_error(0.136615), parse_rational("0.069"));  // the DIN mount
  EXPECT_EQ(clearance_for_chord_error(0.89089), parse_rational("0.45"));    // the starter motor at 0.5 mm
  EXPECT_EQ(clearance_for_chord_error(0.052), parse_rational("0.026")) << "exactly two digits stay";
  EXPECT_EQ(clearance_for_chord_error(30), 15);
  EXPECT_EQ(clearance_for_chord_error(0), 0);
  for (double e : {1e-7, 3.3e-3, 0.77, 12.5}) EXPECT_GE(to_double(clearance_for_chord_error(e)), e / 2) << e;
}

}  // namespace
}  // namespace apart
