// Planning at scale (issue 37): a k x k x k grid of unit cubes from its generator to a checked
// greedy plan, the whole pipeline as `apart plan GRID.yaml --axes --solver greedy` runs it (the
// exact part-pair check with contacts, the mesh engine on the 6 axes, the plan re-checked). The
// issue's targets: 1,000 cubes under 2 s, 10,648 under 30 s and 2 GB, 100,000 under 5 minutes (47^3 =
// 103,823).
//
//   build/experiments/benchmarks/scale_benchmark [--benchmark_filter=/22]
#include "pipeline/pipeline.h"
#include "planning/solver.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace apart {
namespace {

void BM_GridToGreedyPlan(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("apart-scale-grid-" + std::to_string(k) + ".yaml");
  std::ofstream(file) << "generate: {family: cube_grid, k: " << k << "}\n";
  for (auto _ : state) {
    PipelineOptions o;
    o.input.path = file.string();
    o.table.directions = DirectionSet::axes;
    const LoadedProblem loaded = load_problem(o);
    const SolveResult r = solve_and_validate("greedy", {}, *loaded.problem, {});
    if (!r.plan || r.plan->steps.size() != static_cast<size_t>(k * k * k)) state.SkipWithError("no complete plan");
    state.counters["parts"] = static_cast<double>(loaded.problem->part_count());
    state.counters["table_s"] = loaded.table_seconds;
    state.counters["solve_s"] = r.stats.seconds;
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_MB"] = static_cast<double>(usage.ru_maxrss) / 1024;  // of the process so far: run one size per process
  std::filesystem::remove(file);
}
BENCHMARK(BM_GridToGreedyPlan)->Arg(10)->Arg(22)->Arg(47)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace apart

BENCHMARK_MAIN();
