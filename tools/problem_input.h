// From the command line's (or a config's) input to a planning Problem: an assembly or STEP file
// through the blocking table, or a precedence file straight.
#pragma once

#include "input.h"
#include "table_input.h"

#include "planning/problem.h"
#include "planning/assembly_problem.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace apart::cli {

struct LoadedProblem {
  std::string source;
  std::shared_ptr<const BlockingTable> table;
  std::optional<Problem> problem;
  double table_seconds = 0;
};

// `threaded` annotations are added to an assembly before its table is built (an error names
// `where` for unknown parts); precedence files take none.
LoadedProblem load_problem(const InputOptions& input, const TableOptions& table, const ProblemOptions& options,
                           const std::vector<std::pair<std::string, std::string>>& threaded = {},
                           const std::string& where = "");

}  // namespace apart::cli
