// Reading back a plan that `apart plan --json` wrote (for exploded views and other tools): each
// step's part, exact direction, optional first move of a two-step move, tool and motion text.
// Every field is checked before it is used; a hand-edited or truncated file gets an InputError
// naming the file and the step, never a JSON library's type error.
#pragma once

#include "core/vector.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace apart {

struct PlanFileStep {
  std::string part;
  std::vector<std::string> moving;  // the parts that leave: {part}, or a subassembly step's members
  Vec3 direction;                 // exact, as written: "(x, y, z)"
  std::optional<Vec3> first_move; // a two-step move's first move (assembly units)
  std::string tool, motion;       // as written; motion defaults to the direction's text
};

struct PlanFile {
  std::vector<PlanFileStep> steps;
  std::vector<std::string> fixed;  // the parts the plan held in place (none in plans written before it)
  // How the plan was made: `input.defaults` (a bare STEP input's) then `input.options` (the
  // options given), by config key with the values as written; empty in plans written before.
  std::vector<std::pair<std::string, std::vector<std::string>>> input_options;
};

PlanFile parse_plan_json(const std::string& text, const std::string& path);
PlanFile read_plan_file(const std::string& path);

}  // namespace apart
