// Construction time of the blocking table by stage, on generated families whose size scales, and
// the mesh engine on the same families. Counters: pieces, piece pairs, planes, cells, and the
// seconds of each stage (pieces, cones, cells, table) of the cone engine.
//
//   build/experiments/benchmarks/blocking_benchmark --benchmark_out=blocking.json
#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"
#include "blocking/ndbg_regions.h"
#include "blocking/separation.h"
#include "core/error.h"
#include "datasets/families.h"
#include "datasets/random_cells.h"

#include <benchmark/benchmark.h>

#include <optional>
#include <random>

#include <sys/resource.h>

namespace apart {
namespace {

void report(benchmark::State& state, const ConeTableStats& s, const BlockingTable& t) {
  state.counters["pieces"] = static_cast<double>(s.pieces);
  state.counters["merged_pieces"] = static_cast<double>(s.merged_pieces);
  state.counters["hull_pairs"] = static_cast<double>(s.hull_pairs);
  state.counters["coned_pairs"] = static_cast<double>(s.coned_pairs);
  state.counters["piece_pairs"] = static_cast<double>(s.piece_pairs);
  state.counters["kept_cones"] = static_cast<double>(s.kept_cones);
  state.counters["cells"] = static_cast<double>(t.cell_count());
  state.counters["pieces_s"] = s.pieces_seconds;
  state.counters["cones_s"] = s.cones_seconds;
  state.counters["cells_s"] = s.cells_seconds;
  state.counters["table_s"] = s.table_seconds;
  if (s.cone_arcs) state.counters["cone_arcs"] = static_cast<double>(s.cone_arcs);
  if (s.boundary_arcs) state.counters["boundary_arcs"] = static_cast<double>(s.boundary_arcs);
  if (s.cone_arcs) state.counters["pairs_s"] = s.pairs_seconds, state.counters["overlay_s"] = s.overlay_seconds;
}

// `region_boundaries` off: the cells of every cone circle from every piece pair as given (the
// engine before issue 15); `shortcuts` off: the region boundaries from every piece pair as given
// (no merged pieces, no pairs decided by their hulls). Each beside the default in the same run.
void cone_table(benchmark::State& state, const Assembly& a, bool region_boundaries = true, bool shortcuts = true) {
  std::optional<BlockingTable> last;
  for (auto _ : state) {
    ConeTableStats stats;
    last.emplace(build_cone_table(a, {}, &stats, {.region_boundaries = region_boundaries,
                                                   .merge_pieces = shortcuts && region_boundaries,
                                                   .hull_shortcut = shortcuts && region_boundaries}));
    benchmark::DoNotOptimize(*last);
    report(state, stats, *last);
    state.SetComplexityN(static_cast<int64_t>(stats.piece_pairs));
  }
  state.counters["parts"] = static_cast<double>(a.parts.size());
  if (last) state.counters["regions"] = static_cast<double>(ndbg_regions(*last).size());  // not timed
}

// `small_integers` off: the interval filter and GMP on every pair (the engine before the 128-bit
// path), beside the default in the same run.
void mesh_table(benchmark::State& state, const Assembly& a, const std::vector<Vec3>& directions, bool small_integers = true) {
  size_t triangles = 0;
  for (const Part& p : a.parts) triangles += p.triangle_count();
  MeshTableOptions options;
  options.small_integers = small_integers;
  for (auto _ : state) {
    MeshTableStats stats;
    benchmark::DoNotOptimize(build_mesh_table(a, directions, options, &stats));
    state.counters["face_pairs"] = static_cast<double>(stats.face_pairs);
    state.SetComplexityN(static_cast<int64_t>(stats.face_pairs));
  }
  state.counters["parts"] = static_cast<double>(a.parts.size());
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["directions"] = static_cast<double>(directions.size());
}

void BM_Cones_CubeGrid(benchmark::State& s) { cone_table(s, datasets::cube_grid(static_cast<int>(s.range(0)))); }
void BM_Cones_PlateStack(benchmark::State& s) { cone_table(s, datasets::plate_stack(static_cast<int>(s.range(0)))); }
void BM_Cones_Woodpile(benchmark::State& s) { cone_table(s, datasets::woodpile(static_cast<int>(s.range(0)))); }
void BM_Cones_LogCabin(benchmark::State& s) { cone_table(s, datasets::log_cabin(static_cast<int>(s.range(0)))); }
void BM_ConesAllCircles_CubeGrid(benchmark::State& s) { cone_table(s, datasets::cube_grid(static_cast<int>(s.range(0))), false); }
void BM_ConesAllCircles_PlateStack(benchmark::State& s) { cone_table(s, datasets::plate_stack(static_cast<int>(s.range(0))), false); }
void BM_ConesAllCircles_Woodpile(benchmark::State& s) { cone_table(s, datasets::woodpile(static_cast<int>(s.range(0))), false); }
void BM_ConesAllCircles_LogCabin(benchmark::State& s) { cone_table(s, datasets::log_cabin(static_cast<int>(s.range(0))), false); }
void BM_ConesEveryPair_Woodpile(benchmark::State& s) { cone_table(s, datasets::woodpile(static_cast<int>(s.range(0))), true, false); }
void BM_ConesEveryPair_LogCabin(benchmark::State& s) { cone_table(s, datasets::log_cabin(static_cast<int>(s.range(0))), true, false); }
void BM_Cones_RandomCells(benchmark::State& s) {
  std::mt19937 rng(1);
  cone_table(s, datasets::random_assembly(rng, {static_cast<int>(s.range(0)), static_cast<int>(s.range(0)), false, false}));
}
// The stick maze (issue 15's puzzle class; SGAL's 18-stick run: 259 s, 4,352 faces of its motion
// space): continuous cells, NDBG regions and the verdict (does some cell let a subassembly move).
// Arguments: peg sides, interlocked (1) or separable (0). max_rss_mib is the process's peak so
// far: run one case per process (--benchmark_filter) to read it for that case.
void stick_maze(benchmark::State& state, bool region_boundaries, bool premask = true) {
  const Assembly a = datasets::stick_maze(static_cast<int>(state.range(0)), state.range(1) != 0);
  for (auto _ : state) {
    ConeTableStats stats;
    std::optional<BlockingTable> built;
    try {
      built.emplace(build_cone_table(a, {}, &stats, {.region_boundaries = region_boundaries, .merge_pieces = region_boundaries, .hull_shortcut = region_boundaries, .premask_far_pieces = premask, .memory_limit_bytes = default_memory_limit_bytes()}));
    } catch (const LimitError& e) {
      state.SkipWithError(e.what());
      break;
    }
    const BlockingTable& t = *built;
    size_t moving = 0;
    const PartSet all = all_parts(t.part_count());
    for (size_t c = 0; c < t.cell_count(); ++c) moving += separating_subassembly(t, c, all).has_value();
    report(state, stats, t);
    state.counters["regions"] = static_cast<double>(ndbg_regions(t).size());
    state.counters["separable_cells"] = static_cast<double>(moving);
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["max_rss_mib"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}
void BM_Cones_StickMaze(benchmark::State& s) { stick_maze(s, true); }
void BM_ConesAllCircles_StickMaze(benchmark::State& s) { stick_maze(s, false); }
// The same with every piece pair coned (no far pair left out): the baseline of the premask, run beside it.
void BM_ConesEveryPiecePair_StickMaze(benchmark::State& s) { stick_maze(s, true, false); }
void BM_Meshes26_CubeGrid(benchmark::State& s) {
  mesh_table(s, datasets::cube_grid(static_cast<int>(s.range(0))), cube_directions(3));
}
void BM_Meshes26_LogCabin(benchmark::State& s) {
  mesh_table(s, datasets::log_cabin(static_cast<int>(s.range(0))), cube_directions(3));
}
void BM_Meshes26_Woodpile(benchmark::State& s) {
  mesh_table(s, datasets::woodpile(static_cast<int>(s.range(0))), cube_directions(3));
}
// 11 plates of 8 bolts on a base: 100 parts (the symmetry benchmark's assembly).
void BM_Meshes26_BoltedPlates(benchmark::State& s) {
  mesh_table(s, datasets::bolted_plates(static_cast<int>(s.range(0)), 8), cube_directions(3));
}
void BM_Meshes26Filter_CubeGrid(benchmark::State& s) {
  mesh_table(s, datasets::cube_grid(static_cast<int>(s.range(0))), cube_directions(3), false);
}
void BM_Meshes26Filter_LogCabin(benchmark::State& s) {
  mesh_table(s, datasets::log_cabin(static_cast<int>(s.range(0))), cube_directions(3), false);
}
void BM_Meshes26Filter_Woodpile(benchmark::State& s) {
  mesh_table(s, datasets::woodpile(static_cast<int>(s.range(0))), cube_directions(3), false);
}
void BM_Meshes26Filter_BoltedPlates(benchmark::State& s) {
  mesh_table(s, datasets::bolted_plates(static_cast<int>(s.range(0)), 8), cube_directions(3), false);
}

// The continuous cells grow with the planes of the global cones of pieces far apart.
BENCHMARK(BM_Cones_CubeGrid)->DenseRange(2, 4)->Arg(6)->Arg(8)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity(benchmark::oN);
BENCHMARK(BM_Cones_PlateStack)->DenseRange(1, 4)->Arg(8)->Arg(16)->Arg(32)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity(benchmark::oN);
BENCHMARK(BM_Cones_Woodpile)->DenseRange(3, 18, 3)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity(benchmark::oN);
BENCHMARK(BM_Cones_LogCabin)->DenseRange(6, 24, 6)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity(benchmark::oN);
BENCHMARK(BM_ConesAllCircles_CubeGrid)->DenseRange(2, 4)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity(benchmark::oN);
BENCHMARK(BM_ConesAllCircles_PlateStack)->DenseRange(1, 4)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity(benchmark::oN);
BENCHMARK(BM_ConesAllCircles_Woodpile)->DenseRange(3, 18, 3)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity(benchmark::oN);
BENCHMARK(BM_ConesAllCircles_LogCabin)->DenseRange(6, 24, 6)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity(benchmark::oN);
BENCHMARK(BM_ConesEveryPair_Woodpile)->DenseRange(3, 18, 3)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity(benchmark::oN);
BENCHMARK(BM_ConesEveryPair_LogCabin)->DenseRange(6, 24, 6)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity(benchmark::oN);
BENCHMARK(BM_Cones_RandomCells)->RangeMultiplier(2)->Range(4, 8)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity(benchmark::oN);
BENCHMARK(BM_Cones_StickMaze)->ArgsProduct({{4, 8, 16, 32}, {1, 0}})->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
// The engine before issue 15 on the square-peg maze (issue 15 saw it pass 7.8 GB in 300 s; the
// memory limit now refuses it: the counters then stay empty and the error is printed).
BENCHMARK(BM_ConesAllCircles_StickMaze)->Args({4, 1})->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_ConesEveryPiecePair_StickMaze)->ArgsProduct({{4, 32}, {1}})->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
// The mesh engine up to 1,000 parts (cube grid 10), each beside the filter-and-GMP path.
BENCHMARK(BM_Meshes26_CubeGrid)->DenseRange(2, 4)->Arg(6)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity(benchmark::oN);
BENCHMARK(BM_Meshes26Filter_CubeGrid)->DenseRange(2, 4)->Arg(6)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity(benchmark::oN);
BENCHMARK(BM_Meshes26_LogCabin)->DenseRange(6, 24, 6)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity(benchmark::oN);
BENCHMARK(BM_Meshes26Filter_LogCabin)->DenseRange(6, 24, 6)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity(benchmark::oN);
BENCHMARK(BM_Meshes26_Woodpile)->DenseRange(6, 18, 6)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity(benchmark::oN);
BENCHMARK(BM_Meshes26Filter_Woodpile)->DenseRange(6, 18, 6)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()->Complexity(benchmark::oN);
BENCHMARK(BM_Meshes26_BoltedPlates)->Arg(11)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_Meshes26Filter_BoltedPlates)->Arg(11)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace apart

BENCHMARK_MAIN();
