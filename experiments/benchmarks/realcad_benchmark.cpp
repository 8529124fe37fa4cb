// From a real STEP file to a checked plan, the whole pipeline as `apart plan` runs it (import,
// repairs, joints, clearance, blocking table, search, the plan re-checked), with the docs'
// commands for each shipped real assembly. The target: each under 10 s.
//
//   build/experiments/benchmarks/realcad_benchmark [--benchmark_filter=MG17]
#include "geometry/check_assembly.h"
#include "pipeline/bench_plans.h"
#include "pipeline/input_defaults.h"
#include "pipeline/plan_fallbacks.h"
#include "pipeline/option_schema.h"
#include "pipeline/pipeline.h"
#include "planning/solver.h"

#include <benchmark/benchmark.h>

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace apart {
namespace {

struct Case {
  std::string file;                                            // under datasets/
  std::vector<std::pair<std::string, std::string>> options;    // config keys and values, as a config gives them
  std::map<std::string, std::string> params;                   // the solver's
  std::string solver = "bnb";
};

PipelineOptions options_of(const Case& c) {
  PipelineOptions o;
  o.input.path = APART_SOURCE_DIR "/datasets/" + c.file;
  for (const auto& [key, value] : c.options) {
    std::vector<std::string> values;
    for (size_t from = 0; from <= value.size();) {  // a list is comma separated, as on the command line
      const size_t comma = std::min(value.find(',', from), value.size());
      values.push_back(value.substr(from, comma - from));
      from = comma + 1;
    }
    find_option_by_key(key)->apply(o, values, "realcad_benchmark");
  }
  return o;
}

void step_to_plan(benchmark::State& state, const Case& c) {
  for (auto _ : state) {
    const PipelineOptions o = options_of(c);
    const LoadedProblem loaded = load_problem(o);
    const SolveResult r = solve_and_validate(c.solver, c.params, *loaded.problem, {});
    state.counters["parts"] = static_cast<double>(loaded.problem->part_count());
    state.counters["steps"] = r.plan ? static_cast<double>(r.plan->steps.size()) : -1;
    state.counters["cost"] = r.plan ? r.plan->cost : -1;
    state.counters["cells"] = static_cast<double>(loaded.table->cell_count());
    state.counters["proven_optimal"] = r.stats.proven_optimal ? 1 : 0;
    state.counters["table_s"] = loaded.table_seconds;
  }
}

// What `apart inspect` does on a finely tessellated STEP: import, repairs, clearance, then the exact
// check with contacts (the target: a 50k-triangle assembly well under a minute; the
// starter motor at 0.03 mm has 76,188 triangles).
void inspect_step(benchmark::State& state, const Case& c) {
  for (auto _ : state) {
    const PipelineOptions o = options_of(c);
    const Assembly a = load_input(o.input);
    const AssemblyCheck check = check_assembly(a, CheckOptions{});
    size_t triangles = 0;
    for (const Part& p : a.parts)
      for (const TriangleMesh& m : p.placed_solids) triangles += m.triangles.size();
    state.counters["parts"] = static_cast<double>(a.parts.size());
    state.counters["triangles"] = static_cast<double>(triangles);
    state.counters["contacts"] = static_cast<double>(check.contacts.size());
    state.counters["defects"] = static_cast<double>(check.findings.size());
  }
}

// `apart plan FILE.step` with no options (issue 35): the defaults for a STEP input, bnb with its
// bounds beyond the paper and the default time limit, as the command line takes them. Counters: the
// plan's steps (-1: none), proven (optimal or infeasible), the units of unexplained overlaps,
// whether subassembly steps were allowed after a proof that single parts do not come apart, and
// whether the unexplained overlaps were read as passing through after a proof with units, and
// whether continuous cells were tried after a proof along the finite directions. The
// issue's target: each under 20 s.
// `cells`: the same on continuous direction cells (issue 36: plans there at least as good as on
// the CAD and cube directions; the `cost` counters side by side).
void bare_step(benchmark::State& state, const std::string& file, bool cells) {
  for (auto _ : state) {
    PipelineOptions o;
    const std::vector<InputDefault> defaults =
        bare_step_defaults(file, [](const std::string&) { return false; }, /*planning=*/true);
    apply_input_defaults(o, defaults);
    o.input.path = APART_SOURCE_DIR "/datasets/" + file;
    if (cells) o.table.directions = DirectionSet::continuous;
    LoadedProblem loaded = load_problem(o);
    std::map<std::string, std::string> params;
    for (const std::string& p : bare_step_solver_params("bnb")) params[p] = "1";
    SolveOptions solve;
    solve.budget.seconds = kBareStepSeconds;
    const size_t units = loaded.assembly->overlap_units.size();
    FallbacksTaken taken;  // as apart plan takes them
    auto solver = [&](const Problem& p) { return solve_and_validate("bnb", params, p, solve); };
    const SolveResult r = solve_with_fallbacks(loaded, o, solver, {}, taken);
    certify_solution(loaded, r);
    // The subassemblies a step takes out whole, planned apart as `apart plan` plans them.
    size_t bench_steps = 0;
    bool bench_proven = true;
    const std::function<void(const std::vector<BenchPlan>&)> count = [&](const std::vector<BenchPlan>& benches) {
      for (const BenchPlan& b : benches) {
        bench_steps += b.result.plan ? b.result.plan->steps.size() : 0;
        bench_proven = bench_proven && b.result.stats.proven_optimal;
        count(b.benches);
      }
    };
    if (r.plan) count(plan_benches(loaded, *r.plan, solver, {}, /*may_drop_connected=*/true));
    state.counters["bench_steps"] = static_cast<double>(bench_steps);
    state.counters["unconnected"] = taken.unconnected ? 1 : 0;
    state.counters["passing"] = taken.passing ? 1 : 0;
    state.counters["subassemblies"] = taken.subassemblies ? 1 : 0;
    state.counters["fallback_cells"] = taken.cells ? 1 : 0;
    state.counters["parts"] = static_cast<double>(loaded.problem->part_count());
    state.counters["steps"] = r.plan ? static_cast<double>(r.plan->steps.size()) : -1;
    state.counters["cost"] = r.plan ? r.plan->cost : -1;
    state.counters["cells"] = static_cast<double>(loaded.table->cell_count());
    state.counters["proven"] = r.stats.proven_optimal && bench_proven ? 1 : 0;
    state.counters["units"] = static_cast<double>(units);
    state.counters["table_s"] = loaded.table_seconds;
  }
}

#define BARE_STEP(name, file) \
  BENCHMARK_CAPTURE(bare_step, name, std::string(file), false)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()
#define BARE_STEP_ON_CELLS(name, file) \
  BENCHMARK_CAPTURE(bare_step, name##OnContinuousCells, std::string(file), true)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()
BARE_STEP(As1, "realcad/as1-oc-214.stp");
BARE_STEP(MG17, "realcad/MG17-G10.step");
BARE_STEP(DinMount, "realcad/SKR_E3_V3_Din_Mount.step");
BARE_STEP(HallEndstop, "realcad/Hall_Effect_XY_Endstop.step");
BARE_STEP(MiniSBAdxlMount, "realcad/MiniSB_adxl_mount_ldo_15mm_c_c.step");
BARE_STEP(DaylightBoard, "realcad/Daylight_Disco_XXL.step");
BARE_STEP(HotendMountBambu, "realcad/Hotend_Mount_Bambu_X1C.step");
BARE_STEP(BowdenModule, "realcad/Stealthburner_Bowden_Module.step");
BARE_STEP(StarterMotor, "costa2018-starter-motor/StarterMotor.step");
BARE_STEP(Toolhead33, "toolhead-33/toolhead.step");
BARE_STEP(SlantedKey, "slanted-key/slanted-key.step");
// Where continuous cells finish (docs/blocking.md): the same plans on every direction.
BARE_STEP_ON_CELLS(As1, "realcad/as1-oc-214.stp");
BARE_STEP_ON_CELLS(MiniSBAdxlMount, "realcad/MiniSB_adxl_mount_ldo_15mm_c_c.step");
BARE_STEP_ON_CELLS(DinMount, "realcad/SKR_E3_V3_Din_Mount.step");
BARE_STEP_ON_CELLS(SlantedKey, "slanted-key/slanted-key.step");

const std::string kTools = APART_SOURCE_DIR "/datasets/costa2018-starter-motor/tools.txt";

BENCHMARK_CAPTURE(step_to_plan, As1, Case{"realcad/as1.yaml", {{"directions", "axes"}}, {{"tool_bound", "1"}, {"travel_bound", "1"}, {"dominance", "1"}}})
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(step_to_plan, DinMount, Case{"realcad/din-mount.yaml", {{"directions", "cad"}}, {}})
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(step_to_plan, MG17, Case{"realcad/mg17.yaml", {{"directions", "cad"}}, {}})
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(step_to_plan, HallEndstop, Case{"realcad/hall-endstop.yaml", {{"directions", "cad"}, {"objective", "removals"}}, {}})
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(step_to_plan, StarterMotorInferredJoints,
                  Case{"costa2018-starter-motor/StarterMotor.step",
                       {{"deflection", "0.1"}, {"repair", "all"}, {"clearance", "0.2"}, {"directions", "cad"},
                        {"exclude", "Shaft-1,Pinon-1,RubberStopper-1"}, {"fixed", "DriveGearCasing-1"}, {"tools", kTools}, {"joints", "inferred"}},
                       {}})
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

// The 33-part toolhead made for apart (datasets/toolhead-33): beam search, bnb does not finish.
BENCHMARK_CAPTURE(step_to_plan, Toolhead33, Case{"toolhead-33/toolhead.yaml", {{"directions", "cad"}}, {}, "beam"})
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

// Its certified optimum (issue 37's target: under 60 s): exact's best-first search with its
// default guard, 4.33 million states expanded (docs/planning.md).
BENCHMARK_CAPTURE(step_to_plan, Toolhead33ProvenOptimal, Case{"toolhead-33/toolhead.yaml", {{"directions", "cad"}}, {}, "exact"})
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

// The 33-part, 50k-triangle case: the toolhead at 0.01 mm and 0.1 rad (50,060 triangles),
// its joints inferred (the overlaps of its threads and screwed-in parts are then intended).
BENCHMARK_CAPTURE(inspect_step, Toolhead33At50kTriangles,
                  Case{"toolhead-33/toolhead.yaml", {{"deflection", "0.01"}, {"angular", "0.1"}}, {}})
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(inspect_step, StarterMotorAt0_03mm,
                  Case{"costa2018-starter-motor/StarterMotor.step",
                       {{"deflection", "0.03"}, {"repair", "all"}, {"clearance", "0.2"}, {"exclude", "Shaft-1,Pinon-1"}},
                       {}})
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace apart

BENCHMARK_MAIN();
