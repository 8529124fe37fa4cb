#include "plan_options.h"

#include "core/error.h"

#include <sstream>

namespace apart::cli {

void add_planning_options(CLI::App& command, PlanningOptions& o) {
  command.add_option("--objective", o.objective, std::string("what to minimise: ") + objective_names())->capture_default_str();
  command.add_option("--targets", o.problem.targets, "selective disassembly: remove these parts (comma separated)")->delimiter(',');
  command.add_option("--fixed", o.problem.fixed, "parts that stay (besides those marked fixed)")->delimiter(',');
  command.add_option("--fasteners", o.problem.fasteners, "fasteners: mwp and pie plan without them, then insert them")->delimiter(',');
  command.add_option("--tools", o.problem.tools_file, "tools file: 'Name -> Tool' lines (Costa's PartsTools format)");
  command.add_option("--penalty", o.problem.objective.tool_change_penalty, "cost of one tool change (costa objective)")
      ->capture_default_str();
  command.add_option("--start", o.start, "start point of the end effector, metres 'x,y,z'")->capture_default_str();
  command.add_option("--start-tool", o.problem.objective.start_tool, "tool in hand at the start")->capture_default_str();
  command.add_option("--reference", o.reference, "part reference point: centroid, bbox-centre, origin")->capture_default_str();
  command.add_flag("--subassemblies", o.problem.subassemblies, "steps may remove a subassembly that leaves in one piece");
  command.add_option("--scope", o.scope, "blocking: global (translation to infinity) or local (infinitesimal)")->capture_default_str();
}

ProblemOptions resolve_planning_options(const PlanningOptions& o, const std::string& path) {
  ProblemOptions p = o.problem;
  auto kind = parse_objective(o.objective);
  if (!kind) throw_input_error(path, 0, "unknown objective '" + o.objective + "' (valid: " + objective_names() + ")");
  p.objective.kind = *kind;
  auto reference = parse_reference(o.reference);
  if (!reference) throw_input_error(path, 0, "unknown reference point '" + o.reference + "' (valid: centroid, bbox-centre, origin)");
  p.objective.reference = *reference;
  if (o.scope != "global" && o.scope != "local") throw_input_error(path, 0, "unknown scope '" + o.scope + "' (global or local)");
  p.scope = o.scope == "global" ? Scope::global : Scope::local;
  std::istringstream in(o.start);
  std::string x, y, z;
  if (!std::getline(in, x, ',') || !std::getline(in, y, ',') || !std::getline(in, z) )
    throw_input_error(path, 0, "start point needs 'x,y,z', got '" + o.start + "'");
  try {
    p.objective.start = {std::stod(x), std::stod(y), std::stod(z)};
  } catch (const std::exception&) {
    throw_input_error(path, 0, "start point needs numbers, got '" + o.start + "'");
  }
  if (p.objective.tool_change_penalty < 0) throw_input_error(path, 0, "the tool change penalty must not be negative");
  return p;
}

}  // namespace apart::cli
