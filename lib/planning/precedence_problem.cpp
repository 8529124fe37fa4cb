#include "planning/precedence_problem.h"

#include "core/error.h"
#include "planning/problem_options.h"

namespace apart {

Problem make_problem(const PrecedenceModel& model, const ProblemOptions& options) {
  const auto& names = model.table->part_names();
  Mask fixed = names_to_mask(names, model.fixed, "fixed", model.source) | names_to_mask(names, options.fixed, "fixed", model.source);
  Mask targets = names_to_mask(names, options.targets.empty() ? model.targets : options.targets, "target", model.source);
  std::vector<std::string> tools = model.tools;
  if (!options.tools_file.empty()) {
    auto file = read_tools_file(options.tools_file);
    for (size_t p = 0; p < names.size(); ++p)
      if (auto tool = tool_from_file(file, names[p])) tools[p] = *tool;
  }
  std::vector<std::string> movable_tools;  // a fixed part's tool is never picked up
  for (size_t p = 0; p < tools.size(); ++p)
    if (!fixed.has(p)) movable_tools.push_back(tools[p]);
  check_start_tool(movable_tools, options.objective, model.source);
  for (std::string& t : tools)
    if (t.empty()) t = options.objective.start_tool;
  if (targets.intersects(fixed)) throw_input_error(model.source, 0, "a target part is fixed");
  Problem problem(model.table, options.scope, fixed, targets, options.objective, tools, model.points);
  problem.allow_subassemblies(options.subassemblies);
  problem.set_fasteners(names_to_mask(names, model.fasteners, "fastener", model.source) |
                        names_to_mask(names, options.fasteners, "fastener", model.source));
  if (options.connected) problem.require_connected(touching_parts(*model.table));  // the file's local relations
  return problem;
}

}  // namespace apart
