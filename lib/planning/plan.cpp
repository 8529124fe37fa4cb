#include "planning/plan.h"

#include <bit>
#include <cmath>

namespace apart {

Plan make_plan(const Problem& problem, const std::vector<StepChoice>& choices) {
  Plan plan;
  std::optional<StepChoice> previous;
  for (const StepChoice& c : choices) {
    PlanStep step{c.part, c.moving, c.cell, problem.table().cells()[c.cell].representative, problem.step_cost(previous, c),
                  problem.travel(previous, c), problem.tool_change(previous, c)};
    plan.cost += step.cost;
    plan.travel += step.travel;
    plan.tool_changes += step.tool_change;
    plan.steps.push_back(step);
    previous = c;
  }
  return plan;
}

std::string validate_plan(const Problem& problem, const Plan& plan) {
  const auto& names = problem.part_names();
  Mask remaining = problem.all();
  std::optional<StepChoice> previous;
  double total = 0;
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& s = plan.steps[i];
    std::string where = "step " + std::to_string(i + 1) + ": ";
    if (s.part >= problem.part_count()) return where + "no part " + std::to_string(s.part);
    const StepChoice choice = s.choice();
    const Mask moving = moving_mask(choice);
    if (s.moving && (!problem.subassemblies() || s.moving.count() < 2 || !(s.moving.has(s.part))))
      return where + "a subassembly step where none is allowed or malformed";
    if (!moving.subset_of(remaining)) return where + problem.step_name(choice) + " was already removed";
    if (moving & problem.fixed()) return where + problem.step_name(choice) + " holds a fixed part";
    if (s.cell >= problem.table().cell_count()) return where + "no direction cell " + std::to_string(s.cell);
    if (s.moving && !problem.set_free_in(moving, s.cell, remaining))
      return where + problem.step_name(choice) + " cannot leave together along " + direction_text(s.direction);
    if (s.moving && !problem.is_subassembly_choice(moving, remaining))
      return where + problem.step_name(choice) + " is not a minimal subassembly (a smaller set within it leaves, or all that is left)";
    if (!s.moving && !problem.free_in(s.part, s.cell, remaining))
      return where + names[s.part] + " is blocked along " + direction_text(s.direction) + " by " +
             mask_to_string(remaining & problem.blockers_of(s.part, s.cell), names);
    if (!(s.direction == problem.table().cells()[s.cell].representative)) return where + "direction is not its cell's";
    if (!problem.keeps_connected(remaining, moving))
      return where + "taking " + problem.step_name(choice) + " leaves parts floating (connected states are required)";
    double cost = problem.step_cost(previous, choice);
    // Costs are sums of the same doubles in the same order: equal, not approximately equal.
    if (cost != s.cost) return where + "cost " + std::to_string(s.cost) + " recorded, the objective gives " + std::to_string(cost);
    total += cost;
    remaining -= moving;
    previous = choice;
  }
  if (!problem.done(remaining)) return "targets left at the end: " + mask_to_string(remaining & problem.targets(), names);
  if (std::abs(total - plan.cost) > 1e-9 * std::max(1.0, std::abs(total)))
    return "total cost " + std::to_string(plan.cost) + " recorded, the steps sum to " + std::to_string(total);
  return "";
}

}  // namespace apart
