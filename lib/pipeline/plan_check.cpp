#include "pipeline/plan_check.h"

#include "blocking/mesh_table.h"
#include "blocking/part_set.h"
#include "core/error.h"
#include "pipeline/pipeline.h"

#include <set>

namespace apart {

void check_plan_file(const Assembly& assembly, const PlanFile& plan, const std::string& plan_path, const Reporter& report) {
  const std::string where = " of " + assembly.source;
  std::vector<std::vector<size_t>> part_of(plan.steps.size());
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
    for (const std::string& name : step.moving) {  // the part, or each part of a subassembly step
      std::optional<size_t> index = assembly.find(name);
      if (!index) throw_input_error(plan_path, 0, at + ": no part '" + name + "' in " + assembly.source + " (was the plan made for another assembly?)");
      if (!gone.insert(*index).second) throw_input_error(plan_path, 0, at + ": '" + name + "' was removed before");
      if (assembly.parts[*index].fixed) throw_input_error(plan_path, 0, at + ": '" + name + "' is fixed in " + assembly.source);
      if (held.count(*index)) throw_input_error(plan_path, 0, at + ": '" + name + "' is one of the plan's own fixed parts");
      part_of[k].push_back(*index);
    }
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
                       " recorded in the plan under input.options, e.g. `repair: all` `clearance: 0.2`)");
    }
  }();
  PartSet remaining = all_parts(table.part_count());
  for (size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanFileStep& step = plan.steps[k];
    if (!step.first_move) {
      const Vec3 d = primitive(step.direction);
      size_t cell = 0;
      while (cell < table.cell_count() && primitive(table.cells()[cell].representative) != d) ++cell;
      if (cell == table.cell_count()) throw std::logic_error("check_plan_file: a plan direction has no cell");
      PartSet in_the_way = PartSet(table.part_count());
      for (size_t p : part_of[k]) in_the_way |= table.blockers(p, cell, Scope::global) & remaining;
      for (size_t p : part_of[k]) in_the_way.reset(p);  // a subassembly moves as one
      if (in_the_way.any())
        throw_input_error(plan_path, 0, "step " + std::to_string(k + 1) + ": '" + step.part + "' cannot leave along " + direction_text(d) + where +
                                            ": " + to_string(in_the_way, table.part_names()) +
                                            " still in its way (was the plan made with other options, `exclude` say?)");
    }
    for (size_t p : part_of[k]) remaining.reset(p);
  }
}

Certificate certify_plan(const Assembly& assembly, const Problem& problem, const Plan& plan, bool from_mesh_engine, const Mask* start) {
  Certificate out;
  const BlockingTable& table = problem.table();
  if (from_mesh_engine || plan.steps.empty() || !certifiable(assembly, table)) return out;
  for (const PlanStep& step : plan.steps)
    if (table.cells()[step.cell].two_step()) return out;
  std::vector<Vec3> directions;
  for (const PlanStep& step : plan.steps)
    if (std::find(directions.begin(), directions.end(), step.direction) == directions.end()) directions.push_back(step.direction);
  const BlockingTable mesh = build_mesh_table(assembly, directions);
  PartSet remaining = all_parts(table.part_count());
  if (start) {
    remaining = PartSet(table.part_count());
    for (size_t p : parts_of(*start)) remaining.set(p);
  }
  for (size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanStep& step = plan.steps[k];
    PartSet moving(table.part_count());
    if (step.moving.empty()) moving.set(step.part);
    else
      for (size_t p = step.moving.first(); p != Mask::npos; p = step.moving.next(p)) moving.set(p);
    const size_t d = static_cast<size_t>(std::find(directions.begin(), directions.end(), step.direction) - directions.begin());
    const PartSet rest = remaining - moving;
    for (size_t p = moving.find_first(); p != PartSet::npos; p = moving.find_next(p)) {
      const PartSet in_the_way = mesh.blockers(p, d, Scope::global) & rest;
      if (in_the_way.any())
        throw CertificationError("certificate failed for the plan's step " + std::to_string(k + 1) + " (" + problem.step_name(step.choice()) +
                                 " along " + direction_text(step.direction, assembly.dimension) + ", cell " + std::to_string(step.cell) +
                                 "): the mesh engine finds '" + table.part_names()[p] + "' blocked by " + to_string(in_the_way, table.part_names()) +
                                 " there, the table let it go. This is a bug in apart; no plan is given.");
    }
    remaining -= moving;
  }
  out.cells = directions.size();
  return out;
}

}  // namespace apart
