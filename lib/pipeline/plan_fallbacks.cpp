#include "pipeline/plan_fallbacks.h"

namespace apart {

FallbackPermissions fallbacks_allowed(bool bare, bool solver_plans_subassemblies, const std::function<bool(const std::string&)>& given) {
  return {bare && !given("subassemblies") && solver_plans_subassemblies, bare && !given("overlaps"), bare, bare && !given("connected")};
}

std::vector<std::string> add_default_solver_params(bool bare, const std::string& solver, std::map<std::string, std::string>& params) {
  std::vector<std::string> added;
  if (bare)
    for (const std::string& name : bare_step_solver_params(solver))
      if (!params.count(name)) params[name] = "1", added.push_back(name + "=1");
  return added;
}

SolveResult solve_with_fallbacks(LoadedProblem& loaded, const PipelineOptions& options, const std::function<SolveResult(const Problem&)>& solve,
                                 const FallbackPermissions& allowed, FallbacksTaken& taken, const Reporter& report, double cell_seconds) {
  SolveResult result = solve(*loaded.problem);
  auto with_subassemblies = [&] {
    const bool connected = loaded.problem->connected_required();
    if (!allowed.subassemblies || !allow_subassemblies_after_proof(*loaded.problem, result)) return false;
    report.message("defaults", std::string(connected ? "no plan removes one part at a time and keeps every state connected (proven)"
                                                     : "no plan removes one part at a time (proven)") +
                                   ": planned again with subassembly steps (a group that leaves in one piece is one step, as "
                                   "`subassemblies`; `subassemblies: false` keeps single parts)");
    result = solve(*loaded.problem);
    return true;
  };
  taken.subassemblies = with_subassemblies();
  if (allowed.passing && !result.plan && result.stats.proven_optimal) {
    certify_solution(loaded, result);  // the proof the fallback rests on, checked before it is left
    taken.passing = pass_overlaps_after_proof(loaded, result, options, report);
    if (taken.passing) {  // a problem of its own: single parts first, as on the units
      result = solve(*loaded.problem);
      taken.subassemblies = with_subassemblies();
    }
  }
  if (allowed.cells && !result.plan && result.stats.proven_optimal && !loaded.table->continuous()) {
    certify_solution(loaded, result);
    taken.cells = continuous_cells_after_proof(loaded, result, options, report, cell_seconds);
    if (taken.cells) {  // the same parts on other cells: subassembly steps stay allowed where they were
      if (taken.subassemblies) loaded.problem->allow_subassemblies(true);
      result = solve(*loaded.problem);
      taken.subassemblies = with_subassemblies() || taken.subassemblies;
    }
  }
  // Last: a plan that leaves parts floating is still one a mechanic can follow, holding them.
  if (allowed.unconnected && !result.plan && loaded.problem->connected_required()) {
    certify_solution(loaded, result);
    const bool proven = result.stats.proven_optimal;
    taken.unconnected = drop_connected_without_plan(*loaded.problem, result);
    if (taken.unconnected) {
      report.message("defaults", std::string(proven ? "no plan keeps every state connected (proven)"
                                                    : "no plan that keeps every state connected found within the budget") +
                                     ": planned again without connected states (a step may leave parts floating, to be held; as "
                                     "`connected: false`)");
      result = solve(*loaded.problem);
      taken.subassemblies = with_subassemblies() || taken.subassemblies;
    }
  }
  return result;
}

}  // namespace apart
