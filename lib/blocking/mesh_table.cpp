#include "blocking/mesh_table.h"
#include "blocking/table_annotations.h"

#include "core/parallel.h"
#include "geometry/blocking_cone.h"
#include "model/check_topology.h"
#include "geometry/mesh_blocking.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iomanip>
#include <sstream>
#include <mutex>
#include <optional>

namespace apart {

BlockingTable build_mesh_table(const Assembly& assembly, const std::vector<Vec3>& directions,
                               const MeshTableOptions& options, MeshTableStats* stats) {
  require_sound_solids(assembly, assembly.source);  // the projections presume closed, outward solids
  std::vector<DirectionCell> cells;
  for (const Vec3& d : directions) cells.push_back({0, primitive(d)});
  std::vector<std::string> names;
  for (const Part& p : assembly.parts) names.push_back(p.name);
  require_table_fits(names.size(), cells.size(), cells.size(), options.memory_limit_bytes, assembly.source);
  BlockingTable table(names, cells, false);
  const auto start = std::chrono::steady_clock::now();
  const ExactBoundary boundary(assembly);

  std::vector<std::optional<DirectionProjection>> projections(cells.size());
  std::atomic<size_t> done = 0;
  std::mutex progress;
  const size_t threads = options.threads ? options.threads : default_threads();
  parallel_for(
      cells.size(),
      [&](size_t c) {
        projections[c].emplace(boundary, cells[c].representative, options.small_integers);
        size_t finished = ++done;
        if (options.report.wants_progress()) {
          std::lock_guard lock(progress);
          options.report.progress("mesh engine", finished, cells.size());
        }
      },
      threads);
  MeshTableStats local;
  MeshTableStats& st = stats ? *stats : local;
  for (const auto& p : projections)
    st.face_pairs += p->witness_tests(), st.small_integers += p->small_integer_tests(), st.exact += p->exact_tests();
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  {
    std::ostringstream summary;
    summary << st.face_pairs << " face pairs tested (" << st.small_integers << " on 128-bit integers), " << st.exact
            << " decided on big integers (filter failed), " << std::fixed
            << std::setprecision(2) << st.seconds << " s on " << threads << " threads";
    options.report.message("mesh engine", summary.str());
  }
  const size_t words = table.row_words();
  std::vector<uint64_t> graph(2 * names.size() * words);  // one cell's rows: global, then local
  for (size_t c = 0; c < cells.size(); ++c) {
    std::fill(graph.begin(), graph.end(), 0);
    for (const auto& [obstacle, moving, relation] : projections[c]->blocking_pairs()) {
      if (obstacle == moving) continue;
      const uint64_t bit = uint64_t(1) << (obstacle % 64);
      graph[moving * words + obstacle / 64] |= bit;
      if (relation == DirectionProjection::Relation::local) graph[(names.size() + moving) * words + obstacle / 64] |= bit;
    }
    table.set_cell(c, graph.data());
    projections[c].reset();  // its pairs are in the table now
  }
  if (options.annotations) apply_annotations(table, assembly);
  return table;
}

std::vector<Vec3> axis_directions(int dimension) {
  std::vector<Vec3> out = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  if (dimension == 3) out.insert(out.end(), {{0, 0, 1}, {0, 0, -1}});
  return out;
}

std::vector<Vec3> cube_directions(int dimension) {
  std::vector<Vec3> out;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = (dimension == 3 ? -1 : 0); z <= (dimension == 3 ? 1 : 0); ++z)
        if (x || y || z) out.push_back({x, y, z});
  return out;
}

}  // namespace apart
