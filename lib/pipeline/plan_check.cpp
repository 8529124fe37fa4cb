#include "pipeline/plan_check.h"

#include "blocking/part_set.h"
#include "core/error.h"
#include "pipeline/pipeline.h"

#include <set>

namespace apart {

void check_plan_file(const Assembly& assembly, const PlanFile& plan, const std::string& plan_path, const Reporter& report) {
  const std::string where = " of " + assembly.source;
  std::vector<size_t> part_of(plan.steps.size());
  std::set<size_t> gone;
  std::vector<Vec3> directions;
  std::set<size_t> held;  // what the plan held in place: named in the assembly, and never moved
  for (const std::string& name : plan.fixed) {
    std::optional<size_t> index = assembly.find(name);
    if (!index) throw_input_error(plan_path, 0, "fixed part '" + name + "' is not in " + assembly.source + " (was the plan made for another assembly?)");
    held.insert(*index);
  }
  for (size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanFileStep& step = plan.steps[k];
    const std::string at = "step " + std::to_string(k + 1);
    std::optional<size_t> index = assembly.find(step.part);
    if (!index) throw_input_error(plan_path, 0, at + ": no part '" + step.part + "' in " + assembly.source + " (was the plan made for another assembly?)");
    if (!gone.insert(*index).second) throw_input_error(plan_path, 0, at + ": '" + step.part + "' was removed before");
    if (assembly.parts[*index].fixed) throw_input_error(plan_path, 0, at + ": '" + step.part + "' is fixed in " + assembly.source);
    if (held.count(*index)) throw_input_error(plan_path, 0, at + ": '" + step.part + "' is one of the plan's own fixed parts");
    part_of[k] = *index;
    if (!step.first_move) {
      const Vec3 d = primitive(step.direction);
      if (std::find(directions.begin(), directions.end(), d) == directions.end()) directions.push_back(d);
    }
  }
  if (directions.empty() || assembly.parts.size() < 2) return;
  TableOptions options;
  options.directions = DirectionSet::given;
  options.given = directions;
  BlockingTable table = [&] {
    try {
      return build_table(assembly, options, plan_path, report);
    } catch (const InputError& e) {  // defective solids: most often the plan was made with repairs or a clearance
      throw InputError(std::string(e.what()) + "\n(checking the plan needs the assembly it was made on: give the options it was made with," +
                       " recorded in the plan under input.options, e.g. --repair all --clearance 0.2)");
    }
  }();
  PartSet remaining = all_parts(table.part_count());
  for (size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanFileStep& step = plan.steps[k];
    const size_t p = part_of[k];
    if (!step.first_move) {
      const Vec3 d = primitive(step.direction);
      size_t cell = 0;
      while (cell < table.cell_count() && primitive(table.cells()[cell].representative) != d) ++cell;
      if (cell == table.cell_count()) throw std::logic_error("check_plan_file: a plan direction has no cell");
      PartSet in_the_way = table.blockers(p, cell, Scope::global) & remaining;
      in_the_way.reset(p);
      if (in_the_way.any())
        throw_input_error(plan_path, 0, "step " + std::to_string(k + 1) + ": '" + step.part + "' cannot leave along " + direction_text(d) + where +
                                            ": " + to_string(in_the_way, table.part_names()) +
                                            " still in its way (was the plan made with other options, --exclude say?)");
    }
    remaining.reset(p);
  }
}

}  // namespace apart
