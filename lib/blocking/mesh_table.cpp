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
  // Before the work: the cells and their graphs' row indices, one row each (the rows' own bytes
  // are known as they are stored, and checked then).
  require_table_fits(names.size(), cells.size(), cells.size(), options.memory_limit_bytes, assembly.source, 1);
  BlockingTable table(names, cells, false);
  const auto start = std::chrono::steady_clock::now();
  const ExactBoundary boundary(assembly);

  // Each direction's blocking pairs become the rows of its graph as lists of blockers, and the
  // projection is dropped at once: at 10^5 parts a graph as bits would be 2.5 GB, and the
  // projections' pair maps are the largest thing held.
  using Rows = std::vector<std::vector<uint32_t>>;
  std::vector<Rows> rows(cells.size());
  std::vector<MeshTableStats> counted(cells.size());
  std::atomic<size_t> done = 0;
  std::mutex progress;
  const size_t threads = options.threads ? options.threads : default_threads();
  const size_t parts = names.size();
  parallel_for(
      cells.size(),
      [&](size_t c) {
        const DirectionProjection projection(boundary, cells[c].representative, options.small_integers);
        counted[c].face_pairs = projection.witness_tests(), counted[c].small_integers = projection.small_integer_tests(),
        counted[c].exact = projection.exact_tests();
        Rows& graph = rows[c];
        graph.resize(2 * parts);
        // The pairs come in order of their obstacles: each row's list is in increasing order.
        for (const auto& [obstacle, moving, relation] : projection.blocking_pairs()) {
          if (obstacle == moving) continue;
          graph[moving].push_back(obstacle);
          if (relation == DirectionProjection::Relation::local) graph[parts + moving].push_back(obstacle);
        }
        size_t finished = ++done;
        if (options.report.wants_progress()) {
          std::lock_guard lock(progress);
          options.report.progress("mesh engine", finished, cells.size());
        }
      },
      threads);
  MeshTableStats local;
  MeshTableStats& st = stats ? *stats : local;
  for (const MeshTableStats& c : counted) st.face_pairs += c.face_pairs, st.small_integers += c.small_integers, st.exact += c.exact;
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  {
    std::ostringstream summary;
    summary << st.face_pairs << " face pairs tested (" << st.small_integers << " on 128-bit integers), " << st.exact
            << " decided on big integers (filter failed), " << std::fixed
            << std::setprecision(2) << st.seconds << " s on " << threads << " threads";
    options.report.message("mesh engine", summary.str());
  }
  for (size_t c = 0; c < cells.size(); ++c) {
    table.set_cell(c, rows[c]);
    Rows().swap(rows[c]);  // in the table now
    require_table_fits(table, options.memory_limit_bytes, assembly.source);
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
