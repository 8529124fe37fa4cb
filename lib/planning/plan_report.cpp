#include "planning/plan_report.h"

#include "planning/json_values.h"
#include "planning/floating_why_not.h"
#include "planning/why_not.h"

#include <iomanip>
#include <sstream>

namespace apart {

std::string sequence_text(const Problem& problem, const Plan& plan) {
  std::string out;
  for (const PlanStep& s : plan.steps) out += (out.empty() ? "" : ", ") + problem.step_name(s.choice());
  return out;
}

// A step's motion: its direction, or "first move, then direction" for a two-step move.
std::string motion_text(const Problem& problem, const PlanStep& s) {
  const DirectionCell& cell = problem.table().cells()[s.cell];
  // The first move is a displacement (assembly units), exact; the directions are for reading.
  return cell.two_step() ? "by " + to_string(cell.first_move) + ", then " + direction_text(s.direction) : direction_text(s.direction);
}

nlohmann::json stats_json(const Stats& s) {
  nlohmann::json out = {{"nodes_expanded", s.nodes_expanded}, {"branches_pruned", s.branches_pruned},
          {"solutions_found", s.solutions_found}, {"feasibility_tests", s.feasibility_tests},
          {"seconds_to_first", s.seconds_to_first}, {"seconds_to_best", s.seconds_to_best},
          {"seconds", s.seconds}, {"proven_optimal", s.proven_optimal}, {"stopped_by", stop_reason_name(s.stopped_by)}};
  if (s.lower_bound) out["lower_bound"] = *s.lower_bound;
  for (const auto& [name, value] : s.counters) out[name] = value;
  return out;
}

nlohmann::json plan_json(const Problem& problem, const SolveResult& result) {
  nlohmann::json out;
  out["schema"] = kPlanSchema;
  out["stats"] = stats_json(result.stats);
  nlohmann::json fixed = nlohmann::json::array();  // the parts the plan holds (the base): they never move
  for (size_t p = 0; p < problem.part_count(); ++p)
    if (problem.fixed().has(p)) fixed.push_back(problem.part_names()[p]);
  out["fixed"] = fixed;
  if (!result.plan) {
    out["plan"] = nullptr;
    nlohmann::json stuck = nlohmann::json::array();
    Mask never = problem.never_removable();
    for (size_t p = 0; p < problem.part_count(); ++p)
      if (never.has(p)) stuck.push_back(problem.part_names()[p]);
    out["never_removable"] = stuck;
    if (never) out["why_not"] = why_not_json(problem, why_not(problem));
    else if (problem.connected_required() && result.stats.proven_optimal)
      if (auto end = floating_dead_end(problem)) out["why_not_connected"] = floating_dead_end_json(problem, *end);
    return out;
  }
  const Plan& plan = *result.plan;
  nlohmann::json steps = nlohmann::json::array();
  for (const PlanStep& s : plan.steps) {
    nlohmann::json step{{"part", problem.step_name(s.choice())}, {"tool", problem.step_tool(s.choice())},
                        {"motion", motion_text(problem, s)}, {"cost", s.cost}, {"travel_m", s.travel}, {"tool_change", s.tool_change}};
    nlohmann::json moving = nlohmann::json::array();  // the parts that move: the part, or a subassembly's parts
    if (s.moving.empty()) moving.push_back(problem.part_names()[s.part]);
    for (size_t p = s.moving.first(); p != Mask::npos; p = s.moving.next(p)) moving.push_back(problem.part_names()[p]);  // not every part a step
    step["moving"] = moving;
    put_vector(step, "direction", s.direction);
    const DirectionCell& cell = problem.table().cells()[s.cell];
    if (cell.two_step()) put_vector(step, "first_move", cell.first_move);  // a two-step move: this, then `direction`
    steps.push_back(step);
  }
  out["plan"] = {{"cost", plan.cost}, {"travel_m", plan.travel}, {"tool_changes", plan.tool_changes}, {"steps", steps}};
  nlohmann::json assembly = nlohmann::json::array();
  for (auto it = plan.steps.rbegin(); it != plan.steps.rend(); ++it) assembly.push_back(problem.step_name(it->choice()));
  out["assembly_sequence"] = assembly;
  return out;
}

void print_plan(std::ostream& out, const Problem& problem, const SolveResult& result) {
  const Stats& st = result.stats;
  if (!result.plan) {
    Mask stuck = problem.never_removable();
    if (stuck) {
      out << "no plan: " << mask_to_string(stuck, problem.part_names())
          << " can never leave, even after every part that can has been removed\n";
      for (const std::string& line : why_not_lines(problem, why_not(problem))) out << "  " << line << "\n";
    } else if (problem.connected_required() && st.proven_optimal) {
      out << "no plan keeps every state connected (each part could leave, but some step always leaves parts floating)\n";
      if (auto end = floating_dead_end(problem))
        for (const std::string& line : floating_dead_end_lines(problem, *end)) out << "  " << line << "\n";
    } else
      out << (st.proven_optimal ? "no plan found\n" : std::string("no plan found within the budget (") + stop_reason_name(st.stopped_by) + ")\n");
  } else {
    const Plan& plan = *result.plan;
    size_t name_width = 4, tool_width = 4;
    for (const PlanStep& s : plan.steps) {
      name_width = std::max(name_width, problem.step_name(s.choice()).size());
      tool_width = std::max(tool_width, problem.step_tool(s.choice()).size());
    }
    out << std::left << std::setw(5) << "step" << "  " << std::setw(static_cast<int>(name_width)) << "part" << "  "
        << std::setw(static_cast<int>(tool_width)) << "tool" << "  " << std::setw(22) << "direction" << std::right << std::setw(10)
        << "travel m" << std::setw(10) << "cost" << "\n";
    for (size_t i = 0; i < plan.steps.size(); ++i) {
      const PlanStep& s = plan.steps[i];
      const StepChoice c = s.choice();
      out << std::left << std::setw(5) << i + 1 << "  " << std::setw(static_cast<int>(name_width)) << problem.step_name(c)
          << "  " << std::setw(static_cast<int>(tool_width)) << problem.step_tool(c) << "  " << std::setw(22)
          << motion_text(problem, s) << std::right << std::fixed << std::setprecision(3) << std::setw(10) << s.travel
          << std::setw(10) << s.cost << (s.tool_change ? "  tool change" : "") << "\n"
          << std::defaultfloat;
    }
    out << std::fixed << std::setprecision(3) << "total cost " << plan.cost << ", travel " << plan.travel << " m, "
        << plan.tool_changes << " tool changes\n" << std::defaultfloat;
    std::string reversed;
    for (auto it = plan.steps.rbegin(); it != plan.steps.rend(); ++it)
      reversed += (reversed.empty() ? "" : ", ") + problem.step_name(it->choice());
    out << "assembly sequence (the reverse): " << reversed << "\n";
  }
  // A finite direction set proves only what its directions allow (the slanted key leaves between them).
  const std::string infeasible = problem.table().continuous()
                                     ? "; proven infeasible: no plan exists"
                                     : "; proven infeasible: no plan exists along these " + std::to_string(problem.table().cell_count()) + " directions";
  out << st.nodes_expanded << " nodes expanded, " << st.branches_pruned << " branches pruned, " << st.solutions_found
      << " solutions, " << st.feasibility_tests << " feasibility tests; " << std::setprecision(3) << st.seconds << " s"
      << (st.seconds_to_first >= 0 ? ", first after " + std::to_string(st.seconds_to_first) + " s" : std::string())
      << (st.proven_optimal ? (result.plan ? "; proven optimal" : infeasible)
                            : "; not proven optimal" + (st.stopped_by == StopReason::finished ? std::string() : std::string(" (stopped by ") + stop_reason_name(st.stopped_by) + ")"))
      << "\n";
  if (!st.proven_optimal && st.lower_bound) {  // what the search proved before it stopped
    std::ostringstream bound;
    bound << std::setprecision(6) << "lower bound " << *st.lower_bound << " on the optimum";
    if (result.plan && result.plan->cost > 0)
      bound << std::fixed << std::setprecision(1) << " (gap at most " << 100 * (result.plan->cost - *st.lower_bound) / result.plan->cost << " %)";
    out << bound.str() << "\n";
  }
  if (!st.counters.empty()) {
    std::string line;
    for (const auto& [name, value] : st.counters) {
      std::ostringstream v;
      v << name << " " << value;
      line += (line.empty() ? "" : ", ") + v.str();
    }
    out << "solver's own measures: " << line << "\n";
  }
}

}  // namespace apart
