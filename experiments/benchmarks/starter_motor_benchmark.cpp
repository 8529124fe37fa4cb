// The starter motor (Costa 2018) through the mesh engine, stage by stage, from the STEP file:
// import (read + tessellate at 0.5 mm / 0.5 rad), preparation (repairs and 0.2 mm clearance, as
// the docs' runs use), and the blocking table for each direction set. A full run from the
// STEP is import + preparation + one table (BM_Motor_Pipeline_*: the library pipeline, as
// apart plan runs it, from the STEP file to the Problem).
//
//   build/experiments/benchmarks/starter_motor_benchmark [--benchmark_out=motor.json]
#include "blocking/mesh_table.h"
#include "geometry/clearance.h"
#include "geometry/repair.h"
#include "pipeline/pipeline.h"
#include "step/step_import.h"

#include <benchmark/benchmark.h>

#include <string>

namespace apart {
namespace {

const std::string kStep = APART_SOURCE_DIR "/datasets/costa2018-starter-motor/StarterMotor.step";

Assembly prepare(Assembly a) {
  repair_assembly(a, parse_repairs({"all"}));
  apply_clearance(a, Rational(1, 5));
  return a;
}

// The docs' preparation: all repairs and a 0.2 mm clearance, the shaft and its pinion (pressed
// on, 77 mm^3 interpenetrating) left out as the docs' command does: the pipeline refuses an
// unexplained overlap where no joints are inferred.
PipelineOptions motor_options(DirectionSet directions) {
  PipelineOptions o;
  o.input.path = kStep;
  o.input.repair = {"all"};
  o.input.clearance = Rational(1, 5);
  o.input.exclude = {"Shaft-1", "Pinon-1"};
  o.table.directions = directions;
  return o;
}

const Assembly& motor() {
  static const Assembly prepared = load_input(motor_options(DirectionSet::continuous).input);
  return prepared;
}

void BM_Motor_Import(benchmark::State& state) {
  for (auto _ : state) {
    StepImportReport report;
    benchmark::DoNotOptimize(import_step(kStep, StepImportOptions{}, &report));
    state.counters["read_s"] = report.read_seconds;
    state.counters["tessellate_s"] = report.tessellate_seconds;
    state.counters["triangles"] = static_cast<double>(report.triangles);
  }
}

void BM_Motor_RepairAndClearance(benchmark::State& state) {
  Assembly imported = import_step(kStep, StepImportOptions{});
  for (auto _ : state) benchmark::DoNotOptimize(prepare(imported));
}

void table(benchmark::State& state, const std::vector<Vec3>& directions) {
  const Assembly& a = motor();
  for (auto _ : state) {
    MeshTableStats stats;
    benchmark::DoNotOptimize(build_mesh_table(a, directions, {}, &stats));
    state.counters["directions"] = static_cast<double>(directions.size());
    state.counters["face_pairs"] = static_cast<double>(stats.face_pairs);
    state.counters["exact"] = static_cast<double>(stats.exact);
  }
}

void BM_Motor_Table_Axes(benchmark::State& s) { table(s, axis_directions(3)); }
void BM_Motor_Table_Cube26(benchmark::State& s) { table(s, cube_directions(3)); }
void BM_Motor_Table_CadDirections(benchmark::State& s) { table(s, motor().candidate_directions); }

void pipeline(benchmark::State& state, DirectionSet directions) {
  for (auto _ : state) {
    LoadedProblem loaded;
    try {
      loaded = load_problem(motor_options(directions));
    } catch (const std::exception& e) {  // a benchmark reports what stopped it, never aborts the run
      state.SkipWithError(e.what());
      break;
    }
    state.counters["directions"] = static_cast<double>(loaded.table->cell_count());
    state.counters["table_s"] = loaded.table_seconds;
  }
}

void BM_Motor_Pipeline_Axes(benchmark::State& s) { pipeline(s, DirectionSet::axes); }
void BM_Motor_Pipeline_CadDirections(benchmark::State& s) { pipeline(s, DirectionSet::cad); }

BENCHMARK(BM_Motor_Import)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Motor_RepairAndClearance)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Motor_Table_Axes)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_Motor_Table_Cube26)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_Motor_Table_CadDirections)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_Motor_Pipeline_Axes)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_Motor_Pipeline_CadDirections)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace apart

BENCHMARK_MAIN();
