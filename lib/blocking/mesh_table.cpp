#include "blocking/mesh_table.h"

#include "geometry/blocking_cone.h"
#include "geometry/mesh_blocking.h"

#include <iostream>

namespace apart {

BlockingTable build_mesh_table(const Assembly& assembly, const std::vector<Vec3>& directions,
                               const MeshTableOptions& options) {
  std::vector<DirectionCell> cells;
  for (const Vec3& d : directions) cells.push_back({0, primitive(d)});
  std::vector<std::string> names;
  for (const Part& p : assembly.parts) names.push_back(p.name);
  BlockingTable table(names, cells, false);
  for (size_t c = 0; c < cells.size(); ++c) {
    if (options.progress) std::cerr << "\rmesh engine: direction " << c + 1 << "/" << cells.size() << std::flush;
    DirectionProjection projection(assembly, cells[c].representative);
    for (size_t moving = 0; moving < names.size(); ++moving)
      for (size_t obstacle = 0; obstacle < names.size(); ++obstacle) {
        if (obstacle == moving) continue;
        auto relation = projection.relation(obstacle, moving);
        if (relation == DirectionProjection::Relation::free) continue;
        table.add_blocker(moving, c, Scope::global, obstacle);
        if (relation == DirectionProjection::Relation::local) table.add_blocker(moving, c, Scope::local, obstacle);
      }
  }
  if (options.progress) std::cerr << "\n";
  apply_annotations(table, assembly);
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
