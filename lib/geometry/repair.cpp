#include "geometry/repair.h"

#include "core/parallel.h"
#include "geometry/internal/solid_checks.h"
#include "model/polygon_triangulation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>

namespace apart {

RepairOptions parse_repairs(const std::vector<std::string>& names) {
  RepairOptions options;
  for (const std::string& name : names) {
    if (name == "collapsed") options.collapsed = true;
    else if (name == "holes") options.holes = true;
    else if (name == "fins") options.fins = true;
    else if (name == "caps") options.caps = true;
    else if (name == "pinches") options.pinches = true;
    else if (name == "all") options.collapsed = options.caps = options.fins = options.pinches = options.holes = true;
    else throw std::invalid_argument("unknown repair '" + name + "' (expected collapsed, caps, fins, pinches, holes or all)");
  }
  return options;
}

size_t drop_collapsed_triangles(TriangleMesh& mesh) {
  size_t before = mesh.triangles.size();
  std::erase_if(mesh.triangles, [](const auto& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; });
  return before - mesh.triangles.size();
}

size_t split_caps(TriangleMesh& mesh) {
  // The middle corner of a triangle whose three distinct corners are collinear, if it has one.
  auto middle_of = [&](const std::array<uint32_t, 3>& t) -> std::optional<int> {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return std::nullopt;
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    if (!is_zero(cross(b - a, c - a))) return std::nullopt;
    for (int k = 0; k < 3; ++k) {
      const Vec3 &m = mesh.vertices[t[k]], &p = mesh.vertices[t[(k + 1) % 3]], &q = mesh.vertices[t[(k + 2) % 3]];
      if (dot(p - m, q - m) < 0) return k;
    }
    return std::nullopt;  // two corners on one point: a collapsed triangle, not a cap
  };
  size_t split = 0;
  for (bool progress = true; progress;) {
    progress = false;
    // Directed edge -> the triangles using it, rebuilt after each round of splits.
    std::map<std::pair<uint32_t, uint32_t>, std::vector<size_t>> using_edge;
    for (size_t i = 0; i < mesh.triangles.size(); ++i)
      for (int k = 0; k < 3; ++k) using_edge[{mesh.triangles[i][k], mesh.triangles[i][(k + 1) % 3]}].push_back(i);
    std::vector<bool> dropped(mesh.triangles.size(), false), touched(mesh.triangles.size(), false);
    std::vector<std::array<uint32_t, 3>> added;
    for (size_t i = 0; i < mesh.triangles.size(); ++i) {
      if (touched[i]) continue;
      const auto t = mesh.triangles[i];
      const std::optional<int> k = middle_of(t);
      if (!k) continue;
      // The long edge runs from the corner after the middle one to the one before it (x -> y in
      // the triangle's order); its one neighbour uses it as y -> x.
      const uint32_t m = t[*k], x = t[(*k + 1) % 3], y = t[(*k + 2) % 3];
      const auto other = using_edge.find({y, x});
      if (other == using_edge.end() || other->second.size() != 1 || using_edge[{x, y}].size() != 1) continue;  // not manifold here
      const size_t u = other->second.front();
      if (touched[u] || middle_of(mesh.triangles[u])) continue;  // a cap beside a cap: the next round
      const auto& n = mesh.triangles[u];
      const int at = n[0] == y ? 0 : n[1] == y ? 1 : 2;  // n = (y, x, d) cyclically
      const uint32_t d = n[(at + 2) % 3];
      added.push_back({y, m, d});
      added.push_back({m, x, d});
      dropped[i] = dropped[u] = touched[i] = touched[u] = true;
      ++split, progress = true;
    }
    size_t j = 0;
    std::erase_if(mesh.triangles, [&](const auto&) { return dropped[j++]; });
    mesh.triangles.insert(mesh.triangles.end(), added.begin(), added.end());
  }
  return split;
}

size_t drop_fins(TriangleMesh& mesh) {
  // Key: the corners sorted; value: the triangles on them with their orientation (the cyclic
  // order of the corners, even or odd against the sorted one).
  std::map<std::array<uint32_t, 3>, std::vector<std::pair<size_t, bool>>> on_corners;
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    std::array<uint32_t, 3> sorted = t;
    std::sort(sorted.begin(), sorted.end());
    const size_t first = static_cast<size_t>(std::find(t.begin(), t.end(), sorted[0]) - t.begin());
    const bool even = t[(first + 1) % 3] == sorted[1];
    on_corners[sorted].push_back({i, even});
  }
  std::vector<bool> drop(mesh.triangles.size(), false);
  size_t pairs = 0;
  for (const auto& [corners, list] : on_corners) {
    std::vector<size_t> even, odd;
    for (const auto& [i, e] : list) (e ? even : odd).push_back(i);
    for (size_t k = 0; k < std::min(even.size(), odd.size()); ++k) drop[even[k]] = drop[odd[k]] = true, ++pairs;
  }
  size_t i = 0;
  std::erase_if(mesh.triangles, [&](const auto&) { return drop[i++]; });
  return pairs;
}

namespace {

// Smallest of the three corner sines of a triangle, in floating point (a shape measure only).
double worst_corner(const TriangleMesh& mesh, uint32_t a, uint32_t b, uint32_t c) {
  auto d = [&](uint32_t i, uint32_t j, int k) { return to_double(mesh.vertices[j][k] - mesh.vertices[i][k]); };
  double worst = 1;
  const uint32_t corner[3][3] = {{a, b, c}, {b, c, a}, {c, a, b}};
  for (const auto& t : corner) {
    double u[3], v[3];
    for (int k = 0; k < 3; ++k) u[k] = d(t[0], t[1], k), v[k] = d(t[0], t[2], k);
    double cx = u[1] * v[2] - u[2] * v[1], cy = u[2] * v[0] - u[0] * v[2], cz = u[0] * v[1] - u[1] * v[0];
    double nu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]), nv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    double s = nu > 0 && nv > 0 ? std::sqrt(cx * cx + cy * cy + cz * cz) / (nu * nv) : 0;
    worst = std::min(worst, s);
  }
  return worst;
}

// Fan apexes of a hole loop, best shaped first (largest worst corner sine).
std::vector<size_t> fan_apexes_by_shape(const TriangleMesh& mesh, const std::vector<uint32_t>& loop) {
  std::vector<std::pair<double, size_t>> scored;
  for (size_t apex = 0; apex < loop.size(); ++apex) {
    double score = 1;
    for (size_t k = 1; k + 1 < loop.size(); ++k)
      score = std::min(score, worst_corner(mesh, loop[apex], loop[(apex + k) % loop.size()], loop[(apex + k + 1) % loop.size()]));
    scored.emplace_back(-score, apex);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<size_t> order;
  for (const auto& [score, apex] : scored) order.push_back(apex);
  return order;
}

std::vector<std::array<uint32_t, 3>> fan(const std::vector<uint32_t>& loop, size_t apex) {
  std::vector<std::array<uint32_t, 3>> triangles;
  for (size_t k = 1; k + 1 < loop.size(); ++k)
    triangles.push_back({loop[apex], loop[(apex + k) % loop.size()], loop[(apex + k + 1) % loop.size()]});
  return triangles;
}

}  // namespace

namespace {

// The loop's area vector (twice its vector area, along its right-hand normal) where every corner
// lies in the plane it spans, exactly; none for a loop that is not planar or has no area.
std::optional<Vec3> planar_normal(const TriangleMesh& mesh, const std::vector<uint32_t>& loop) {
  const Vec3& o = mesh.vertices[loop[0]];
  Vec3 normal{};
  for (size_t k = 1; k + 1 < loop.size(); ++k) normal = normal + cross(mesh.vertices[loop[k]] - o, mesh.vertices[loop[k + 1]] - o);
  if (is_zero(normal)) return std::nullopt;
  for (uint32_t v : loop)
    if (dot(normal, mesh.vertices[v] - o) != 0) return std::nullopt;
  return normal;
}

// A planar loop's polygon triangulated exactly in its plane (projected along the normal's
// largest axis, which keeps it simple), the triangles turning as the loop runs. None where the
// projection is not a simple polygon.
std::optional<std::vector<std::array<uint32_t, 3>>> planar_fill(const TriangleMesh& mesh, const std::vector<uint32_t>& loop, const Vec3& normal) {
  auto magnitude = [](const Rational& r) { return r < 0 ? Rational(-r) : r; };
  const Rational nx = magnitude(normal.x), ny = magnitude(normal.y), nz = magnitude(normal.z);
  const int drop = nz >= nx && nz >= ny ? 2 : nx >= ny ? 0 : 1;
  // (y, z), (z, x), (x, y): counter-clockwise seen from the dropped axis' positive side.
  std::vector<Vec2> ring;
  for (uint32_t v : loop) {
    const Vec3& p = mesh.vertices[v];
    ring.push_back(drop == 0 ? Vec2{p.y, p.z} : drop == 1 ? Vec2{p.z, p.x} : Vec2{p.x, p.y});
  }
  std::vector<std::array<uint32_t, 3>> triangles;
  if (!triangulate_simple_ring(ring, triangles)) return std::nullopt;
  const bool reverse = normal[drop] < 0;  // the loop runs clockwise in the projection
  for (auto& t : triangles) {
    if (reverse) std::swap(t[1], t[2]);
    for (auto& i : t) i = loop[i];
  }
  return triangles;
}

// A non-planar loop's patch (internal::hole_patch), turned to run as the loop does and in the
// mesh's vertex indices. `third` gives, for each loop edge, the far corner of the triangle across it.
std::vector<std::array<uint32_t, 3>> curved_patch(const TriangleMesh& mesh, const std::vector<uint32_t>& loop,
                                                  const std::map<std::pair<uint32_t, uint32_t>, uint32_t>& third) {
  std::vector<Vec3> points, thirds;
  for (size_t k = 0; k < loop.size(); ++k) {
    points.push_back(mesh.vertices[loop[k]]);
    thirds.push_back(mesh.vertices[third.at({loop[(k + 1) % loop.size()], loop[k]})]);
  }
  std::vector<std::array<uint32_t, 3>> patch = internal::hole_patch(points, thirds);
  // Which way the patch turns: a triangle on the first loop edge holds it as 0 -> 1 or 1 -> 0.
  bool reverse = false;
  for (const auto& t : patch)
    for (int k = 0; k < 3; ++k)
      if (t[k] == 1 && t[(k + 1) % 3] == 0) reverse = true;
  for (auto& t : patch) {
    if (reverse) std::swap(t[1], t[2]);
    for (auto& i : t) i = loop[i];
  }
  return patch;
}

size_t added_crossings(const TriangleMesh& mesh, const std::vector<std::array<uint32_t, 3>>& fill) {
  TriangleMesh copy = mesh;
  copy.triangles.insert(copy.triangles.end(), fill.begin(), fill.end());
  return internal::self_intersections(copy).pairs;
}

}  // namespace

HoleFills fill_holes(TriangleMesh& mesh, size_t max_fan_edges) {
  // Most solids are closed: every directed edge has its opposite (sorted keys, no maps).
  {
    std::vector<uint64_t> edges;
    edges.reserve(3 * mesh.triangles.size());
    for (const auto& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) edges.push_back(uint64_t(t[k]) << 32 | t[(k + 1) % 3]);
    std::sort(edges.begin(), edges.end());
    if (std::all_of(edges.begin(), edges.end(), [&](uint64_t e) { return std::binary_search(edges.begin(), edges.end(), e << 32 | e >> 32); }))
      return {};
  }
  // Directed edges without their opposite are boundary edges; the hole runs the other way.
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> third;  // edge -> far corner of its triangle
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) directed[{t[k], t[(k + 1) % 3]}]++, third[{t[k], t[(k + 1) % 3]}] = t[(k + 2) % 3];
  std::map<uint32_t, std::vector<uint32_t>> next;  // hole loop: b -> a for each boundary edge a -> b
  for (const auto& [edge, count] : directed)
    if (!directed.count({edge.second, edge.first})) next[edge.second].push_back(edge.first);
  HoleFills fills;
  std::map<uint32_t, bool> used;
  for (const auto& [start, outs] : next) {
    if (used[start] || outs.size() != 1) continue;
    std::vector<uint32_t> loop{start};
    bool closed = false;
    while (loop.size() <= next.size()) {
      auto it = next.find(loop.back());
      if (it == next.end() || it->second.size() != 1) break;  // not a simple loop: leave it
      uint32_t v = it->second.front();
      if (v == start) {
        closed = true;
        break;
      }
      loop.push_back(v);
    }
    if (!closed || loop.size() < 3) continue;
    for (uint32_t v : loop) used[v] = true;
    std::vector<std::array<uint32_t, 3>> fill;
    bool patched = false;
    if (loop.size() <= max_fan_edges) {
      // A sliver hole has nearly collinear sides, and some fans fold into the neighbouring faces:
      // take the best-shaped fan that adds the fewest self-intersections (decided exactly).
      size_t chosen = 0, fewest = SIZE_MAX;
      for (size_t apex : fan_apexes_by_shape(mesh, loop)) {
        size_t crossings = added_crossings(mesh, fan(loop, apex));
        if (crossings < fewest) chosen = apex, fewest = crossings;
        if (crossings == 0) break;
      }
      fill = fan(loop, chosen);
    } else {
      // Larger: a face the tessellation lost. In one plane it is that face, triangulated exactly;
      // else a patch of least area and bending. Either is kept only where it cuts nothing.
      const std::optional<Vec3> normal = planar_normal(mesh, loop);
      if (normal) {
        if (auto planar = planar_fill(mesh, loop, *normal)) fill = std::move(*planar);
      } else if (loop.size() <= max_patch_edges) {
        fill = curved_patch(mesh, loop, third);
        patched = true;
      }
      if (fill.empty() || added_crossings(mesh, fill) > 0) {
        ++fills.left_open;
        continue;
      }
    }
    mesh.triangles.insert(mesh.triangles.end(), fill.begin(), fill.end());
    ++fills.filled, fills.largest = std::max(fills.largest, loop.size());
    fills.patched += patched;
  }
  return fills;
}

namespace {

// The triangles on a non-manifold edge a-b paired into the wedges of solid between them, where
// that is decided: sorted by the angle of their third corners about e = b - a, exactly, the
// senses alternate, and each triangle holding the edge as b -> a is paired with the next one
// counter-clockwise about e, across the interior (the outward normal of a triangle with a -> b
// is e x (w - a): it turns counter-clockwise about e, so its interior lies clockwise, and the
// reverse for b -> a). Empty where two third corners lie at one angle (a fin, or two faces
// folded onto each other) or the senses do not alternate: then nothing is split there.
std::vector<std::pair<size_t, size_t>> wedge_pairs(const TriangleMesh& mesh, uint32_t a, uint32_t b, const std::vector<std::pair<size_t, bool>>& on_edge) {
  const Vec3& pa = mesh.vertices[a];
  const Vec3 e = mesh.vertices[b] - pa;
  auto third = [&](size_t t) {
    for (uint32_t v : mesh.triangles[t])
      if (v != a && v != b) return mesh.vertices[v] - pa;
    return Vec3{};
  };
  // A basis (r1, r2) of the plane across e, scaled alike: r1 the first triangle's third corner
  // without its part along e, r2 = e x r1. Angles compare by the coordinates' signs and crosses.
  const Vec3 q0 = third(on_edge[0].first);
  const Vec3 r1 = dot(e, e) * q0 - dot(q0, e) * e, r2 = cross(e, r1);
  if (is_zero(r1)) return {};
  struct Around {
    Rational x, y;
    size_t triangle;
    bool a_to_b;
  };
  std::vector<Around> around;
  for (const auto& [t, a_to_b] : on_edge) {
    const Vec3 q = third(t);
    around.push_back({dot(q, r1), dot(q, r2), t, a_to_b});
    if (around.back().x == 0 && around.back().y == 0) return {};  // a corner on the edge's line
  }
  auto upper = [](const Around& p) { return p.y > 0 || (p.y == 0 && p.x > 0); };  // angle in [0, pi)
  auto before = [&](const Around& p, const Around& q) {
    if (upper(p) != upper(q)) return upper(p);
    return p.x * q.y - p.y * q.x > 0;
  };
  std::sort(around.begin(), around.end(), before);
  std::vector<std::pair<size_t, size_t>> pairs;
  const size_t n = around.size();
  for (size_t k = 0; k < n; ++k) {
    const Around &p = around[k], &q = around[(k + 1) % n];
    if (!before(p, q) && !before(q, p)) return {};  // one angle
    if (p.a_to_b == q.a_to_b) return {};            // the senses do not alternate
    if (!p.a_to_b) pairs.emplace_back(p.triangle, q.triangle);
  }
  return pairs;
}

}  // namespace

size_t split_pinched_vertices(TriangleMesh& mesh, size_t* edges_split) {
  // Non-manifold edges first: which two triangles on each bound one wedge of the solid.
  std::map<std::pair<uint32_t, uint32_t>, std::vector<std::pair<size_t, bool>>> on_edges;  // (low, high) -> (triangle, low -> high)
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const uint32_t u = mesh.triangles[t][k], w = mesh.triangles[t][(k + 1) % 3];
      on_edges[{std::min(u, w), std::max(u, w)}].push_back({t, u < w});
    }
  std::map<std::pair<size_t, std::pair<uint32_t, uint32_t>>, size_t> partner;  // (triangle, edge) -> the triangle across its wedge
  size_t split = 0;
  for (const auto& [edge, list] : on_edges) {
    if (list.size() <= 2) continue;
    const auto pairs = wedge_pairs(mesh, edge.first, edge.second, list);
    if (pairs.empty()) continue;
    ++split;
    for (const auto& [s, t] : pairs) partner[{s, edge}] = t, partner[{t, edge}] = s;
  }
  if (edges_split) *edges_split = split;
  // Per vertex, its corners (triangle, corner) joined into fans across the edges they share:
  // two corners at v are in one fan when their triangles both hold an edge from v to some w
  // (on a split edge: when they bound one wedge).
  std::vector<std::vector<std::pair<size_t, int>>> corners(mesh.vertices.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) corners[mesh.triangles[t][k]].push_back({t, k});
  size_t added = 0;
  const size_t original = mesh.vertices.size();
  for (size_t v = 0; v < original; ++v) {
    const auto& at = corners[v];
    if (at.size() < 2) continue;
    std::vector<size_t> fan(at.size());
    for (size_t i = 0; i < fan.size(); ++i) fan[i] = i;
    auto find = [&](size_t i) {
      while (fan[i] != i) i = fan[i] = fan[fan[i]];
      return i;
    };
    std::map<size_t, size_t> corner_of_triangle;
    for (size_t i = 0; i < at.size(); ++i) corner_of_triangle[at[i].first] = i;
    std::map<uint32_t, size_t> first_with_neighbour;  // w -> a corner at v whose triangle holds the edge v-w
    for (size_t i = 0; i < at.size(); ++i) {
      const auto& tri = mesh.triangles[at[i].first];
      for (uint32_t w : {tri[(at[i].second + 1) % 3], tri[(at[i].second + 2) % 3]}) {
        const std::pair<uint32_t, uint32_t> edge{std::min<uint32_t>(static_cast<uint32_t>(v), w), std::max<uint32_t>(static_cast<uint32_t>(v), w)};
        const auto across = partner.find({at[i].first, edge});
        if (across != partner.end()) {
          fan[find(i)] = find(corner_of_triangle.at(across->second));
          continue;
        }
        const auto [it, inserted] = first_with_neighbour.emplace(w, i);
        if (!inserted) fan[find(i)] = find(it->second);
      }
    }
    // The fan of the first corner keeps v; each other fan, in the order of its first corner, a copy.
    std::map<size_t, uint32_t> vertex_of_fan;
    for (size_t i = 0; i < at.size(); ++i) {
      const size_t root = find(i);
      auto found = vertex_of_fan.find(root);
      if (found == vertex_of_fan.end()) {
        uint32_t id = static_cast<uint32_t>(v);
        if (!vertex_of_fan.empty()) {
          id = static_cast<uint32_t>(mesh.vertices.size());
          mesh.vertices.push_back(mesh.vertices[v]);
          ++added;
        }
        found = vertex_of_fan.emplace(root, id).first;
      }
      mesh.triangles[at[i].first][at[i].second] = found->second;
    }
  }
  return added;
}

namespace {

// What the repairs did to one solid, "" for nothing.
std::string repair_solid(TriangleMesh& mesh, const RepairOptions& options) {
  std::string what;
  if (options.collapsed)
    if (size_t n = drop_collapsed_triangles(mesh)) what += std::to_string(n) + " collapsed triangles dropped";
  if (options.caps)
    if (size_t n = split_caps(mesh)) what += (what.empty() ? "" : ", ") + std::to_string(n) + " caps removed (neighbour split at the middle corner)";
  if (options.fins)
    if (size_t n = drop_fins(mesh)) what += (what.empty() ? "" : ", ") + std::to_string(n) + " fins dropped";
  if (options.pinches) {
    size_t edges = 0;
    if (size_t n = split_pinched_vertices(mesh, &edges))
      what += (what.empty() ? "" : ", ") + std::to_string(n) + " pinched vertices split (one per fan of triangles)" +
              (edges ? ", " + std::to_string(edges) + " non-manifold edges split (one per wedge of solid)" : std::string());
  }
  if (options.holes)
    if (const HoleFills fills = fill_holes(mesh, options.max_fan_edges); fills.filled > 0)
      what += (what.empty() ? "" : ", ") + std::to_string(fills.filled) + " holes filled" +
              (fills.largest > options.max_fan_edges ? " (the largest of " + std::to_string(fills.largest) + " edges" +
                                                           (fills.patched ? ", " + std::to_string(fills.patched) + " not planar, patched" : "") + ")"
                                                     : "");
  return what;
}

}  // namespace

// Solids are repaired on all cores, each on its own; the lines are gathered in part order.
RepairLog repair_assembly(Assembly& assembly, const RepairOptions& options) {
  std::vector<std::pair<size_t, size_t>> solids;  // (part, solid)
  for (size_t p = 0; p < assembly.parts.size(); ++p)
    for (size_t s = 0; s < assembly.parts[p].solids.size(); ++s) solids.emplace_back(p, s);
  std::vector<std::string> done(solids.size());
  parallel_for(solids.size(), [&](size_t k) { done[k] = repair_solid(assembly.parts[solids[k].first].solids[solids[k].second], options); });
  RepairLog log;
  for (size_t k = 0; k < solids.size(); ++k)
    if (!done[k].empty())
      log.lines.push_back("part '" + assembly.parts[solids[k].first].name + "' solid " + std::to_string(solids[k].second) + ": " + done[k]);
  place_geometry(assembly);
  return log;
}

}  // namespace apart
