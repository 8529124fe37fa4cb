#include "blocking/cone_table.h"

#include "blocking/boundary_cells.h"
#include "core/error.h"
#include "core/integer_vector.h"
#include "core/parallel.h"
#include "geometry/blocking_cone.h"
#include "model/check_topology.h"

#include <boost/dynamic_bitset.hpp>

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
  std::vector<IntegerVector> planes;  // primitive integer normals, first non-zero positive

  std::pair<uint32_t, int8_t> add(const Vec3& normal) {
    auto [p, sense] = canonical_plane(normal);
    auto [it, inserted] = index.emplace(to_string(p), static_cast<uint32_t>(planes.size()));
    if (inserted) planes.emplace_back(p);
    return {it->second, static_cast<int8_t>(sense)};
  }
};

// Signs of plane . d for every plane, d a primitive integer direction: integer arithmetic.
std::vector<int8_t> signs_of(const PlaneIndex& planes, const Vec3& d) {
  IntegerVector direction(d);
  std::vector<int8_t> out(planes.planes.size());
  for (size_t k = 0; k < planes.planes.size(); ++k) out[k] = static_cast<int8_t>(sign_of_dot(planes.planes[k], direction));
  return out;
}

// Cones of one obstacle part against one moving part: one per piece pair.
struct PartPairCones {
  size_t obstacle, moving;
  std::vector<IndexedCone> cones;
};

// The points of the circle and the arcs between them alternate: each point bounds its two arcs.
std::vector<CellIncidence> circle_incidences(size_t cells) {
  std::vector<CellIncidence> out;
  for (size_t c = 0; c + 1 < cells; c += 2) {
    out.push_back({static_cast<uint32_t>(c), static_cast<uint32_t>(c + 1)});
    out.push_back({static_cast<uint32_t>(c), static_cast<uint32_t>((c + cells - 1) % cells)});
  }
  return out;
}

}  // namespace

BlockingTable build_cone_table(const Assembly& assembly, const std::vector<Vec3>& directions, ConeTableStats* stats,
                               const ConeTableOptions& options) {
  require_sound_solids(assembly, assembly.source);
  ConeTableStats local_stats;
  ConeTableStats& st = stats ? *stats : local_stats;
  auto start = std::chrono::steady_clock::now();
  std::vector<std::vector<ConvexPiece>> pieces;
  for (const Part& part : assembly.parts) {
    options.report.progress("cone engine: convex pieces", pieces.size(), assembly.parts.size());
    pieces.push_back(convex_pieces(part, assembly.dimension, assembly.source));
    st.pieces += pieces.back().size();
  }
  options.report.progress("cone engine: convex pieces", pieces.size(), assembly.parts.size());
  st.pieces_seconds = since(start);

  start = std::chrono::steady_clock::now();
  // Every piece pair's cone, computed in parallel (independent exact hulls), then indexed in order.
  struct PiecePair {
    size_t i, j, a, b;
  };
  std::vector<PiecePair> piece_pairs;
  for (size_t i = 0; i < pieces.size(); ++i)
    for (size_t j = i + 1; j < pieces.size(); ++j)
      for (size_t a = 0; a < pieces[i].size(); ++a)
        for (size_t b = 0; b < pieces[j].size(); ++b) piece_pairs.push_back({i, j, a, b});
  std::vector<BlockingCone> cones(piece_pairs.size());
  options.report.message("cone engine", std::to_string(st.pieces) + " convex pieces, " + std::to_string(piece_pairs.size()) +
                                            " piece pairs to cone");
  parallel_for(piece_pairs.size(), [&](size_t k) {
    const ConvexPiece &a = pieces[piece_pairs[k].i][piece_pairs[k].a], &b = pieces[piece_pairs[k].j][piece_pairs[k].b];
    cones[k] = assembly.dimension == 3 ? blocking_cone_3(a, b) : blocking_cone_2(a, b);
  });
  st.piece_pairs = piece_pairs.size();

  std::vector<PartPairCones> pairs;  // both orders; the reverse cone is the negated one
  std::vector<std::vector<BlockingCone>> pair_cones;  // per unordered pair, first part the obstacle
  std::vector<Vec3> normals;
  PlaneIndex plane_index;
  for (size_t k = 0; k < piece_pairs.size(); ++k) {
    const auto [i, j, a, b] = piece_pairs[k];
    const BlockingCone& cone = cones[k];
    if (pairs.empty() || pairs[pairs.size() - 2].obstacle != i || pairs.back().obstacle != j) {
      pairs.push_back({i, j, {}});
      pairs.push_back({j, i, {}});
      pair_cones.emplace_back();
    }
    if (cone.relation == PieceRelation::overlapping)
      throw_input_error(assembly.source, 0, "parts '" + assembly.parts[i].name + "' and '" + assembly.parts[j].name +
                                                "' overlap (a convex piece of each interpenetrates the other)");
    if (cone.relation == PieceRelation::touching) ++st.contacts;
    normals.insert(normals.end(), cone.normals.begin(), cone.normals.end());
    IndexedCone indexed{cone.relation == PieceRelation::touching, {}};
    for (const Vec3& n : cone.normals) indexed.faces.push_back(plane_index.add(n));
    IndexedCone reverse = indexed;
    for (auto& face : reverse.faces) face.second = static_cast<int8_t>(-face.second);
    pairs[pairs.size() - 2].cones.push_back(std::move(indexed));
    pairs.back().cones.push_back(std::move(reverse));
    pair_cones.back().push_back(cone);
  }
  st.cones_seconds = since(start);

  start = std::chrono::steady_clock::now();
  std::vector<DirectionCell> cells;
  std::vector<CellIncidence> incidences;
  bool continuous = directions.empty();
  if (continuous && assembly.dimension == 3 && options.region_boundaries) {
    BoundaryCells boundary = boundary_cells(pair_cones);
    cells = std::move(boundary.cells), incidences = std::move(boundary.incidences);
    st.cone_arcs = boundary.input_arcs, st.boundary_arcs = boundary.kept_arcs;
    st.pairs_seconds = boundary.pairs_seconds, st.overlay_seconds = boundary.overlay_seconds;
  } else if (continuous) {
    if (assembly.dimension == 3) {
      // Every pair of circles crosses twice: at most 2 C(P, 2) vertices, twice as many edges and
      // about as many faces as vertices.
      const size_t p = plane_index.planes.size(), bound = 4 * p * (p > 0 ? p - 1 : 0) + 2;
      require_table_fits(assembly.parts.size(), bound, options.memory_limit_bytes, assembly.source);
    }
    cells = assembly.dimension == 3 ? sphere_cells(normals) : circle_cells(normals);
    if (assembly.dimension == 2) incidences = circle_incidences(cells.size());
  } else {
    for (const Vec3& d : directions) cells.push_back({0, primitive(d)});
  }
  st.planes = normals.size();
  st.cells_seconds = since(start);

  start = std::chrono::steady_clock::now();
  std::vector<std::string> names;
  for (const Part& p : assembly.parts) names.push_back(p.name);
  require_table_fits(names.size(), cells.size(), options.memory_limit_bytes, assembly.source);
  BlockingTable table(names, cells, continuous);
  table.set_incidences(std::move(incidences));
  // Per plane the cells on its negative and its positive side; a cone (open half-spaces
  // sense * plane . d < 0) holds the intersection of its faces' sides, a part pair blocks on the
  // union of its cones: word-parallel bitset operations instead of a test per cell and cone.
  using CellSet = boost::dynamic_bitset<>;
  std::vector<CellSet> negative(plane_index.planes.size(), CellSet(cells.size())), positive = negative;
  for (size_t c = 0; c < cells.size(); ++c) {
    std::vector<int8_t> signs = signs_of(plane_index, cells[c].representative);
    for (size_t k = 0; k < signs.size(); ++k) {
      if (signs[k] < 0) negative[k].set(c);
      if (signs[k] > 0) positive[k].set(c);
    }
  }
  CellSet global(cells.size()), local(cells.size()), inside(cells.size());
  for (const PartPairCones& pair : pairs) {
    global.reset(), local.reset();
    for (const IndexedCone& cone : pair.cones) {
      if (cone.faces.empty()) continue;
      inside.set();
      for (const auto& [plane, sense] : cone.faces) inside &= sense > 0 ? negative[plane] : positive[plane];
      global |= inside;
      if (cone.touching) local |= inside;
    }
    for (size_t c = global.find_first(); c != CellSet::npos; c = global.find_next(c))
      table.add_blocker(pair.moving, c, Scope::global, pair.obstacle);
    for (size_t c = local.find_first(); c != CellSet::npos; c = local.find_next(c))
      table.add_blocker(pair.moving, c, Scope::local, pair.obstacle);
  }
  apply_annotations(table, assembly);
  st.table_seconds = since(start);
  return table;
}

}  // namespace apart
