#include "blocking/cone_table.h"
#include "blocking/table_annotations.h"

#include "blocking/boundary_cells.h"
#include "blocking/closed_union.h"
#include "blocking/direction_index.h"
#include "blocking/piece_pair_order.h"
#include "core/error.h"
#include "core/integer_vector.h"
#include "core/parallel.h"
#include "geometry/blocking_cone.h"
#include "geometry/merge_convex_pieces.h"
#include "geometry/convolution.h"
#include "geometry/cone_union.h"
#include "geometry/proximity.h"
#include "model/check_topology.h"


#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <unordered_map>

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
  // A pointed cone within a cap narrower than a hemisphere may be `narrow`: the cells strictly
  // inside it, ascending, found through the direction index. Else read from its planes' sides.
  Cap cap;
  bool narrow = false;
  std::vector<uint32_t> inside;
  size_t cursor = 0;  // into `inside`, as the table is filled chunk after chunk
  // A pair read by closure (closed_reading): the cells on the narrow cone's boundary, ascending.
  bool closed_reading = false;
  std::vector<uint32_t> rim;
  size_t rim_cursor = 0;
};

struct PlaneIndex {
  // Keyed by the 64-bit coordinates where they fit (almost always), else by the exact text.
  struct SmallHash {
    size_t operator()(const std::array<int64_t, 3>& v) const {
      uint64_t h = 0x9e3779b97f4a7c15ull;
      for (int64_t c : v) h = (h ^ static_cast<uint64_t>(c)) * 0x100000001b3ull, h ^= h >> 29;
      return static_cast<size_t>(h);
    }
  };
  std::unordered_map<std::array<int64_t, 3>, uint32_t, SmallHash> small;
  std::map<std::string, uint32_t> big;
  std::vector<IntegerVector> planes;  // primitive integer normals, first non-zero positive

  // `normal` a primitive integer vector (a cone's normal).
  std::pair<uint32_t, int8_t> add(const Vec3& normal) {
    IntegerVector p(normal);
    const int first = sgn(p[0]) != 0 ? sgn(p[0]) : sgn(p[1]) != 0 ? sgn(p[1]) : sgn(p[2]);
    if (first < 0) p = IntegerVector(-p[0], -p[1], -p[2]);
    const auto next = static_cast<uint32_t>(planes.size());
    uint32_t index = 0;
    bool inserted = false;
    if (p.fits_small()) {
      auto [it, added] = small.emplace(std::array<int64_t, 3>{p.small(0), p.small(1), p.small(2)}, next);
      index = it->second, inserted = added;
    } else {
      auto [it, added] = big.emplace(to_string(p.to_vec()), next);
      index = it->second, inserted = added;
    }
    if (inserted) planes.push_back(std::move(p));
    return {index, static_cast<int8_t>(first)};
  }
};

// Cones of one obstacle part against one moving part: one per piece pair.
struct PartPairCones {
  size_t obstacle, moving;
  std::vector<IndexedCone> cones;
  // Cones of convolution patches, flat sets whose cones only share boundaries: the pair blocks in
  // the interior of the union of their closures (blocking/closed_union.h), not in the union of
  // the open cones, which misses the directions on those shared boundaries.
  bool closed_reading = false;
  // An intended overlap (ConeTableOptions::intended_overlaps): blocks in every cell, both scopes.
  bool everywhere = false;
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

// A part's convex hull, and which of its pieces hold a vertex of it.
struct PartHull {
  ConvexPiece hull;
  IntegerPiece integers;
  std::vector<size_t> extreme;
  Box3 box;
  bool apart_from(const PartHull& o) const {  // the boxes strictly apart along an axis
    for (int c = 0; c < 3; ++c)
      if (box.max[c] < o.box.min[c] || o.box.max[c] < box.min[c]) return true;
    return false;
  }
};

PartHull part_hull(const std::vector<ConvexPiece>& pieces) {
  std::vector<Vec3> all;
  for (const ConvexPiece& p : pieces) all.insert(all.end(), p.vertices.begin(), p.vertices.end());
  PartHull out;
  if (all.size() < 4) return out;
  const TriangleMesh hull = convex_hull_mesh(all);
  out.hull.vertices = hull.vertices;
  out.box = bounding_box(hull);
  out.integers = integer_piece(out.hull);
  std::set<std::string> corners;
  for (const Vec3& v : out.hull.vertices) corners.insert(to_string(v));
  for (size_t k = 0; k < pieces.size(); ++k)
    if (std::any_of(pieces[k].vertices.begin(), pieces[k].vertices.end(), [&](const Vec3& v) { return corners.count(to_string(v)) > 0; }))
      out.extreme.push_back(k);
  return out;
}

// Two parts apart (their hulls strictly separated) whose piece pairs block on exactly the cone of
// their hulls K: every piece-pair cone lies in K (pieces lie in the hulls), so when the cones of
// the pieces on the hulls' corners alone cover K (cones_cover, exact), all of them together are K
// and the pair blocks exactly on K, globally only (nothing touches). Far parts of many pieces
// (a plate of a stack against one two plates up) then cost a few piece pairs, not all of them.
// Empty when the hulls touch or interleave, or the corner pieces leave part of K uncovered (then
// `failures` counts one: the cover's arrangement was paid for nothing).
std::optional<BlockingCone> hull_shortcut(const std::vector<ConvexPiece>& obstacle, const std::vector<ConvexPiece>& moving,
                                          const PartHull& obstacle_hull, const PartHull& moving_hull,
                                          const std::vector<IntegerPiece>& obstacle_integers, const std::vector<IntegerPiece>& moving_integers,
                                          size_t& failures) {
  const size_t corner_pairs = obstacle_hull.extreme.size() * moving_hull.extreme.size();
  if (corner_pairs == 0 || 2 * corner_pairs > obstacle.size() * moving.size()) return std::nullopt;  // no gain
  // Hulls apart whose boxes meet are rare; the boxes rule out neighbours without a 3D hull.
  if (!obstacle_hull.apart_from(moving_hull)) return std::nullopt;
  BlockingCone whole = blocking_cone_3(obstacle_hull.hull, moving_hull.hull, obstacle_hull.integers, moving_hull.integers);
  if (whole.relation != PieceRelation::separate) return std::nullopt;
  std::vector<BlockingCone> corners;
  for (size_t a : obstacle_hull.extreme)
    for (size_t b : moving_hull.extreme) corners.push_back(blocking_cone_3(obstacle[a], moving[b], obstacle_integers[a], moving_integers[b]));
  if (!cones_cover(corners, whole)) {
    ++failures;
    return std::nullopt;
  }
  return whole;
}

// A patch's cone, the positive hull of its corners: a triangle's three (a face minus a vertex)
// or a parallelogram's four in turn (two edges: e0-g0, e1-g0, e1-g1, e0-g1), which are its rays
// (a flat convex polygon off the origin projects onto a convex polygon with the same corners);
// its normals are the cross products of consecutive rays, turned outwards. No hull. Empty when
// the corners lie in a plane through the origin: a wedge without interior.
template <class Point, class Cross, class Det>
std::optional<std::vector<Point>> patch_normals(const std::vector<Point>& rays, Cross cross_of, Det det_of) {
  const int orientation = det_of(rays[0], rays[1], rays[2]);
  if (orientation == 0) return std::nullopt;
  std::vector<Point> normals;
  for (size_t k = 0; k < rays.size(); ++k) {
    const Point& a = rays[k];
    const Point& b = rays[(k + 1) % rays.size()];
    normals.push_back(orientation > 0 ? cross_of(b, a) : cross_of(a, b));  // n.(other corners) < 0
  }
  return normals;
}

// A part's vertices as integers below 2^40 over one denominator below 2^40 (a clearance's
// 10^-9 grid on a product of a metre: 2^37), for the 128-bit patch cones; denominator 0: none.
constexpr int64_t kWideLimit = int64_t(1) << 40;
IntegerPiece wide_integer_piece(const std::vector<Vec3>& vertices) {
  mpz_class denominator = 1;
  for (const Vec3& v : vertices)
    for (int c = 0; c < 3; ++c) mpz_lcm(denominator.get_mpz_t(), denominator.get_mpz_t(), v[c].get_den_mpz_t());
  IntegerPiece out;
  if (denominator >= kWideLimit) return out;
  for (const Vec3& v : vertices) {
    std::array<int64_t, 3> p{};
    for (int c = 0; c < 3; ++c) {
      const mpz_class x = v[c].get_num() * (denominator / v[c].get_den());
      if (abs(x) >= kWideLimit) return IntegerPiece{};
      p[static_cast<size_t>(c)] = x.get_si();
    }
    out.points.push_back(p);
  }
  out.denominator = denominator.get_si();
  return out;
}

Rational rational_of(__int128 x) {
  const bool negative = x < 0;
  const unsigned __int128 m = negative ? -static_cast<unsigned __int128>(x) : static_cast<unsigned __int128>(x);
  mpz_class z = static_cast<unsigned long>(m >> 64);
  z <<= 64;
  z += static_cast<unsigned long>(static_cast<uint64_t>(m));
  return Rational(negative ? mpz_class(-z) : z);
}

// The patch cone in 128-bit integers where both parts have 40-bit integer forms over a common
// denominator below 2^40: rays below 2^41, normals (cross products) below 2^83, orientation
// determinants below 3 * 2^124, all exact. None where the forms do not fit.
std::optional<BlockingCone> wide_patch_cone(const std::array<std::pair<uint32_t, uint32_t>, 4>& corners, size_t count, const IntegerPiece& ow,
                                            const IntegerPiece& mw) {
  if (ow.denominator == 0 || mw.denominator == 0) return std::nullopt;
  const __int128 common = static_cast<__int128>(ow.denominator / std::gcd(ow.denominator, mw.denominator)) * mw.denominator;
  if (common >= kWideLimit) return std::nullopt;
  using W = std::array<__int128, 3>;
  std::vector<W> rays;
  for (size_t k = 0; k < count; ++k) {
    const auto &a = ow.points[corners[k].first], &b = mw.points[corners[k].second];
    W r{};
    for (size_t c = 0; c < 3; ++c) {
      const __int128 x = a[c] * (common / ow.denominator), y = b[c] * (common / mw.denominator);
      if (x >= kWideLimit || -x >= kWideLimit || y >= kWideLimit || -y >= kWideLimit) return std::nullopt;
      r[c] = x - y;
    }
    rays.push_back(r);
  }
  auto cross_of = [](const W& u, const W& v) { return W{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]}; };
  auto det_of = [&](const W& u, const W& v, const W& w) {
    const W c = cross_of(v, w);
    const __int128 x = u[0] * c[0] + u[1] * c[1] + u[2] * c[2];
    return x < 0 ? -1 : x > 0 ? 1 : 0;
  };
  BlockingCone cone;
  auto normals = patch_normals(rays, cross_of, det_of);
  if (!normals) return cone;
  auto exact = [](W v) {
    auto gcd = [](__int128 a, __int128 b) {
      while (b != 0) a %= b, std::swap(a, b);
      return a;
    };
    __int128 g = 0;
    for (__int128 c : v) g = gcd(g, c < 0 ? -c : c);
    if (g > 1)
      for (__int128& c : v) c /= g;
    return Vec3{rational_of(v[0]), rational_of(v[1]), rational_of(v[2])};
  };
  for (const W& n : *normals) cone.normals.push_back(exact(n));
  for (const W& r : rays) cone.rays.push_back(exact(r));
  return cone;
}

BlockingCone patch_cone(const ConvolutionPatch& p, const PartBoundary& obstacle, const PartBoundary& moving, const IntegerPiece& oi,
                        const IntegerPiece& mi, const IntegerPiece& ow, const IntegerPiece& mw) {
  // Corner order: (a0 - b0, a1 - b0, a2 - b0), (a0 - b0, a0 - b1, a0 - b2) or the parallelogram's.
  std::array<std::pair<uint32_t, uint32_t>, 4> corners{};
  size_t count = 0;
  if (p.obstacle_count == 3) {
    for (size_t k = 0; k < 3; ++k) corners[count++] = {p.obstacle[k], p.moving[0]};
  } else if (p.moving_count == 3) {
    for (size_t k = 0; k < 3; ++k) corners[count++] = {p.obstacle[0], p.moving[k]};
  } else {
    corners = {{{p.obstacle[0], p.moving[0]}, {p.obstacle[1], p.moving[0]}, {p.obstacle[1], p.moving[1]}, {p.obstacle[0], p.moving[1]}}};
    count = 4;
  }
  BlockingCone cone;
  using P = std::array<int64_t, 3>;
  // Both parts over one denominator, coordinates below 2^26: differences below 2^27, cross
  // products below 2^55, determinants in 128 bits.
  const int64_t common = oi.denominator != 0 && mi.denominator != 0 ? std::lcm(oi.denominator, mi.denominator) : 0;
  std::vector<P> rays;
  bool small = common != 0 && common < (int64_t(1) << 26);
  for (size_t k = 0; k < count && small; ++k) {
    const P &a = oi.points[corners[k].first], &b = mi.points[corners[k].second];
    P r{};
    for (size_t c = 0; c < 3 && small; ++c) {
      const int64_t x = a[c] * (common / oi.denominator), y = b[c] * (common / mi.denominator);
      small = std::abs(x) < (int64_t(1) << 26) && std::abs(y) < (int64_t(1) << 26);
      r[c] = x - y;
    }
    rays.push_back(r);
  }
  if (small) {
    auto cross_of = [](const P& u, const P& v) {
      return P{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    };
    auto det_of = [&](const P& u, const P& v, const P& w) {
      const P c = cross_of(v, w);
      const __int128 x = __int128(u[0]) * c[0] + __int128(u[1]) * c[1] + __int128(u[2]) * c[2];
      return x < 0 ? -1 : x > 0 ? 1 : 0;
    };
    auto normals = patch_normals(rays, cross_of, det_of);
    if (!normals) return cone;
    auto reduce = [](P v) {
      int64_t g = 0;
      for (int64_t c : v) g = std::gcd(g, c < 0 ? -c : c);
      if (g > 1)
        for (int64_t& c : v) c /= g;
      return v;
    };
    cone.compact = true;
    for (const P& n : *normals) cone.small_normals.push_back(reduce(n));
    for (const P& r : rays) cone.small_rays.push_back(reduce(r));
    return cone;
  }
  if (std::optional<BlockingCone> wide = wide_patch_cone(corners, count, ow, mw)) return *wide;
  std::vector<Vec3> exact_rays;
  for (size_t k = 0; k < count; ++k) exact_rays.push_back(obstacle.vertices[corners[k].first] - moving.vertices[corners[k].second]);
  auto normals = patch_normals(exact_rays, [](const Vec3& u, const Vec3& v) { return cross(u, v); },
                               [](const Vec3& u, const Vec3& v, const Vec3& w) { return sgn(dot(u, cross(v, w))); });
  if (!normals) return cone;
  for (const Vec3& n : *normals) cone.normals.push_back(primitive(n));
  for (const Vec3& r : exact_rays) cone.rays.push_back(primitive(r));
  return cone;
}

// The closed cone of a triangle of directions (a patch union's, geometry/cone_union.h).
BlockingCone triangle_cone(const std::array<Vec3, 3>& rays) {
  BlockingCone cone;
  const std::vector<Vec3> corners(rays.begin(), rays.end());
  auto normals = patch_normals(corners, [](const Vec3& u, const Vec3& v) { return cross(u, v); },
                               [](const Vec3& u, const Vec3& v, const Vec3& w) { return sgn(dot(u, cross(v, w))); });
  if (!normals) return cone;
  for (const Vec3& n : *normals) cone.normals.push_back(primitive(n));
  cone.rays = corners;
  return cone;
}

// The cones of a part pair apart, from its convolution patches (geometry/convolution.h), in
// parallel. A patch whose corners lie in a plane through the origin spans a wedge without
// interior: the pair's blocked set is the interior of the union of the patches' closed cones (the
// directions of a regular closed set), which the full cones alone give; the wedge goes.
std::vector<BlockingCone> patch_cones(const PartBoundary& obstacle, const PartBoundary& moving, const IntegerPiece& obstacle_integers,
                                      const IntegerPiece& moving_integers, const IntegerPiece& obstacle_wide, const IntegerPiece& moving_wide,
                                      size_t threads = 0) {
  const std::vector<ConvolutionPatch> patches = convolution_patches(obstacle, moving);
  std::vector<BlockingCone> cones(patches.size());
  parallel_for(patches.size(), [&](size_t k) {
    cones[k] = patch_cone(patches[k], obstacle, moving, obstacle_integers, moving_integers, obstacle_wide, moving_wide);
  }, threads);
  return cones;
}

}  // namespace

namespace {

// Part pairs apart (no common point) of which one is not convex are coned from their boundaries'
// convolution (geometry/convolution.h); a part in no other pair needs no convex decomposition at
// all. Touching pairs need the local cones of their contacts: convex pieces.
struct PieceNeeds {
  bool patches = false;
  std::set<std::pair<size_t, size_t>> intended;  // (low, high)
  std::vector<char> touches, convex, needs_pieces;  // parts^2 touches only with patches
};

PieceNeeds piece_needs(const Assembly& assembly, const ConeTableOptions& options) {
  const size_t n = assembly.parts.size();
  PieceNeeds out;
  for (auto [i, j] : options.intended_overlaps) out.intended.insert({std::min(i, j), std::max(i, j)});
  out.patches = options.boundary_patches && assembly.dimension == 3;
  out.touches.assign(out.patches ? n * n : 0, 0), out.convex.assign(n, 0), out.needs_pieces.assign(n, 1);
  for (size_t i = 0; i < n; ++i) {
    const Part& part = assembly.parts[i];
    out.convex[i] = part.convex_pieces || std::all_of(part.placed_solids.begin(), part.placed_solids.end(), [](const TriangleMesh& m) { return is_convex(m); });
  }
  if (!out.patches) return out;
  for (const auto& [i, j] : parts_within(assembly, Rational(0)))
    if (!out.intended.count({std::min(i, j), std::max(i, j)})) out.touches[i * n + j] = out.touches[j * n + i] = 1;  // an intended overlap needs no cones
  for (size_t i = 0; i < n; ++i)
    out.needs_pieces[i] = assembly.parts[i].placed_solids.empty() || out.convex[i] ||
                          std::any_of(out.touches.begin() + static_cast<long>(i * n), out.touches.begin() + static_cast<long>((i + 1) * n), [](char t) { return t != 0; });
  return out;
}

}  // namespace

std::vector<size_t> parts_to_decompose(const Assembly& assembly, const ConeTableOptions& options) {
  const PieceNeeds needs = piece_needs(assembly, options);
  std::vector<size_t> out;
  for (size_t i = 0; i < assembly.parts.size(); ++i)
    if (needs.needs_pieces[i] && !needs.convex[i] && !assembly.parts[i].placed_solids.empty()) out.push_back(i);
  return out;
}

BlockingTable build_cone_table(const Assembly& assembly, const std::vector<Vec3>& directions, ConeTableStats* stats,
                               const ConeTableOptions& options) {
  require_sound_solids(assembly, assembly.source);
  // The time limit, at every progress report and before each part pair's join.
  auto out_of_time = [&options] {
    if (options.deadline && std::chrono::steady_clock::now() > *options.deadline)
      throw LimitError("continuous direction cells: not done within their time limit");
  };
  Reporter report = options.report;
  report.on_progress = [&options, out_of_time](const std::string& stage, size_t done, size_t total) {
    out_of_time();
    options.report.progress(stage, done, total);
  };
  ConeTableStats local_stats;
  ConeTableStats& st = stats ? *stats : local_stats;
  auto start = std::chrono::steady_clock::now();
  const size_t n = assembly.parts.size();
  const PieceNeeds needs = piece_needs(assembly, options);
  const std::vector<char>&touches = needs.touches, &convex = needs.convex, &needs_pieces = needs.needs_pieces;
  auto intended = [&](size_t i, size_t j) { return needs.intended.count({std::min(i, j), std::max(i, j)}) > 0; };
  const bool patches = needs.patches;
  auto by_patches = [&](size_t i, size_t j) { return patches && !intended(i, j) && !touches[i * n + j] && !(convex[i] && convex[j]) && !assembly.parts[i].placed_solids.empty() && !assembly.parts[j].placed_solids.empty(); };
  std::vector<std::vector<ConvexPiece>> pieces;
  for (const Part& part : assembly.parts) {
    report.progress("cone engine: convex pieces", pieces.size(), assembly.parts.size());
    if (!needs_pieces[pieces.size()]) {
      pieces.emplace_back();
      continue;
    }
    std::vector<ConvexPiece> own = convex_pieces(part, assembly.dimension, assembly.source);
    const size_t given = own.size();
    if (options.merge_pieces) own = merge_convex_pieces(std::move(own), assembly.dimension);
    st.merged_pieces += given - own.size();
    st.pieces += own.size();
    pieces.push_back(std::move(own));
  }
  report.progress("cone engine: convex pieces", pieces.size(), assembly.parts.size());
  std::vector<std::optional<PartBoundary>> boundaries(n);
  std::vector<IntegerPiece> boundary_integers(n), boundary_wide(n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j)
      if (i != j && by_patches(i, j) && !boundaries[i]) {
        boundaries[i] = part_boundary(assembly.parts[i]);
        boundary_integers[i] = integer_piece(ConvexPiece{boundaries[i]->vertices});
        if (boundary_integers[i].denominator == 0) boundary_wide[i] = wide_integer_piece(boundaries[i]->vertices);
        ++st.boundary_parts;
      }
  std::vector<std::vector<IntegerPiece>> integers(pieces.size());
  if (assembly.dimension == 3)
    parallel_for(pieces.size(), [&](size_t i) {
      for (const ConvexPiece& piece : pieces[i]) integers[i].push_back(integer_piece(piece));
    });
  // The whole parts' hulls too, for the pairs they decide (hull_shortcut below).
  const bool continuous = directions.empty();
  const bool drop_masked = continuous && assembly.dimension == 3 && options.region_boundaries;
  const bool use_hulls = assembly.dimension == 3 && options.hull_shortcut;
  std::vector<PartHull> hulls(pieces.size());
  if (use_hulls) parallel_for(pieces.size(), [&](size_t i) { hulls[i] = part_hull(pieces[i]); });
  const bool premask = drop_masked && options.premask_far_pieces;
  std::vector<std::vector<PieceBox>> boxes(pieces.size());
  if (premask)
    for (size_t i = 0; i < pieces.size(); ++i)
      for (const ConvexPiece& piece : pieces[i]) boxes[i].push_back(piece_box(piece));
  st.pieces_seconds = since(start);

  start = std::chrono::steady_clock::now();
  // Part pair by part pair, every piece pair's cone, computed in parallel (independent exact
  // hulls). With region boundaries, the cones another cone of the pair masks go at once
  // (masked_cones: they change no blocking), so far-apart parts' many nested cones never pile up.
  size_t total_pairs = 0;
  for (size_t i = 0; i < pieces.size(); ++i)
    for (size_t j = i + 1; j < pieces.size(); ++j)
      if (by_patches(i, j)) ++st.patch_pairs;
      else if (!intended(i, j)) total_pairs += pieces[i].size() * pieces[j].size();
  report.message("cone engine", std::to_string(st.pieces) + " convex pieces, " + std::to_string(total_pairs) +
                                            " piece pairs to cone" + (st.patch_pairs ? "; " + std::to_string(st.patch_pairs) +
                                            " part pairs apart from their boundaries (" + std::to_string(st.boundary_parts) + " parts)" : std::string()));
  // Patch pairs joined (geometry/cone_union.h) in parallel, a pair a job: its patches, those no
  // other masks, their union's boundary for the cells and its triangles for the fill.
  const bool join_patches = drop_masked && options.project_patch_unions;
  struct JoinedPair {
    std::vector<BlockingCone> cones;  // the union's triangles
    std::vector<GreatArc> boundary;
    size_t patches = 0;
    double patch_seconds = 0, masking_seconds = 0, union_seconds = 0;
  };
  std::map<std::pair<size_t, size_t>, JoinedPair> joined_pairs;
  if (join_patches) {
    std::vector<std::pair<size_t, size_t>> list;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j)
        if (by_patches(i, j)) list.emplace_back(i, j);
    std::vector<JoinedPair> joined(list.size());
    std::mutex progress;
    size_t finished = 0;
    parallel_for(list.size(), [&](size_t k) {
      out_of_time();
      const auto [i, j] = list[k];
      JoinedPair& out = joined[k];
      auto t = std::chrono::steady_clock::now();
      std::vector<BlockingCone> cones = patch_cones(*boundaries[i], *boundaries[j], boundary_integers[i], boundary_integers[j], boundary_wide[i], boundary_wide[j], 1);
      out.patches = cones.size();
      out.patch_seconds = since(t), t = std::chrono::steady_clock::now();
      const std::vector<bool> masked = masked_cones(cones);
      out.masking_seconds = since(t), t = std::chrono::steady_clock::now();
      std::vector<std::vector<Vec3>> rays;
      for (size_t c = 0; c < cones.size(); ++c)
        if (!masked[c] && (cones[c].expand(), !cones[c].normals.empty())) rays.push_back(std::move(cones[c].rays));
      ConeUnion joined_union = cone_union(rays, true, false);
      out.boundary = std::move(joined_union.boundary);
      for (const std::array<Vec3, 3>& triangle : joined_union.triangles) out.cones.push_back(triangle_cone(triangle));
      out.union_seconds = since(t);
      std::lock_guard lock(progress);
      report.progress("cone engine: part pairs apart", ++finished, list.size());
    });
    for (size_t k = 0; k < list.size(); ++k) {
      st.patches += joined[k].patches, st.union_triangles += joined[k].cones.size();
      st.patch_seconds += joined[k].patch_seconds, st.masking_seconds += joined[k].masking_seconds, st.union_seconds += joined[k].union_seconds;
      joined_pairs.emplace(list[k], std::move(joined[k]));
    }
  }
  std::vector<PartPairCones> pairs;  // both orders; the reverse cone is the negated one
  std::vector<std::vector<BlockingCone>> pair_cones;  // per unordered pair, first part the obstacle
  std::vector<std::vector<Cap>> pair_caps;            // their caps (from the rays, before they go)
  std::vector<std::optional<std::vector<GreatArc>>> known_boundaries;  // per unordered pair: a patch pair's union's
  std::vector<Vec3> normals;
  PlaneIndex plane_index;
  size_t done = 0, hull_failures = 0, done_patch_pairs = 0;
  for (size_t i = 0; i < pieces.size(); ++i)
    for (size_t j = i + 1; j < pieces.size(); ++j) {
      const size_t nb = pieces[j].size(), count = pieces[i].size() * nb;
      if (intended(i, j)) {
        pairs.push_back({i, j, {}, false, true});
        pairs.push_back({j, i, {}, false, true});
        pair_cones.emplace_back(), pair_caps.emplace_back(), known_boundaries.emplace_back(std::vector<GreatArc>{});
        continue;
      }
      // Tried while it pays: where the corner pieces seldom cover (parts that interleave, as the
      // stick maze's sticks with their pegs and holes), each failed cover costs an arrangement.
      const bool from_patches = by_patches(i, j);
      if (use_hulls && !from_patches && hull_failures <= 16 + 4 * st.hull_pairs) {
        std::optional<BlockingCone> whole = hull_shortcut(pieces[i], pieces[j], hulls[i], hulls[j], integers[i], integers[j], hull_failures);
        if (whole) {
          pairs.push_back({i, j, {}, false});
          pairs.push_back({j, i, {}, false});
          std::vector<std::array<double, 3>> corners;
          for (const Vec3& r : whole->rays) corners.push_back(unit(r));
          pair_caps.push_back({corners.empty() ? Cap{} : cap_around(corners)});
          whole->rays = {};
          st.planes += whole->normals.size();
          if (!drop_masked) normals.insert(normals.end(), whole->normals.begin(), whole->normals.end());
          pair_cones.push_back({std::move(*whole)});
          known_boundaries.emplace_back();
          ++st.kept_cones, ++st.hull_pairs;
          st.coned_pairs += hulls[i].extreme.size() * hulls[j].extreme.size();
          done += count;
          report.progress("cone engine: piece pairs", done, total_pairs);
          continue;
        }
      }
      // The cones computed: one per piece pair (left empty where the premask skips it), or one
      // per convolution patch.
      std::vector<BlockingCone> cones;
      auto cone_of = [&](size_t k) {
        const ConvexPiece &a = pieces[i][k / nb], &b = pieces[j][k % nb];
        return assembly.dimension == 3 ? blocking_cone_3_compact(a, b, integers[i][k / nb], integers[j][k % nb]) : blocking_cone_2(a, b);
      };
      constexpr size_t kChunk = 4096;  // progress from this thread between chunks: a part pair of CAD holds thousands
      std::optional<std::vector<GreatArc>> known_boundary;
      if (from_patches && join_patches) {
        JoinedPair& joined = joined_pairs.at({i, j});
        cones = std::move(joined.cones);
        known_boundary = std::move(joined.boundary);
      } else if (from_patches) {
        const auto coning = std::chrono::steady_clock::now();
        cones = patch_cones(*boundaries[i], *boundaries[j], boundary_integers[i], boundary_integers[j], boundary_wide[i], boundary_wide[j]);
        st.patch_seconds += since(coning);
        st.patches += cones.size();
        report.progress("cone engine: part pairs apart", ++done_patch_pairs, st.patch_pairs);
      } else if (premask) {
        // Nearest piece pairs first; a far one whose box difference a computed cone already holds
        // is never coned (piece_pair_order.h): left empty, it blocks nothing, as masked_cones would
        // have it. Chunks grow with the cones computed, so the first wide cones mask early.
        cones.resize(count);
        const PiecePairOrder order(boxes[i], boxes[j]);
        std::vector<PiecePairOrder::Masker> maskers;
        for (size_t from = 0; from < count;) {
          const size_t to = std::min(count, from + std::clamp<size_t>(maskers.size(), 8, kChunk));
          std::vector<char> skip(to - from, 0);
          parallel_for(to - from, [&](size_t r) {
            const size_t k = order.order()[from + r];
            thread_local size_t hint = 0;
            skip[r] = order.masked_by_any(k, maskers, hint);
            if (!skip[r]) cones[k] = cone_of(k);
          }, to - from < 64 ? 1 : 0);  // a thread costs more than a few cones
          for (size_t r = 0; r < to - from; ++r) {
            const BlockingCone& cone = cones[order.order()[from + r]];
            if (skip[r]) ++st.premasked_pairs;
            else if (cone.relation != PieceRelation::overlapping && cone.normal_count() > 0) maskers.push_back(PiecePairOrder::masker(cone));
          }
          st.coned_pairs += (to - from) - static_cast<size_t>(std::count(skip.begin(), skip.end(), 1));
          done += to - from;
          report.progress("cone engine: piece pairs", done, total_pairs);
          from = to;
        }
      } else {
        st.coned_pairs += count;
        cones.resize(count);
        for (size_t from = 0; from < count; from += kChunk) {
          const size_t to = std::min(count, from + kChunk);
          parallel_for(to - from, [&](size_t r) { cones[from + r] = cone_of(from + r); });
          done += to - from;
          report.progress("cone engine: piece pairs", done, total_pairs);
        }
      }
      pairs.push_back({i, j, {}, from_patches});
      pairs.push_back({j, i, {}, from_patches});
      pair_cones.emplace_back();
      pair_caps.emplace_back();
      for (const BlockingCone& cone : cones) {
        if (cone.relation == PieceRelation::overlapping)
          throw_input_error(assembly.source, 0, "parts '" + assembly.parts[i].name + "' and '" + assembly.parts[j].name +
                                                    "' overlap (a convex piece of each interpenetrates the other)");
        if (cone.relation == PieceRelation::touching) ++st.contacts;
        st.planes += cone.normal_count();
      }
      const auto masking = std::chrono::steady_clock::now();
      // (A joined patch pair's triangles have disjoint interiors: none masks another.)
      std::vector<bool> masked = drop_masked && !known_boundary ? masked_cones(cones) : std::vector<bool>(cones.size(), false);
      st.masking_seconds += since(masking);
      known_boundaries.push_back(std::move(known_boundary));
      for (size_t k = 0; k < cones.size(); ++k) {
        if (masked[k]) continue;
        cones[k].expand();
        if (!drop_masked) normals.insert(normals.end(), cones[k].normals.begin(), cones[k].normals.end());  // the old cells take every normal
        std::vector<std::array<double, 3>> corners;
        for (const Vec3& r : cones[k].rays) corners.push_back(unit(r));
        pair_caps.back().push_back(corners.empty() ? Cap{} : cap_around(corners));
        cones[k].rays = {};
        pair_cones.back().push_back(std::move(cones[k]));
        ++st.kept_cones;
      }
    }
  st.piece_pairs = total_pairs;
  st.cones_seconds = since(start);
  // The cones the table reads (those kept), by their planes; the reverse pair's negated.
  for (size_t u = 0; u < pair_cones.size(); ++u)
    for (size_t k = 0; k < pair_cones[u].size(); ++k) {
      const BlockingCone& cone = pair_cones[u][k];
      IndexedCone indexed{cone.relation == PieceRelation::touching, {}, pair_caps[u][k], false, {}, 0};
      for (const Vec3& n : cone.normals) indexed.faces.push_back(plane_index.add(n));
      indexed.closed_reading = pairs[2 * u].closed_reading;
      IndexedCone reverse = indexed;
      for (auto& face : reverse.faces) face.second = static_cast<int8_t>(-face.second);
      for (double& c : reverse.cap.centre) c = -c;
      pairs[2 * u].cones.push_back(std::move(indexed));
      pairs[2 * u + 1].cones.push_back(std::move(reverse));
    }

  start = std::chrono::steady_clock::now();
  std::vector<DirectionCell> cells;
  std::vector<CellIncidence> incidences;
  if (continuous && assembly.dimension == 3 && options.region_boundaries) {
    std::vector<char> closed_reading(pair_cones.size());
    for (size_t u = 0; u < pair_cones.size(); ++u) closed_reading[u] = pairs[2 * u].closed_reading;
    // The joints' axes, both senses, as cells of their own: where a screw unscrews (table_annotations.h).
    std::vector<Vec3> axes;
    for (const Annotation& a : assembly.annotations)
      if ((a.kind == "threaded" || a.kind == "fit") && a.axis && !is_zero(*a.axis))
        for (const Vec3& d : {primitive(*a.axis), primitive(Vec3{} - *a.axis)})
          if (std::find(axes.begin(), axes.end(), d) == axes.end()) axes.push_back(d);
    BoundaryCells boundary = boundary_cells(pair_cones, closed_reading, options.project_patch_unions, known_boundaries, axes);
    cells = std::move(boundary.cells), incidences = std::move(boundary.incidences);
    st.cone_arcs = boundary.input_arcs, st.boundary_arcs = boundary.kept_arcs;
    st.pairs_seconds = boundary.pairs_seconds, st.overlay_seconds = boundary.overlay_seconds;
  } else if (continuous) {
    if (assembly.dimension == 3) {
      // Every pair of circles crosses twice: at most 2 C(P, 2) vertices, twice as many edges and
      // about as many faces as vertices.
      const size_t p = plane_index.planes.size(), bound = 4 * p * (p > 0 ? p - 1 : 0) + 2;
      require_table_fits(assembly.parts.size(), bound, 1, options.memory_limit_bytes, assembly.source);
    }
    cells = assembly.dimension == 3 ? sphere_cells(normals) : circle_cells(normals);
    if (assembly.dimension == 2) incidences = circle_incidences(cells.size());
  } else {
    for (const Vec3& d : directions) cells.push_back({0, primitive(d)});
  }
  st.cells_seconds = since(start);

  start = std::chrono::steady_clock::now();
  std::vector<std::string> names;
  for (const Part& p : assembly.parts) names.push_back(p.name);
  require_table_fits(names.size(), cells.size(), 1, options.memory_limit_bytes, assembly.source);
  BlockingTable table(names, cells, continuous);
  table.set_incidences(std::move(incidences));
  // The probes are filled as cells after the table's own, into a table of their own.
  const size_t own_cells = cells.size();
  std::vector<DirectionCell> probe_cells;
  if (continuous)
    for (const Vec3& d : options.probes) probe_cells.push_back({0, primitive(d)});
  BlockingTable probe_table(names, probe_cells, false);
  cells.insert(cells.end(), probe_cells.begin(), probe_cells.end());
  // A narrow cone (the many of far-apart pieces) is tested exactly against the cells the
  // direction index finds near it; a wide one (contacts, near pieces) reads the cells on the
  // sides of its planes: per plane a wide cone uses, the cells on its negative and its positive
  // side (bit sets in 64-bit words), a cone holds the intersection of its faces' sides, a part
  // pair blocks on the union of its cones, word-parallel. Cells are filled a chunk at a time,
  // whole graphs, so that the table stores each distinct graph once and never holds the dense
  // cells x parts x parts matrix. Before, every plane was signed against every cell: planes x
  // cells, 20 s of the 32-gon stick maze's 69 s.
  const size_t cell_words = (cells.size() + 63) / 64;
  std::vector<std::vector<uint64_t>> negative(plane_index.planes.size()), positive(plane_index.planes.size());
    // 64-bit copies of the representatives for the inline 128-bit sign where they fit.
    std::vector<IntegerVector> representatives;
    representatives.reserve(cells.size());
    for (const DirectionCell& c : cells) representatives.emplace_back(c.representative);
    std::vector<std::array<int64_t, 3>> words(cells.size());
    std::vector<uint8_t> small(cells.size());
    for (size_t c = 0; c < cells.size(); ++c)
      if ((small[c] = representatives[c].fits_small())) words[c] = {representatives[c].small(0), representatives[c].small(1), representatives[c].small(2)};
    auto sign = [&](const IntegerVector& plane, size_t d) {
      if (small[d] && plane.fits_small()) {
        const __int128 dot = __int128(plane.small(0)) * words[d][0] + __int128(plane.small(1)) * words[d][1] + __int128(plane.small(2)) * words[d][2];
        return dot < 0 ? -1 : dot > 0 ? 1 : 0;
      }
      return sign_of_dot(plane, representatives[d]);
    };
    // Which way is cheaper for a cone, from measured costs on the stick mazes and the families:
    // a sign of a plane at a cell ~1.5 ns, shared by the cones on that plane; a cell near a
    // cone, found and tested, ~4 ns. So a cone whose planes are its own goes to the index even
    // when wide, one on planes many cones share only when it covers a small part of the sphere.
    std::vector<uint32_t> uses(plane_index.planes.size(), 0);
    for (const PartPairCones& pair : pairs)
      for (const IndexedCone& cone : pair.cones)
        for (const auto& face : cone.faces) ++uses[face.first];
    std::vector<uint8_t> wide_plane(plane_index.planes.size(), 0);
    std::vector<IndexedCone*> narrow;
    for (PartPairCones& pair : pairs)
      for (IndexedCone& cone : pair.cones) {
        double own = 0;
        for (const auto& face : cone.faces) own += 1.0 / uses[face.first];
        const double covered = cone.cap.whole() ? 1 : (1 - std::cos(cone.cap.radius)) / 2;
        cone.narrow = !cone.cap.whole() && 4 * covered < 1.5 * own;
        if (cone.narrow) narrow.push_back(&cone);
        else
          for (const auto& face : cone.faces) wide_plane[face.first] = 1;
      }
    std::vector<std::array<double, 3>> units;
    units.reserve(cells.size());
    for (const DirectionCell& c : cells) units.push_back(unit(c.representative));
    const DirectionIndex index(std::move(units));
    parallel_for(narrow.size(), [&](size_t k) {
      IndexedCone& cone = *narrow[k];
      std::vector<uint32_t> near;
      index.candidates(cone.cap, near);
      for (uint32_t d : near) {
        bool open = true, closed = true;
        for (const auto& face : cone.faces) {
          const int s = sign(plane_index.planes[face.first], d);
          open = open && s == -face.second, closed = closed && s != face.second;
          if (!closed) break;
        }
        if (open) cone.inside.push_back(d);
        else if (closed && cone.closed_reading) cone.rim.push_back(d);
      }
      std::sort(cone.inside.begin(), cone.inside.end());  // read in cell order, chunk after chunk
      std::sort(cone.rim.begin(), cone.rim.end());
    });
    parallel_for(plane_index.planes.size(), [&](size_t k) {
      if (!wide_plane[k]) return;
      const IntegerVector& plane = plane_index.planes[k];
      std::vector<uint64_t> &neg = negative[k], &pos = positive[k];
      neg.assign(cell_words, 0), pos.assign(cell_words, 0);
      for (size_t d = 0; d < cells.size(); ++d) {
        const int s = sign(plane, d);
        neg[d / 64] |= uint64_t(s < 0) << (d % 64);
        pos[d / 64] |= uint64_t(s > 0) << (d % 64);
      }
    });
  const size_t parts = names.size(), row_words = table.row_words(), graph_words = 2 * parts * row_words;
  // 64 x 16 cells a chunk: the chunk's graphs stay below a few MiB for hundreds of parts.
  const size_t chunk_words = std::max<size_t>(1, std::min<size_t>(16, (size_t(1) << 22) / std::max<size_t>(1, 64 * graph_words)));
  std::vector<uint64_t> chunk(chunk_words * 64 * graph_words), global(chunk_words), local(chunk_words), inside(chunk_words), closure(chunk_words);
  for (size_t w0 = 0; w0 < cell_words; w0 += chunk_words) {
    const size_t w1 = std::min(cell_words, w0 + chunk_words), first = w0 * 64, last = std::min(cells.size(), w1 * 64);
    std::fill(chunk.begin(), chunk.end(), 0);
    for (PartPairCones& pair : pairs) {
      const uint64_t all = pair.everywhere ? ~uint64_t(0) : 0;
      std::fill(global.begin(), global.end(), all), std::fill(local.begin(), local.end(), all);
      if (pair.closed_reading) std::fill(closure.begin(), closure.end(), 0);
      for (IndexedCone& cone : pair.cones) {
        if (cone.faces.empty()) continue;
        if (cone.narrow) {
          for (; cone.cursor < cone.inside.size() && cone.inside[cone.cursor] < last; ++cone.cursor) {
            const size_t at = cone.inside[cone.cursor] - first;
            global[at / 64] |= uint64_t(1) << (at % 64);
            if (cone.touching) local[at / 64] |= uint64_t(1) << (at % 64);
          }
          for (; cone.rim_cursor < cone.rim.size() && cone.rim[cone.rim_cursor] < last; ++cone.rim_cursor) {
            const size_t at = cone.rim[cone.rim_cursor] - first;
            closure[at / 64] |= uint64_t(1) << (at % 64);
          }
          continue;
        }
        std::fill(inside.begin(), inside.end(), ~uint64_t(0));
        for (const auto& [plane, sense] : cone.faces) {
          const std::vector<uint64_t>& side = sense > 0 ? negative[plane] : positive[plane];
          for (size_t w = w0; w < w1; ++w) inside[w - w0] &= side[w];
        }
        for (size_t w = 0; w < w1 - w0; ++w) global[w] |= inside[w];
        if (cone.touching)
          for (size_t w = 0; w < w1 - w0; ++w) local[w] |= inside[w];
        if (pair.closed_reading) {
          // The closed cone: no face's plane strictly on its outer side.
          std::fill(inside.begin(), inside.end(), ~uint64_t(0));
          for (const auto& [plane, sense] : cone.faces) {
            const std::vector<uint64_t>& outer = sense > 0 ? positive[plane] : negative[plane];
            for (size_t w = w0; w < w1; ++w) inside[w - w0] &= ~outer[w];
          }
          for (size_t w = 0; w < w1 - w0; ++w) closure[w] |= inside[w];
        }
      }
      if (pair.closed_reading)
        // Cells on some closed cone's boundary and in no open one: inside the union only where
        // the closed cones holding them cover all around (closed_union.h), exactly.
        for (size_t w = 0; w < w1 - w0; ++w)
          for (uint64_t bits = closure[w] & ~global[w]; bits; bits &= bits - 1) {
            const size_t c = first + w * 64 + static_cast<size_t>(__builtin_ctzll(bits));
            if (c >= cells.size()) break;
            std::vector<std::vector<IntegerVector>> holding;
            for (const IndexedCone& cone : pair.cones) {
              if (cone.faces.empty() || !std::all_of(cone.faces.begin(), cone.faces.end(), [&](const auto& face) {
                    return sign(plane_index.planes[face.first], c) != face.second;
                  }))
                continue;
              holding.emplace_back();
              for (const auto& [plane, sense] : cone.faces) {
                const IntegerVector& p = plane_index.planes[plane];
                holding.back().push_back(sense > 0 ? p : IntegerVector(-p[0], -p[1], -p[2]));
              }
            }
            if (inside_union_of_closed_cones(representatives[c], holding)) global[w] |= uint64_t(1) << (c - first - w * 64);
          }
      const size_t offset = pair.moving * row_words + pair.obstacle / 64;
      const uint64_t bit = uint64_t(1) << (pair.obstacle % 64);
      for (size_t w = 0; w < w1 - w0; ++w) {
        for (uint64_t bits = global[w]; bits; bits &= bits - 1)
          chunk[(w * 64 + static_cast<size_t>(__builtin_ctzll(bits))) * graph_words + offset] |= bit;
        for (uint64_t bits = local[w]; bits; bits &= bits - 1)
          chunk[(w * 64 + static_cast<size_t>(__builtin_ctzll(bits))) * graph_words + parts * row_words + offset] |= bit;
      }
    }
    for (size_t c = first; c < last; ++c)
      (c < own_cells ? table : probe_table).set_cell(c < own_cells ? c : c - own_cells, chunk.data() + (c - first) * graph_words);
    require_table_fits(table, options.memory_limit_bytes, assembly.source);
    report.progress("cone engine: blocking graphs", std::min(last, own_cells), own_cells);
  }
  apply_annotations(table, assembly);
  if (!probe_cells.empty()) {
    apply_annotations(probe_table, assembly);
    table.set_probes(std::make_shared<const BlockingTable>(std::move(probe_table)));
  }
  st.table_seconds = since(start);
  return table;
}

}  // namespace apart
