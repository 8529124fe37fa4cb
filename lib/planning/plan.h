// A disassembly plan (ordered removals; the assembly sequence is its reverse), the search
// statistics every solver reports, and the validator that re-checks a plan against the problem.
#pragma once

#include "planning/problem.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace apart {

struct PlanStep {
  size_t part;        // the part, or a subassembly's first part
  Mask moving;        // empty: the part alone; else the subassembly's parts
  size_t cell;        // the direction's cell in the table
  Vec3 direction;     // exact primitive direction (the cell's representative)
  double cost = 0;    // the objective's cost of this step
  double travel = 0;  // metres from the previous reference point (or the start)
  bool tool_change = false;
  StepChoice choice() const { return {part, cell, moving}; }
};

struct Plan {
  std::vector<PlanStep> steps;
  double cost = 0;
  double travel = 0;  // metres
  size_t tool_changes = 0;
};

// Why a search ended. Budgets and guards are not errors: the best plan so far (if any) comes
// with them, marked not proven.
enum class StopReason {
  finished,        // the search ran to its end
  time_limit,      // the time budget was spent
  node_limit,      // the node (event, evaluation) budget was spent
  first_solution,  // asked to stop at the first plan (bnb stop_at_first)
  threshold,       // a plan below the asked threshold was found (bnb threshold)
  state_guard,     // the exact solver's memory guard (max_states)
};
// "" for finished, else "time", "nodes", "first", "threshold", "states": the names in records.
const char* stop_reason_name(StopReason reason);

struct Stats {
  size_t nodes_expanded = 0;   // search nodes whose removal options were computed
  size_t branches_pruned = 0;  // options cut by the bound
  size_t solutions_found = 0;  // improving complete plans met
  size_t feasibility_tests = 0;  // part/remaining-set feasibility queries (what caching saves)
  double seconds_to_first = -1, seconds_to_best = -1, seconds = 0;
  bool proven_optimal = false;
  // A proven lower bound on the optimum's cost, from solvers that prove one (exact, bnb): the
  // cost itself when proven optimal; after a budget or guard stop, what the unexplored part of
  // the search can still reach (the gap to the plan found); none when no plan exists (proven).
  std::optional<double> lower_bound;
  StopReason stopped_by = StopReason::finished;
  std::map<std::string, double> counters;  // a solver's own measures (mwp/pie: events, time_steps, n_s)
};

struct SolveResult {
  std::optional<Plan> plan;  // none: no plan exists (proven) or none found within the budget
  Stats stats;
};

// Builds a plan's steps (costs, travel, tool changes) from an ordered list of choices.
Plan make_plan(const Problem& problem, const std::vector<StepChoice>& choices);

// Empty when `plan` is valid: every step removes a present, non-fixed part along a cell that is
// free of the parts still present, the recorded costs are the objective's, and at the end every
// target is gone. Otherwise the first problem found.
std::string validate_plan(const Problem& problem, const Plan& plan);

}  // namespace apart
