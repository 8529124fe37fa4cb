#include "planning/precedence_problem.h"

#include "core/error.h"

#include <algorithm>

namespace apart {

Problem make_problem(const PrecedenceModel& model, const ProblemOptions& options) {
  const auto& names = model.table->part_names();
  if (names.size() > kMaxPlanningParts)
    throw_input_error(model.source, 0, "planning supports at most 64 parts; this file has " + std::to_string(names.size()));
  auto mask_of = [&](const std::vector<std::string>& list, const std::string& what) {
    Mask m = 0;
    for (const std::string& n : list) {
      auto it = std::find(names.begin(), names.end(), n);
      if (it == names.end()) throw_input_error(model.source, 0, "unknown " + what + " part '" + n + "'");
      m |= Mask(1) << static_cast<size_t>(it - names.begin());
    }
    return m;
  };
  Mask fixed = mask_of(model.fixed, "fixed") | mask_of(options.fixed, "fixed");
  Mask targets = mask_of(options.targets, "target");
  std::vector<std::string> tools = model.tools;
  if (!options.tools_file.empty()) {
    auto file = read_tools_file(options.tools_file);
    for (size_t p = 0; p < names.size(); ++p)
      if (auto tool = tool_from_file(file, names[p])) tools[p] = *tool;
  }
  for (std::string& t : tools)
    if (t.empty()) t = options.objective.start_tool;
  if (targets & fixed) throw_input_error(model.source, 0, "a target part is fixed");
  Problem problem(model.table, options.scope, fixed, targets, options.objective, tools, model.points);
  problem.allow_subassemblies(options.subassemblies);
  return problem;
}

}  // namespace apart
