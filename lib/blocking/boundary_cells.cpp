#include "blocking/boundary_cells.h"

#include "core/integer_vector.h"
#include "core/parallel.h"

#include <algorithm>
#include <map>
#include <tuple>

namespace apart {
namespace {

Vec3 negated(const Vec3& v) { return Rational(-1) * v; }

Vec3 some_perpendicular(const Vec3& n) {
  Vec3 axis = n.x == 0 ? Vec3{1, 0, 0} : Vec3{0, 0, 1};
  if (is_zero(cross(n, axis))) axis = Vec3{0, 1, 0};
  return cross(n, axis);
}

// Counter-clockwise order about n, starting at u.
struct AngleLess {
  Vec3 n, u, v;
  explicit AngleLess(const Vec3& normal) : n(normal), u(some_perpendicular(normal)), v(cross(normal, u)) {}
  int half(const Vec3& d) const {
    int y = sgn(dot(d, v)), x = sgn(dot(d, u));
    return (y > 0 || (y == 0 && x > 0)) ? 0 : 1;
  }
  bool operator()(const Vec3& a, const Vec3& b) const {
    int ha = half(a), hb = half(b);
    return ha != hb ? ha < hb : sgn(dot(cross(a, b), n)) > 0;
  }
};

// What a part pair does along a direction: bit 0 blocks globally, bit 1 locally.
struct PairRegion {
  std::vector<std::vector<IntegerVector>> cones;
  std::vector<bool> touching;
  uint8_t status(const Vec3& direction) const {
    IntegerVector d(direction);
    uint8_t s = 0;
    for (size_t k = 0; k < cones.size() && s != 3; ++k)
      if (std::all_of(cones[k].begin(), cones[k].end(), [&](const IntegerVector& n) { return sign_of_dot(n, d) < 0; }))
        s |= touching[k] ? 3 : 1;
    return s;
  }
};

// The kept arcs of one part pair (obstacle against moving), `input` set to all of its arcs.
std::vector<GreatArc> region_boundary(const std::vector<BlockingCone>& cones, size_t& input) {
  PairRegion region;
  std::vector<GreatArc> arcs;
  for (const BlockingCone& cone : cones) {
    if (cone.normals.empty()) continue;
    std::vector<GreatArc> own = cone_boundary_arcs(cone.normals);
    if (own.empty()) continue;  // an empty cone
    arcs.insert(arcs.end(), own.begin(), own.end());
    std::vector<IntegerVector> normals;
    for (const Vec3& n : cone.normals) normals.emplace_back(n);
    region.cones.push_back(std::move(normals));
    region.touching.push_back(cone.relation == PieceRelation::touching);
  }
  input = arcs.size();
  if (region.cones.size() <= 1) return arcs;  // one convex cone: all of its rim changes the status
  SphereArrangement arrangement = arrange_great_arcs(arcs);
  std::vector<uint8_t> face(arrangement.faces.size()), edge(arrangement.edges.size());
  for (size_t f = 0; f < face.size(); ++f) face[f] = region.status(arrangement.faces[f].interior);
  for (size_t e = 0; e < edge.size(); ++e) edge[e] = region.status(arrangement.edges[e].interior);
  auto changes = [&](const SphereArrangement::Edge& e, uint8_t s) { return s != face[e.left] || s != face[e.right]; };
  std::vector<bool> keep(edge.size(), false);
  for (size_t e = 0; e < edge.size(); ++e) keep[e] = changes(arrangement.edges[e], edge[e]);
  for (const SphereArrangement::Vertex& v : arrangement.vertices) {
    uint8_t s = region.status(v.point);
    bool lone = std::any_of(v.edges.begin(), v.edges.end(),
                            [&](size_t e) { return s != edge[e] || changes(arrangement.edges[e], s); });
    if (lone)
      for (size_t e : v.edges) keep[e] = true;
  }
  std::vector<GreatArc> kept;
  for (size_t e = 0; e < edge.size(); ++e)
    if (keep[e]) kept.insert(kept.end(), arrangement.edges[e].pieces.begin(), arrangement.edges[e].pieces.end());
  return kept;
}

using ArcKey = std::tuple<std::string, std::string, std::string, bool>;
ArcKey key_of(const GreatArc& a) {
  if (a.full) return {"", "", to_string(primitive(a.normal)), true};
  return {to_string(primitive(a.source)), to_string(primitive(a.target)), to_string(primitive(a.normal)), false};
}

}  // namespace

std::vector<GreatArc> cone_boundary_arcs(const std::vector<Vec3>& given) {
  std::vector<Vec3> normals;
  for (const Vec3& n : given) {
    Vec3 p = primitive(n);
    if (std::find(normals.begin(), normals.end(), negated(p)) != normals.end()) return {};  // n.d < 0 and -n.d < 0
    if (std::find(normals.begin(), normals.end(), p) == normals.end()) normals.push_back(p);
  }
  std::vector<GreatArc> arcs;
  for (size_t a = 0; a < normals.size(); ++a) {
    auto holds = [&](const Vec3& d) {
      for (size_t k = 0; k < normals.size(); ++k)
        if (k != a && dot(normals[k], d) > 0) return false;
      return true;
    };
    // The circle's points where a second face's plane meets it inside the closed cone.
    std::vector<Vec3> rays;
    for (size_t k = 0; k < normals.size(); ++k) {
      if (k == a) continue;
      Vec3 c = primitive(cross(normals[a], normals[k]));
      for (const Vec3& r : {c, negated(c)})
        if (holds(r) && std::find(rays.begin(), rays.end(), r) == rays.end()) rays.push_back(r);
    }
    if (rays.empty()) {
      if (holds(some_perpendicular(normals[a]))) arcs.push_back({{}, {}, normals[a], true});
      continue;
    }
    std::sort(rays.begin(), rays.end(), AngleLess(normals[a]));
    for (size_t i = 0; i < rays.size(); ++i) {
      const Vec3 &s = rays[i], &t = rays[(i + 1) % rays.size()];
      if (holds(point_inside_arc(s, t, normals[a]))) arcs.push_back({s, t, normals[a], false});
    }
  }
  return arcs;
}

BoundaryCells boundary_cells(const std::vector<std::vector<BlockingCone>>& pair_cones) {
  BoundaryCells out;
  std::vector<std::vector<GreatArc>> kept(pair_cones.size());
  std::vector<size_t> input(pair_cones.size(), 0);
  parallel_for(pair_cones.size(), [&](size_t p) { kept[p] = region_boundary(pair_cones[p], input[p]); });
  // Both senses of every pair, each arc once: the reverse pair blocks on the antipodal region,
  // and the arc from -s to -t about the same normal is the antipodal arc.
  std::map<ArcKey, size_t> seen;
  std::vector<GreatArc> arcs;
  for (size_t p = 0; p < kept.size(); ++p) {
    out.input_arcs += 2 * input[p];
    for (const GreatArc& a : kept[p])
      for (const GreatArc& b : {a, GreatArc{negated(a.source), negated(a.target), a.normal, a.full}})
        if (seen.emplace(key_of(b), arcs.size()).second) arcs.push_back(b);
  }
  out.kept_arcs = arcs.size();
  SphereArrangement arrangement = arrange_great_arcs(arcs);
  const uint32_t vertices = static_cast<uint32_t>(arrangement.vertices.size());
  const uint32_t edges = static_cast<uint32_t>(arrangement.edges.size());
  for (const auto& v : arrangement.vertices) out.cells.push_back({0, v.point});
  for (const auto& e : arrangement.edges) out.cells.push_back({1, e.interior});
  for (const auto& f : arrangement.faces) out.cells.push_back({2, f.interior});
  for (uint32_t e = 0; e < edges; ++e) {
    const auto& edge = arrangement.edges[e];
    for (size_t face : {edge.left, edge.right}) {
      out.incidences.push_back({vertices + e, vertices + edges + static_cast<uint32_t>(face)});
      for (size_t end : edge.ends)
        if (end != SphereArrangement::none)
          out.incidences.push_back({static_cast<uint32_t>(end), vertices + edges + static_cast<uint32_t>(face)});
    }
    for (size_t end : edge.ends)
      if (end != SphereArrangement::none) out.incidences.push_back({static_cast<uint32_t>(end), vertices + e});
  }
  std::sort(out.incidences.begin(), out.incidences.end(),
            [](const CellIncidence& a, const CellIncidence& b) { return std::tie(a.lower, a.higher) < std::tie(b.lower, b.higher); });
  out.incidences.erase(std::unique(out.incidences.begin(), out.incidences.end()), out.incidences.end());
  return out;
}

}  // namespace apart
