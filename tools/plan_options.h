// The planning options shared by `apart plan` and the experiment configs: objective, fixed and
// target parts, tools, scope.
#pragma once

#include "planning/assembly_problem.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace apart::cli {

struct PlanningOptions {
  std::string objective = "costa", reference = "centroid", scope = "global", start = "0,0,0";
  ProblemOptions problem;
};

void add_planning_options(CLI::App& command, PlanningOptions& options);
// Checks the text options and fills options.problem; throws InputError naming `path`.
ProblemOptions resolve_planning_options(const PlanningOptions& options, const std::string& path);

}  // namespace apart::cli
