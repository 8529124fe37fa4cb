#include "blocking/cone_table.h"

#include "core/error.h"
#include "geometry/blocking_cone.h"

#include <chrono>
#include <map>

namespace apart {
namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}


// Cone normals as (plane, sense) over the distinct planes, so that membership of a cell is a
// lookup of the cell's precomputed signs: n.d < 0 with n = sense * plane.
struct IndexedCone {
  bool touching;
  std::vector<std::pair<uint32_t, int8_t>> faces;
};

struct PlaneIndex {
  std::map<std::string, uint32_t> index;
  std::vector<std::vector<mpz_class>> planes;  // primitive integer normals, first non-zero positive

  std::pair<uint32_t, int8_t> add(const Vec3& normal) {
    auto [p, sense] = canonical_plane(normal);
    auto [it, inserted] = index.emplace(to_string(p), static_cast<uint32_t>(planes.size()));
    if (inserted) planes.push_back({p.x.get_num(), p.y.get_num(), p.z.get_num()});
    return {it->second, static_cast<int8_t>(sense)};
  }
};

// Signs of plane . d for every plane, d a primitive integer direction: integer arithmetic.
std::vector<int8_t> signs_of(const PlaneIndex& planes, const Vec3& d) {
  mpz_class x = d.x.get_num(), y = d.y.get_num(), z = d.z.get_num(), dot;
  std::vector<int8_t> out(planes.planes.size());
  for (size_t k = 0; k < planes.planes.size(); ++k) {
    const auto& n = planes.planes[k];
    dot = n[0] * x + n[1] * y + n[2] * z;
    out[k] = static_cast<int8_t>(sgn(dot));
  }
  return out;
}

// Cones of one obstacle part against one moving part: one per piece pair.
struct PartPairCones {
  size_t obstacle, moving;
  std::vector<IndexedCone> cones;
};

bool inside(const IndexedCone& cone, const std::vector<int8_t>& signs) {
  for (const auto& [plane, sense] : cone.faces)
    if (sense * signs[plane] >= 0) return false;
  return !cone.faces.empty();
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
  PlaneIndex plane_index;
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
          IndexedCone indexed{cone.relation == PieceRelation::touching, {}};
          for (const Vec3& n : cone.normals) indexed.faces.push_back(plane_index.add(n));
          IndexedCone reverse = indexed;
          for (auto& face : reverse.faces) face.second = static_cast<int8_t>(-face.second);
          forward.cones.push_back(std::move(indexed));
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
    std::vector<int8_t> signs = signs_of(plane_index, cells[c].representative);
    for (const PartPairCones& pair : pairs) {
      bool global = false, local = false;
      for (const IndexedCone& cone : pair.cones) {
        if ((global && !cone.touching) || (local && cone.touching) || !inside(cone, signs)) continue;
        global = true;
        local = local || cone.touching;
        if (local) break;
      }
      if (global) table.add_blocker(pair.moving, c, Scope::global, pair.obstacle);
      if (local) table.add_blocker(pair.moving, c, Scope::local, pair.obstacle);
    }
  }
  apply_annotations(table, assembly);
  st.table_seconds = since(start);
  return table;
}

}  // namespace apart
