// Solver time and nodes against part count, on generated families; with a 60 s budget per run,
// the `proven` counter shows the largest random problem each solver proves optimal in time. Solvers see only the blocking table, which is
// built once per size outside the timing.
//
//   build/experiments/benchmarks/solver_benchmark [--benchmark_filter=PlateStack]
#include "blocking/mesh_table.h"
#include "datasets/families.h"
#include "datasets/random_cells.h"
#include "datasets/random_precedence.h"
#include "pipeline/assembly_problem.h"
#include "planning/precedence_problem.h"
#include "planning/solver.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <random>

namespace apart {
namespace {

using SolverParams = std::map<std::string, std::string>;
const std::map<std::string, std::pair<std::string, SolverParams>> kSolvers = {
    {"exact", {"exact", {}}},
    {"exact_plain", {"exact", {{"bounds", "0"}, {"incumbent", "0"}}}},  // the layers alone: the baseline
    {"ga_paper", {"ga", {{"repair", "0"}}}},
    {"exact_nosym", {"exact", {{"symmetry", "0"}}}},  // without the interchangeable-parts reduction
    {"bnb_nosym", {"bnb", {{"symmetry", "0"}}}},
    {"bnb", {"bnb", {}}},
    {"bnb_bounds", {"bnb", {{"tool_bound", "1"}, {"travel_bound", "1"}, {"dominance", "1"}}}},
    {"greedy", {"greedy", {}}},
    {"mwp", {"mwp", {}}},
    {"pie", {"pie", {}}},
    {"ga", {"ga", {}}},
};

void record(benchmark::State& state, const SolveResult& r) {
  state.counters["nodes"] = static_cast<double>(r.stats.nodes_expanded);
  state.counters["pruned"] = static_cast<double>(r.stats.branches_pruned);
  state.counters["proven"] = r.stats.proven_optimal;
  state.counters["cost"] = r.plan ? r.plan->cost : -1;
}

// n plates held by n bolts on a fixed base (2n + 1 parts): bolts need a wrench, plates a gripper.
Problem plate_stack_problem(int n) {
  Assembly a = datasets::plate_stack(n);
  for (Part& p : a.parts) p.tool = p.fastener.empty() ? "gripper" : "wrench";
  auto table = std::make_shared<const BlockingTable>(build_mesh_table(a, cube_directions(3)));
  return make_problem(a, table, {});
}

// n parts, 6 directions, feasible by construction: a hidden order is drawn, and each part is
// blocked in each direction by every other part with probability 1/5, except in one direction
// where only parts before it in the hidden order may block it (so the hidden order is a plan).
Problem random_problem(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::string> names;
  for (size_t p = 0; p < n; ++p) names.push_back("p" + std::to_string(p));
  std::vector<DirectionCell> cells;
  for (const Vec3& d : axis_directions(3)) cells.push_back({0, d});
  auto table = std::make_shared<BlockingTable>(names, cells, false);
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<size_t> rank(n);
  for (size_t i = 0; i < n; ++i) rank[order[i]] = i;
  std::uniform_int_distribution<int> percent(0, 99);
  for (size_t p = 0; p < n; ++p) {
    const size_t open = static_cast<size_t>(percent(rng)) % cells.size();
    for (size_t c = 0; c < cells.size(); ++c)
      for (size_t b = 0; b < n; ++b)
        if (b != p && percent(rng) < 20 && (c != open || rank[b] < rank[p])) table->add_blocker(p, c, Scope::global, b);
  }
  std::vector<std::string> tools;
  std::vector<std::array<double, 3>> points;
  for (size_t p = 0; p < n; ++p) {
    tools.push_back("t" + std::to_string(percent(rng) % 3));
    points.push_back({percent(rng) / 100.0, percent(rng) / 100.0, percent(rng) / 100.0});
  }
  return Problem(table, Scope::global, Mask(), Mask(), Objective{}, tools, points);
}

// Selective disassembly on one-dependent random precedence (Srinivasan & Gadh 2000's class): n
// parts, 4 random targets, fewest removals.
void BM_Selective(benchmark::State& state, const std::string& solver) {
  datasets::RandomPrecedenceOptions ro;
  ro.parts = static_cast<size_t>(state.range(0));
  ro.one_dependent = true;
  ro.density = 0.3;
  ro.targets = 4;
  ProblemOptions o;
  o.objective.kind = ObjectiveKind::removals;
  Problem problem = make_problem(datasets::random_precedence(ro), o);
  const auto& [name, params] = kSolvers.at(solver);
  SolveOptions options;
  options.budget.seconds = 60;
  for (auto _ : state) {
    SolveResult r = make_solver(name, params)->solve(problem, options);
    record(state, r);
    state.counters["removals"] = r.plan ? static_cast<double>(r.plan->steps.size()) : -1;
    if (r.stats.counters.count("events")) state.counters["events"] = r.stats.counters.at("events");
  }
  state.counters["parts"] = static_cast<double>(problem.part_count());
}

void BM_PlateStack(benchmark::State& state, const std::string& solver) {
  Problem problem = plate_stack_problem(static_cast<int>(state.range(0)));
  const auto& [name, params] = kSolvers.at(solver);
  SolveOptions options;
  options.budget.seconds = 60;
  for (auto _ : state) record(state, make_solver(name, params)->solve(problem, options));
  state.counters["parts"] = static_cast<double>(problem.part_count());
}

// n plates of 8 bolts each on a base (8n + n + 1 parts), the middle plate to reach with the
// fewest removals: the bolts of a plate are interchangeable (interchangeable.h).
void BM_BoltedPlates(benchmark::State& state, const std::string& solver) {
  const int plates = static_cast<int>(state.range(0));
  Assembly a = datasets::bolted_plates(plates, 8);
  auto table = std::make_shared<const BlockingTable>(build_mesh_table(a, cube_directions(3)));
  ProblemOptions o;
  o.objective.kind = ObjectiveKind::removals;
  o.targets = {"plate" + std::to_string(plates / 2)};
  Problem problem = make_problem(a, table, o);
  const auto& [name, params] = kSolvers.at(solver);
  SolveOptions options;
  options.budget.seconds = 60;
  for (auto _ : state) record(state, make_solver(name, params)->solve(problem, options));
  state.counters["parts"] = static_cast<double>(problem.part_count());
}

void solve_random(benchmark::State& state, const std::string& solver, unsigned seed) {
  Problem problem = random_problem(static_cast<size_t>(state.range(0)), seed);
  const auto& [name, params] = kSolvers.at(solver);
  SolveOptions options;
  options.budget.seconds = 60;
  for (auto _ : state) {
    try {
      record(state, make_solver(name, params)->solve(problem, options));
    } catch (const std::runtime_error&) {  // exact's memory guard
      state.counters["proven"] = 0;
    }
  }
  state.counters["parts"] = static_cast<double>(problem.part_count());
}
void BM_Random(benchmark::State& state, const std::string& solver) { solve_random(state, solver, 1); }
void BM_RandomSeed(benchmark::State& state, const std::string& solver) { solve_random(state, solver, static_cast<unsigned>(state.range(1))); }

#define SOLVER_BENCHMARKS(solver)                                                                           \
  BENCHMARK_CAPTURE(BM_PlateStack, solver, #solver)->DenseRange(1, 5)->Unit(benchmark::kMillisecond)->Iterations(1); \
  BENCHMARK_CAPTURE(BM_Random, solver, #solver)->DenseRange(8, 32, 4)->Unit(benchmark::kMillisecond)->Iterations(1);
SOLVER_BENCHMARKS(exact)
SOLVER_BENCHMARKS(exact_plain)
SOLVER_BENCHMARKS(bnb)
SOLVER_BENCHMARKS(bnb_bounds)
SOLVER_BENCHMARKS(greedy)
// Beyond what plain bnb proves in a minute: where exact and bounded bnb stop.
#define SELECTIVE_BENCHMARKS(solver) \
  BENCHMARK_CAPTURE(BM_Selective, solver, #solver)->DenseRange(8, 40, 8)->Unit(benchmark::kMillisecond)->Iterations(1);
SELECTIVE_BENCHMARKS(exact)
SELECTIVE_BENCHMARKS(mwp)
SELECTIVE_BENCHMARKS(pie)
SELECTIVE_BENCHMARKS(ga)
SELECTIVE_BENCHMARKS(ga_paper)
#define BOLTED_BENCHMARKS(solver) \
  BENCHMARK_CAPTURE(BM_BoltedPlates, solver, #solver)->Arg(3)->Arg(7)->Arg(11)->Unit(benchmark::kMillisecond)->Iterations(1);
BOLTED_BENCHMARKS(exact)
BOLTED_BENCHMARKS(exact_nosym)
BOLTED_BENCHMARKS(bnb)
BOLTED_BENCHMARKS(bnb_nosym)
BENCHMARK_CAPTURE(BM_Random, exact_large, "exact")->DenseRange(36, 64, 4)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Random, exact_plain_large, "exact_plain")->DenseRange(36, 48, 4)->Unit(benchmark::kMillisecond)->Iterations(1);
// Issue 37's target, random 60-part costa problems proven in 60 s: eight seeds.
BENCHMARK_CAPTURE(BM_RandomSeed, exact, "exact")->ArgsProduct({{60}, benchmark::CreateDenseRange(1, 8, 1)})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Random, bnb_bounds_large, "bnb_bounds")->DenseRange(36, 48, 4)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace apart

BENCHMARK_MAIN();
