// The precedence stage on the log cabin (continuous cells) and random precedence models: AND/OR
// families, separable subassemblies over all cells, Srinivasan's attributes, the NDBG.
//
//   build/experiments/benchmarks/precedence_benchmark
#include "blocking/cone_table.h"
#include "datasets/families.h"
#include "datasets/random_precedence.h"
#include "precedence/and_or.h"
#include "precedence/graphs.h"

#include <benchmark/benchmark.h>

#include <map>

namespace apart {
namespace {

const BlockingTable& cabin(int n) {
  static std::map<int, BlockingTable> tables;
  auto it = tables.find(n);
  if (it == tables.end()) it = tables.emplace(n, build_cone_table(datasets::log_cabin(n), {})).first;
  return it->second;
}

void BM_AndOr_LogCabin(benchmark::State& s) {
  const BlockingTable& t = cabin(static_cast<int>(s.range(0)));
  for (auto _ : s) benchmark::DoNotOptimize(and_or_precedence(t, Scope::global));
  s.counters["cells"] = static_cast<double>(t.cell_count());
}

void BM_SeparableAllCells_LogCabin(benchmark::State& s) {
  const BlockingTable& t = cabin(static_cast<int>(s.range(0)));
  PartSet all = all_parts(t.part_count());
  for (auto _ : s)
    for (size_t c = 0; c < t.cell_count(); ++c) benchmark::DoNotOptimize(separable_subassemblies(t, c, all, Scope::global));
  s.counters["cells"] = static_cast<double>(t.cell_count());
}

void BM_Ndbg_LogCabin(benchmark::State& s) {
  const BlockingTable& t = cabin(static_cast<int>(s.range(0)));
  for (auto _ : s) benchmark::DoNotOptimize(non_directional_blocking_graph(t, Scope::global));
}

void BM_Srinivasan_RandomPrecedence(benchmark::State& s) {
  datasets::RandomPrecedenceOptions o;
  o.parts = static_cast<size_t>(s.range(0));
  PrecedenceModel m = datasets::random_precedence(o);
  PartSet all = all_parts(o.parts);
  for (auto _ : s) benchmark::DoNotOptimize(srinivasan_attributes(*m.table, all, Scope::global, {}));
}

BENCHMARK(BM_AndOr_LogCabin)->DenseRange(6, 18, 6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SeparableAllCells_LogCabin)->DenseRange(6, 18, 6)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Ndbg_LogCabin)->DenseRange(6, 18, 6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Srinivasan_RandomPrecedence)->RangeMultiplier(2)->Range(8, 64)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace apart

BENCHMARK_MAIN();
