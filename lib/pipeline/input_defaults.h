// Defaults that fit a bare STEP input (issue 35): a CAD user runs `apart plan FILE.step` with no
// options and expects what the real-CAD walkthrough needed five options for. For a STEP file
// given on its own (not through an assembly file, which states its own settings) and none of
// the options below given, plan and ndbg take: joints inferred (geometry/joints.h), the largest
// part kept as the base (plan), every repair, a clearance of half the tessellation's largest
// chord error, and the CAD directions with the cube's (DirectionSet::cad_and_cube: continuous
// cells do not finish on tessellated CAD yet). Giving any of them takes charge of them all (an
// explicit command line means what it says, as scripts and the paper's figures rely on);
// --strict turns them off. Configs never get them: their settings are their own.
#pragma once

#include "pipeline/options.h"

#include <functional>
#include <string>
#include <vector>

namespace apart {

struct InputDefault {
  std::string key;                  // the option's config key (pipeline/option_schema.h)
  std::vector<std::string> values;  // as the option would be written
  std::string why;                  // for people
};

// The defaults for `path`, none when it is no STEP file or `given` says an option of the set was
// given. `planning`: the command plans (the base is a planning option).
std::vector<InputDefault> bare_step_defaults(const std::string& path, const std::function<bool(const std::string&)>& given,
                                             bool planning);

// The config keys of the set: giving any of them turns the defaults off.
const std::vector<std::string>& bare_step_default_keys();

// Applies them to `options` through the option schema (the clearance as a flag: its value is
// known only once the tessellation is).
void apply_input_defaults(PipelineOptions& options, const std::vector<InputDefault>& defaults);

// One block for people: "defaults for a STEP input: ...; --strict turns them off".
std::string describe_input_defaults(const std::vector<InputDefault>& defaults);

// Half of the chord error, rounded up to two significant digits (0.051417 -> 0.026).
Rational clearance_for_chord_error(double chord_error);

}  // namespace apart
