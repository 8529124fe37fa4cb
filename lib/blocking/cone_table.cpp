#include "blocking/cone_table.h"

#include "core/error.h"
#include "geometry/blocking_cone.h"

#include <chrono>

namespace apart {
namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Cones of one obstacle part against one moving part: one per piece pair.
struct PartPairCones {
  size_t obstacle, moving;
  std::vector<BlockingCone> cones;
};

bool any_contains(const std::vector<BlockingCone>& cones, const Vec3& d, bool contacts_only) {
  for (const BlockingCone& c : cones)
    if ((!contacts_only || c.relation == PieceRelation::touching) && c.contains(d)) return true;
  return false;
}

}  // namespace

BlockingTable build_cone_table(const Assembly& assembly, const std::vector<Vec3>& directions, ConeTableStats* stats) {
  ConeTableStats local_stats;
  ConeTableStats& st = stats ? *stats : local_stats;
  auto start = std::chrono::steady_clock::now();
  std::vector<std::vector<ConvexPiece>> pieces;
  for (const Part& part : assembly.parts) {
    pieces.push_back(convex_pieces(part, assembly.dimension, assembly.source));
    st.pieces += pieces.back().size();
  }
  st.pieces_seconds = since(start);

  start = std::chrono::steady_clock::now();
  std::vector<PartPairCones> pairs;  // both orders; the reverse cone is the negated one
  std::vector<Vec3> normals;
  for (size_t i = 0; i < pieces.size(); ++i)
    for (size_t j = i + 1; j < pieces.size(); ++j) {
      PartPairCones forward{i, j, {}}, backward{j, i, {}};
      for (const ConvexPiece& a : pieces[i])
        for (const ConvexPiece& b : pieces[j]) {
          BlockingCone cone = assembly.dimension == 3 ? blocking_cone_3(a, b) : blocking_cone_2(a, b);
          ++st.piece_pairs;
          if (cone.relation == PieceRelation::overlapping)
            throw_input_error(assembly.source, 0, "parts '" + assembly.parts[i].name + "' and '" + assembly.parts[j].name +
                                                      "' overlap (a convex piece of each interpenetrates the other)");
          if (cone.relation == PieceRelation::touching) ++st.contacts;
          normals.insert(normals.end(), cone.normals.begin(), cone.normals.end());
          BlockingCone reverse = cone;
          for (Vec3& n : reverse.normals) n = Rational(-1) * n;
          forward.cones.push_back(std::move(cone));
          backward.cones.push_back(std::move(reverse));
        }
      pairs.push_back(std::move(forward));
      pairs.push_back(std::move(backward));
    }
  st.cones_seconds = since(start);

  start = std::chrono::steady_clock::now();
  std::vector<DirectionCell> cells;
  bool continuous = directions.empty();
  if (continuous) {
    cells = assembly.dimension == 3 ? sphere_cells(normals) : circle_cells(normals);
  } else {
    for (const Vec3& d : directions) cells.push_back({0, primitive(d)});
  }
  st.planes = normals.size();
  st.cells_seconds = since(start);

  start = std::chrono::steady_clock::now();
  std::vector<std::string> names;
  for (const Part& p : assembly.parts) names.push_back(p.name);
  BlockingTable table(names, cells, continuous);
  for (size_t c = 0; c < cells.size(); ++c) {
    const Vec3& d = cells[c].representative;
    for (const PartPairCones& pair : pairs) {
      if (any_contains(pair.cones, d, false)) table.add_blocker(pair.moving, c, Scope::global, pair.obstacle);
      if (any_contains(pair.cones, d, true)) table.add_blocker(pair.moving, c, Scope::local, pair.obstacle);
    }
  }
  apply_annotations(table, assembly);
  st.table_seconds = since(start);
  return table;
}

}  // namespace apart
