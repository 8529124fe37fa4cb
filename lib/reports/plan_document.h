// The plan report: what `apart plan` prints, one structure rendered as JSON (the plan file that
// `apart explode` and the plan check read back) and as text. Beside the plan (planning/
// plan_report.h) it holds how the plan was made: the input, its size and hash (to tell a changed
// file), every option given by config key and the defaults a bare STEP input took, so that the plan
// can be made again; and the units of parts planned as one (pipeline/overlap_units.h).
#pragma once

#include "pipeline/bench_plans.h"
#include "pipeline/input_defaults.h"
#include "pipeline/pipeline.h"
#include "planning/solver.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace apart {

struct PlanProvenance {
  std::string path;  // the input as given
  // Every option given, by config key, in the order given; the solver's own ("solver", "params",
  // "seed") among them.
  std::vector<std::pair<std::string, std::vector<std::string>>> given;
  std::vector<InputDefault> defaults;  // those a bare STEP input took (none: none)
  std::optional<double> default_time_limit;  // seconds, where a default budget was taken
  std::vector<std::string> default_params;   // "name=1", a default solver parameter each
  bool subassembly_fallback = false;         // planned again with subassembly steps, after a proof
  bool overlap_fallback = false;             // planned again with unexplained overlaps passing, after a proof
  bool cells_fallback = false;               // planned again on continuous cells, after a proof on finite directions
  bool connected_fallback = false;           // planned again without connected states, after a proof
  std::string solver;
  std::string note;  // a solver outside its method, for people (empty: none)
};

// What a plan was made on: a loaded problem's pieces (Python holds them apart).
struct PlannedInput {
  std::string source;                  // the input's path (or generator)
  const Assembly* assembly = nullptr;  // none for precedence inputs
  const Problem* problem = nullptr;
  const BlockingTable* table = nullptr;
};
inline PlannedInput planned_input(const LoadedProblem& loaded) {
  return {loaded.source, loaded.assembly ? &*loaded.assembly : nullptr, &*loaded.problem, loaded.table.get()};
}

// `benches`: the bench plans of the plan's subassembly steps (pipeline/bench_plans.h), under
// "bench" (each: the step after which, its parts, the part held, its plan and stats, its own).
nlohmann::json plan_document_json(const PlannedInput& on, const SolveResult& result, const PlanProvenance& how,
                                  const std::vector<BenchPlan>& benches = {});
void print_plan_document(std::ostream& out, const PlannedInput& on, const SolveResult& result, const PlanProvenance& how,
                         const std::vector<BenchPlan>& benches = {});

}  // namespace apart
