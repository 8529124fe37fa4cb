#include "blocking/boundary_cells.h"

#include "core/integer_vector.h"
#include "core/parallel.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <type_traits>
#include <map>
#include <tuple>

namespace apart {
namespace {

Vec3 negated(const Vec3& v) { return Rational(-1) * v; }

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
  auto keep = [&](const SphereArrangement& arrangement) {
    std::vector<uint8_t> face(arrangement.faces.size()), edge(arrangement.edges.size());
    for (size_t f = 0; f < face.size(); ++f) face[f] = region.status(arrangement.faces[f].interior);
    for (size_t e = 0; e < edge.size(); ++e) edge[e] = region.status(arrangement.edges[e].interior);
    auto changes = [&](const SphereArrangement::Edge& e, uint8_t s) { return s != face[e.left] || s != face[e.right]; };
    std::vector<bool> kept(edge.size(), false);
    for (size_t e = 0; e < edge.size(); ++e) kept[e] = changes(arrangement.edges[e], edge[e]);
    for (const SphereArrangement::Vertex& v : arrangement.vertices) {
      uint8_t s = region.status(v.point);
      bool lone = std::any_of(v.edges.begin(), v.edges.end(),
                              [&](size_t e) { return s != edge[e] || changes(arrangement.edges[e], s); });
      if (lone)
        for (size_t e : v.edges) kept[e] = true;
    }
    return kept;
  };
  SphereArrangement arrangement = arrange_great_arcs(arcs, keep);
  std::vector<GreatArc> kept;
  for (const SphereArrangement::Edge& e : arrangement.edges) kept.insert(kept.end(), e.pieces.begin(), e.pieces.end());
  return kept;
}

// An arc by its primitive end directions and normal (whole circles: the normal alone).
using ArcKey = std::array<mpz_class, 10>;
ArcKey key_of(const GreatArc& a) {
  ArcKey key;
  auto put = [&](size_t at, const Vec3& v) {
    Vec3 p = primitive(v);
    for (int c = 0; c < 3; ++c) key[at + static_cast<size_t>(c)] = p[c].get_num();
  };
  put(0, a.normal);
  key[3] = a.full ? 1 : 0;
  if (!a.full) put(4, a.source), put(7, a.target);
  return key;
}

}  // namespace

namespace {

// The rims of one cone in integer arithmetic: I = __int128 where every normal's coordinates are
// below 2^15 in magnitude (rays, cross products of two normals, stay below 2^31, the sign tests'
// products below 2^80), GMP integers otherwise. No division anywhere: rays are cross products,
// points inside arcs integer combinations of their ends.
template <class I>
struct ConeRims {
  using V = std::array<I, 3>;
  static V cross(const V& a, const V& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
  static I dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  static int sign(const I& x) { return x > 0 ? 1 : x < 0 ? -1 : 0; }
  static bool zero(const V& a) { return a[0] == 0 && a[1] == 0 && a[2] == 0; }
  static V negated(const V& a) { return {-a[0], -a[1], -a[2]}; }
  static V combine(const I& p, const V& a, const I& q, const V& b) { return {p * a[0] + q * b[0], p * a[1] + q * b[1], p * a[2] + q * b[2]}; }
  static I gcd(I a, I b) {
    if (a < 0) a = -a;
    if (b < 0) b = -b;
    while (b != 0) {
      I r = a % b;
      a = b, b = r;
    }
    return a;
  }
  static V primitive(V v) {
    I g = gcd(gcd(v[0], v[1]), v[2]);
    if (g > 1)
      for (I& c : v) c /= g;
    return v;
  }
  static Rational rational(const I& x) {
    if constexpr (std::is_same_v<I, mpz_class>) return Rational(x);
    else return Rational(static_cast<long>(x));
  }
  static Vec3 vec(const V& v) { return {rational(v[0]), rational(v[1]), rational(v[2])}; }
  static V perpendicular(const V& n) {
    V axis = n[0] == 0 ? V{1, 0, 0} : V{0, 0, 1};
    if (zero(cross(n, axis))) axis = V{0, 1, 0};
    return cross(n, axis);
  }
  // inside the arc from s counter-clockwise about n to t (the sphere arrangement's rule with k = 1)
  static V inside(const V& s, const V& t, const V& n) {
    int turn = sign(dot(cross(s, t), n));
    if (turn > 0) return combine(1, s, 1, t);
    if (turn < 0) return combine(-1, s, -1, t);
    if (dot(s, t) < 0) return cross(n, s);
    return negated(s);
  }

  static std::vector<GreatArc> arcs(const std::vector<V>& given) {
    std::vector<V> normals;
    for (const V& n : given) {
      V p = primitive(n);
      if (std::find(normals.begin(), normals.end(), negated(p)) != normals.end()) return {};  // n.d < 0 and -n.d < 0
      if (std::find(normals.begin(), normals.end(), p) == normals.end()) normals.push_back(p);
    }
    std::vector<GreatArc> out;
    for (size_t a = 0; a < normals.size(); ++a) {
      auto holds = [&](const V& d) {
        for (size_t k = 0; k < normals.size(); ++k)
          if (k != a && dot(normals[k], d) > 0) return false;
        return true;
      };
      // The circle's points where a second face's plane meets it inside the closed cone.
      std::vector<V> rays;
      for (size_t k = 0; k < normals.size(); ++k) {
        if (k == a) continue;
        V c = primitive(cross(normals[a], normals[k]));
        for (const V& r : {c, negated(c)})
          if (holds(r) && std::find(rays.begin(), rays.end(), r) == rays.end()) rays.push_back(r);
      }
      const V& n = normals[a];
      if (rays.empty()) {
        if (holds(perpendicular(n))) out.push_back({{}, {}, vec(n), true});
        continue;
      }
      // counter-clockwise about n from u
      const V u = perpendicular(n), w = cross(n, u);
      auto half = [&](const V& d) {
        int y = sign(dot(d, w)), x = sign(dot(d, u));
        return (y > 0 || (y == 0 && x > 0)) ? 0 : 1;
      };
      std::sort(rays.begin(), rays.end(), [&](const V& p, const V& q) {
        int hp = half(p), hq = half(q);
        return hp != hq ? hp < hq : sign(dot(cross(p, q), n)) > 0;
      });
      for (size_t i = 0; i < rays.size(); ++i) {
        const V &s = rays[i], &t = rays[(i + 1) % rays.size()];
        if (holds(inside(s, t, n))) out.push_back({vec(s), vec(t), vec(n), false});
      }
    }
    return out;
  }
};

}  // namespace

std::vector<GreatArc> cone_boundary_arcs(const std::vector<Vec3>& given) {
  bool small = true;
  std::vector<ConeRims<mpz_class>::V> big;
  for (const Vec3& n : given) {
    Vec3 p = primitive(n);
    big.push_back({p.x.get_num(), p.y.get_num(), p.z.get_num()});
    for (const mpz_class& c : big.back()) small = small && abs(c) < (1 << 15);
  }
  if (!small) return ConeRims<mpz_class>::arcs(big);
  std::vector<ConeRims<__int128>::V> normals;
  for (const auto& v : big) normals.push_back({v[0].get_si(), v[1].get_si(), v[2].get_si()});
  return ConeRims<__int128>::arcs(normals);
}

BoundaryCells boundary_cells(const std::vector<std::vector<BlockingCone>>& pair_cones) {
  BoundaryCells out;
  std::vector<std::vector<GreatArc>> kept(pair_cones.size());
  std::vector<size_t> input(pair_cones.size(), 0);
  auto start = std::chrono::steady_clock::now();
  parallel_for(pair_cones.size(), [&](size_t p) { kept[p] = region_boundary(pair_cones[p], input[p]); });
  out.pairs_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  start = std::chrono::steady_clock::now();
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
  out.overlay_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace apart
