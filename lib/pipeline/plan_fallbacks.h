// A bare STEP input's plan with its fallbacks (issue 35, 36): solved as loaded, then, each only
// after a proof that no plan exists (the proof certified before it is left), planned again with
// - subassembly steps, where a group of the stuck parts leaves in one piece (the Bambu hotend's
//   heater block, nozzle and thermistor leave its heatsink only together);
// - the passing reading, where the units of unexplained overlaps leave no plan (the bowden
//   module's cable cover, drawn into both plates);
// - continuous direction cells, where the finite directions leave no plan along them (the
//   slanted key leaves between them), within a budget;
// - without connected states, where none of the above keeps every state connected (proven, or
//   none found within the budget).
// One sequence for `apart plan` and the benchmarks, so that both plan alike.
#pragma once

#include "pipeline/input_defaults.h"
#include "pipeline/pipeline.h"
#include "planning/plan.h"
#include "planning/problem.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace apart {

// Which fallbacks the caller leaves to the defaults: an option given for one takes charge of it
// (`subassemblies`, `overlaps`, a direction set), and a solver without subassembly steps has none.
struct FallbackPermissions {
  bool subassemblies = true, passing = true, cells = true, unconnected = true;
};

// The permissions of a bare input (one that took defaults: `bare`): each fallback unless an option
// given for it takes charge (`given`: by config key), subassembly steps only for a solver that
// plans them; none where the input took no defaults (a direction option given turns them off).
FallbackPermissions fallbacks_allowed(bool bare, bool solver_plans_subassemblies, const std::function<bool(const std::string&)>& given);

// A bare input's default solver parameters (bare_step_solver_params), each added to `params` as
// 1 where not given; returns them as "name=1", for the plan's record.
std::vector<std::string> add_default_solver_params(bool bare, const std::string& solver, std::map<std::string, std::string>& params);

// The fallbacks taken, for the plan's record (input.defaults).
struct FallbacksTaken {
  bool subassemblies = false, passing = false, cells = false, unconnected = false;
};

// `solve` on `loaded`'s problem, then the fallbacks above in that order where allowed and where
// they apply, each said through `report`. `loaded` ends as the problem the result was found on.
SolveResult solve_with_fallbacks(LoadedProblem& loaded, const PipelineOptions& options, const std::function<SolveResult(const Problem&)>& solve,
                                 const FallbackPermissions& allowed, FallbacksTaken& taken, const Reporter& report = {},
                                 double cell_seconds = kBareStepCellSeconds);

}  // namespace apart
