#include "blocking/boundary_cells.h"
#include "blocking/closed_union.h"

#include "blocking/direction_cap.h"
#include "geometry/cone_union.h"

#include "core/integer_vector.h"
#include "core/parallel.h"

#include <boost/multiprecision/cpp_int.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <type_traits>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <tuple>

namespace apart {
namespace {

Vec3 negated(const Vec3& v) { return Rational(-1) * v; }

// What a part pair does along a direction: bit 0 blocks globally, bit 1 locally.
struct PairRegion {
  std::vector<std::vector<IntegerVector>> cones;
  std::vector<bool> touching;
  // Cones of flat patches (closed_union.h): the region is the interior of the union of their
  // closures, so a direction on the arcs where neighbouring cones meet is inside it.
  bool closed = false;
  // Per cone, a cap holding its closure: a cone whose cap misses a direction is not asked (the
  // exact tests on GMP integers cost; CAD pairs have thousands of cones, each narrow).
  std::vector<Cap> caps;
  uint8_t status(const Vec3& direction) const {
    IntegerVector d(direction);
    const std::array<double, 3> u = unit(direction);
    uint8_t s = 0;
    for (size_t k = 0; k < cones.size() && s != 3; ++k)
      if (caps[k].may_hold(u) && std::all_of(cones[k].begin(), cones[k].end(), [&](const IntegerVector& n) { return sign_of_dot(n, d) < 0; }))
        s |= touching[k] ? 3 : 1;
    if (s != 0 || !closed) return s;
    std::vector<std::vector<IntegerVector>> holding;
    for (size_t k = 0; k < cones.size(); ++k)
      if (caps[k].may_hold(u) && std::all_of(cones[k].begin(), cones[k].end(), [&](const IntegerVector& n) { return sign_of_dot(n, d) <= 0; }))
        holding.push_back(cones[k]);
    return !holding.empty() && inside_union_of_closed_cones(d, holding) ? 1 : 0;
  }
};

// A point strictly inside the arc from s counter-clockwise about n to t: the sub-arcs from s to
// it and from it to t are each shorter than half a circle (the sphere arrangement's rule).
Vec3 inside_arc(const Vec3& s, const Vec3& t, const Vec3& n) {
  const Rational turn = dot(cross(s, t), n);
  if (turn > 0) return s + t;
  if (turn < 0) return negated(s + t);
  if (dot(s, t) < 0) return cross(n, s);
  return negated(s);
}

struct RegionBoundary {
  std::vector<GreatArc> arcs;
  std::vector<Vec3> points;    // directions whose status differs from an arc through them
};

}  // namespace

namespace {

using Small = std::array<int64_t, 3>;
int sign_of(const Small& a, const Small& b) {  // coordinates below 2^62: exact in 128 bits
  const __int128 d = __int128(a[0]) * b[0] + __int128(a[1]) * b[1] + __int128(a[2]) * b[2];
  return d > 0 ? 1 : d < 0 ? -1 : 0;
}
int sign_of(const IntegerVector& a, const IntegerVector& b) { return sign_of_dot(a, b); }
std::array<double, 3> unit_of(const Small& v) {
  std::array<double, 3> u{static_cast<double>(v[0]), static_cast<double>(v[1]), static_cast<double>(v[2])};
  const double length = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& c : u) c /= length;
  return u;
}
std::array<double, 3> unit_of(const IntegerVector& v) { return unit(v.to_vec()); }

template <class V>
std::vector<bool> masked_cones_as(const std::vector<BlockingCone>& cones, std::vector<std::vector<V>> normals, std::vector<std::vector<V>> rays) {
  struct Candidate {
    std::vector<V> normals, rays;
    bool touching;
    Cap cap;
  };
  std::vector<Candidate> all(cones.size());
  std::vector<bool> dropped(cones.size(), false);
  for (size_t c = 0; c < cones.size(); ++c) {
    Candidate& k = all[c];
    k.touching = cones[c].relation == PieceRelation::touching;
    k.normals = std::move(normals[c]), k.rays = std::move(rays[c]);
    if (k.normals.empty()) dropped[c] = true;  // blocks nothing
    std::vector<std::array<double, 3>> corners;
    for (const V& r : k.rays) corners.push_back(unit_of(r));
    k.cap = corners.empty() ? Cap{} : cap_around(corners);
  }
  auto in_closure = [](const Candidate& a, const Candidate& b) {
    for (const V& r : a.rays)
      for (const V& n : b.normals)
        if (sign_of(n, r) > 0) return false;
    return true;
  };
  auto masks = [](const Candidate& b, const Candidate& a) { return b.touching || !a.touching; };
  // Widest first: the wide cones of near pieces mask most others.
  std::vector<size_t> by_width(all.size());
  for (size_t k = 0; k < by_width.size(); ++k) by_width[k] = k;
  std::stable_sort(by_width.begin(), by_width.end(), [&](size_t a, size_t b) { return all[a].cap.radius > all[b].cap.radius; });
  // Only the cones whose cap may hold a's centre can mask a (a's centre is inside a's cone), so
  // those are looked up, about widest first. The order changes only how soon a masker is met: a
  // cone goes when any other masks it (or, the two the same, the one before it).
  // (A few hundred cones are fewer tests than the index's lookups: asked in turn.)
  const bool indexed = all.size() > 512;
  std::optional<CapGrid> grid;  // built only where it is asked
  if (indexed) {
    grid.emplace();
    for (size_t b : by_width) grid->add(all[b].cap);
  }
  for (size_t a = 0; a < all.size(); ++a) {
    if (all[a].rays.empty() || dropped[a]) continue;
    auto masked_by = [&](uint32_t rank) {
      const size_t b = by_width[rank];
      if (b == a || all[b].normals.empty() || !masks(all[b], all[a]) || !all[b].cap.may_hold(all[a].cap.centre) ||
          !in_closure(all[a], all[b]))
        return false;
      const bool same = !all[b].rays.empty() && masks(all[a], all[b]) && in_closure(all[b], all[a]);
      return !same || b < a;
    };
    if (indexed) {
      grid->visit_candidates(all[a].cap.centre, [&](uint32_t rank) {
        if (!masked_by(rank)) return false;
        dropped[a] = true;
        return true;
      });
    } else {
      for (uint32_t rank = 0; rank < by_width.size() && !dropped[a]; ++rank) dropped[a] = masked_by(rank);
    }
  }
  return dropped;
}

}  // namespace

std::vector<bool> masked_cones(const std::vector<BlockingCone>& cones) {
  // On 64-bit coordinates where every cone has them (the cone engine's compact cones: no
  // rational or GMP value for the many cones that go), else on exact integer vectors.
  const Rational limit = Rational(int64_t(1) << 62);
  auto fits = [&](const Vec3& v) { return abs(v.x) < limit && abs(v.y) < limit && abs(v.z) < limit; };
  bool small = true;
  for (const BlockingCone& cone : cones)
    if (!cone.compact)
      small = small && std::all_of(cone.normals.begin(), cone.normals.end(), fits) && std::all_of(cone.rays.begin(), cone.rays.end(), fits);
  if (small) {
    std::vector<std::vector<Small>> normals(cones.size()), rays(cones.size());
    auto to_small = [](const Vec3& v) { return Small{v.x.get_num().get_si(), v.y.get_num().get_si(), v.z.get_num().get_si()}; };
    for (size_t c = 0; c < cones.size(); ++c) {
      if (cones[c].compact) {
        normals[c] = cones[c].small_normals, rays[c] = cones[c].small_rays;
        continue;
      }
      for (const Vec3& n : cones[c].normals) normals[c].push_back(to_small(n));
      for (const Vec3& r : cones[c].rays) rays[c].push_back(to_small(r));
    }
    return masked_cones_as(cones, std::move(normals), std::move(rays));
  }
  // A pair may mix both forms (issue 33: box pieces on integers beside pegs on 15-digit decimals):
  // a compact cone's faces are in small_normals, and read as empty they made it block nothing.
  std::vector<std::vector<IntegerVector>> normals(cones.size()), rays(cones.size());
  auto big = [](const std::array<int64_t, 3>& v) { return IntegerVector(mpz_class(static_cast<long>(v[0])), mpz_class(static_cast<long>(v[1])), mpz_class(static_cast<long>(v[2]))); };
  for (size_t c = 0; c < cones.size(); ++c) {
    if (cones[c].compact) {
      for (const auto& n : cones[c].small_normals) normals[c].push_back(big(n));
      for (const auto& r : cones[c].small_rays) rays[c].push_back(big(r));
      continue;
    }
    for (const Vec3& n : cones[c].normals) normals[c].emplace_back(n);
    for (const Vec3& r : cones[c].rays) rays[c].emplace_back(r);
  }
  return masked_cones_as(cones, std::move(normals), std::move(rays));
}

namespace {

// The kept arcs of one part pair (obstacle against moving), `input` set to all of its arcs.
//
// Before the arrangement, an arc that lies in the open interior of another cone is dropped where
// that cone masks it: the other cone blocks on both sides of the arc, locally too if it touches
// or if the arc's own cone does not, so the arc's cone changes no status bit there (another
// cone's coincident rim is tested on its own). The arc lies in a convex open cone when its ends
// and a point inside it do: each half of it is a positive combination of its ends. (Cones inside
// another of the pair the cone engine drops before: masked_cones.)
RegionBoundary region_boundary(const std::vector<BlockingCone>& cones, size_t& input, bool closed, bool project_union) {
  RegionBoundary out;
  if (closed && project_union) {
    // The interior of a union of closed cones has no isolated free direction (its complement is
    // closed and every point of it bounds the union): its boundary arcs are the whole region
    // boundary (geometry/cone_union.h).
    std::vector<std::vector<Vec3>> rays;
    for (const BlockingCone& cone : cones)
      if (!cone.normals.empty() && !cone.rays.empty()) rays.push_back(cone.rays), input += cone.normals.size();
    out.arcs = union_boundary_arcs(rays);
    return out;
  }
  PairRegion region;
  region.closed = closed;
  std::vector<GreatArc> arcs;
  std::vector<size_t> owner;  // the cone of each arc
  std::vector<Cap> caps;
  for (const BlockingCone& cone : cones) {
    if (cone.normals.empty()) continue;
    std::vector<GreatArc> own = cone_boundary_arcs(cone.normals);
    if (own.empty()) continue;  // an empty cone
    input += own.size();
    std::vector<std::array<double, 3>> corners;
    bool pointed = true;
    for (const GreatArc& arc : own) {
      if (arc.full || arc.source == negated(arc.target)) pointed = false;
      if (!arc.full) corners.push_back(unit(arc.source));
    }
    caps.push_back(pointed ? cap_around(corners) : Cap{});
    arcs.insert(arcs.end(), own.begin(), own.end());
    owner.insert(owner.end(), own.size(), region.cones.size());
    std::vector<IntegerVector> normals;
    for (const Vec3& n : cone.normals) normals.emplace_back(n);
    region.cones.push_back(std::move(normals));
    region.touching.push_back(cone.relation == PieceRelation::touching);
  }
  region.caps = caps;
  if (region.cones.size() <= 1) {  // one convex cone: all of its rim changes the status
    out.arcs = std::move(arcs);
    return out;
  }
  auto strictly_in = [&](size_t k, const IntegerVector& d) {
    return std::all_of(region.cones[k].begin(), region.cones[k].end(), [&](const IntegerVector& n) { return sign_of_dot(n, d) < 0; });
  };
  std::vector<GreatArc> unmasked;
  for (size_t a = 0; a < arcs.size(); ++a) {
    const GreatArc& arc = arcs[a];
    bool masked = false;
    if (!arc.full) {
      const IntegerVector s(arc.source), t(arc.target), m(primitive(inside_arc(arc.source, arc.target, arc.normal)));
      const std::array<double, 3> us = unit(arc.source), ut = unit(arc.target);
      for (size_t k = 0; k < region.cones.size(); ++k) {
        if (k == owner[a] || (!region.touching[k] && region.touching[owner[a]])) continue;
        if (!caps[k].may_hold(us) || !caps[k].may_hold(ut)) continue;
        if (strictly_in(k, s) && strictly_in(k, t) && strictly_in(k, m)) {
          masked = true;
          break;
        }
      }
    }
    if (!masked) unmasked.push_back(arc);
  }
  arcs = std::move(unmasked);
  if (arcs.empty()) return out;
  std::vector<Vec3> points;
  auto keep = [&](const SphereArrangement& arrangement) {
    std::vector<uint8_t> face(arrangement.faces.size()), edge(arrangement.edges.size());
    for (size_t f = 0; f < face.size(); ++f) face[f] = region.status(arrangement.faces[f].interior);
    for (size_t e = 0; e < edge.size(); ++e) edge[e] = region.status(arrangement.edges[e].interior);
    auto changes = [&](const SphereArrangement::Edge& e, uint8_t s) { return s != face[e.left] || s != face[e.right]; };
    std::vector<bool> kept(edge.size(), false);
    for (size_t e = 0; e < edge.size(); ++e) kept[e] = changes(arrangement.edges[e], edge[e]);
    // A vertex whose status differs from an arc through it (the isolated free direction of a
    // square peg, a corner where two cones touch) must stay a cell of its own: a point of the
    // overlay (never merged into the arcs through it).
    for (const SphereArrangement::Vertex& v : arrangement.vertices) {
      uint8_t s = region.status(v.point);
      if (std::any_of(v.edges.begin(), v.edges.end(), [&](size_t e) { return s != edge[e]; })) points.push_back(v.point);
    }
    return kept;
  };
  SphereArrangement arrangement = arrange_great_arcs(arcs, keep);
  for (const SphereArrangement::Edge& e : arrangement.edges) out.arcs.insert(out.arcs.end(), e.pieces.begin(), e.pieces.end());
  out.points = std::move(points);
  return out;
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
using Int256 = boost::multiprecision::number<
    boost::multiprecision::cpp_int_backend<256, 256, boost::multiprecision::signed_magnitude, boost::multiprecision::checked, void>>;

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
    else if constexpr (std::is_same_v<I, __int128>) return Rational(static_cast<long>(x));
    else return x >= std::numeric_limits<long>::min() && x <= std::numeric_limits<long>::max() ? Rational(x.template convert_to<long>())
                                                                                               : Rational(mpz_class(x.str()));
  }
  static Vec3 vec(const V& v) { return {rational(v[0]), rational(v[1]), rational(v[2])}; }
  // inside the arc from s counter-clockwise about n to t (the sphere arrangement's rule with k = 1)
  static V inside(const V& s, const V& t, const V& n) {
    int turn = sign(dot(cross(s, t), n));
    if (turn > 0) return combine(1, s, 1, t);
    if (turn < 0) return combine(-1, s, -1, t);
    if (dot(s, t) < 0) return cross(n, s);
    return negated(s);
  }

  // On the circle of face n, the closed cone is the intersection of the half-circles where each
  // other face's n_k . d <= 0: an arc of at most half the circle, or empty, or (no other circle)
  // the whole circle. Clipped one half-circle at a time: O(faces^2) a cone.
  static bool within(const V& p, const V& s, const V& t, const V& n) {  // closed arc s..t, at most half
    return sign(dot(cross(s, p), n)) >= 0 && sign(dot(cross(p, t), n)) >= 0;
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
      const V& n = normals[a];
      bool clipped = false, empty = false;
      V s{}, t{};
      for (size_t k = 0; k < normals.size() && !empty; ++k) {
        if (k == a) continue;
        const V c = cross(n, normals[k]);  // not made primitive: a gcd costs more than the bits
        // The half-circle from c counter-clockwise about n to -c has n x c at its middle.
        const bool forward = sign(dot(normals[k], cross(n, c))) < 0;
        const V u = forward ? c : negated(c), v = forward ? negated(c) : c;
        if (!clipped) {
          s = u, t = v, clipped = true;
          continue;
        }
        const bool s_in = within(s, u, v, n), t_in = within(t, u, v, n);
        const bool u_in = within(u, s, t, n), v_in = within(v, s, t, n);
        if (!(s_in || u_in) || !(t_in || v_in)) {
          empty = true;
          break;
        }
        const V start = u_in ? u : s, end = v_in ? v : t;
        // Both ends in both arcs; the arc from start to end must be the common part, not its
        // complement (which happens only when the two arcs meet in their ends alone).
        if (zero(cross(start, end)) && sign(dot(start, end)) > 0) {
          empty = true;
          break;
        }
        if (!within(inside(start, end, n), s, t, n) || !within(inside(start, end, n), u, v, n)) {
          empty = true;
          break;
        }
        s = start, t = end;
      }
      if (empty) continue;
      if (!clipped) out.push_back({{}, {}, vec(n), true});
      else out.push_back({vec(primitive(s)), vec(primitive(t)), vec(n), false});
    }
    return out;
  }
};

}  // namespace

std::vector<GreatArc> cone_boundary_arcs(const std::vector<Vec3>& given) {
  // __int128 below 2^15 (as argued above); checked 256-bit integers below 2^40 (rays below 2^81,
  // the within tests' products below 2^204), which throw on overflow all the same; GMP past.
  mpz_class largest = 0;
  std::vector<ConeRims<mpz_class>::V> big;
  for (const Vec3& n : given) {
    Vec3 p = primitive(n);
    big.push_back({p.x.get_num(), p.y.get_num(), p.z.get_num()});
    for (const mpz_class& c : big.back()) largest = std::max<mpz_class>(largest, abs(c));
  }
  if (largest < (1 << 15)) {
    std::vector<ConeRims<__int128>::V> normals;
    for (const auto& v : big) normals.push_back({v[0].get_si(), v[1].get_si(), v[2].get_si()});
    return ConeRims<__int128>::arcs(normals);
  }
  if (largest < mpz_class(1) << 40) {
    std::vector<ConeRims<Int256>::V> normals;
    for (const auto& v : big) normals.push_back({Int256(v[0].get_si()), Int256(v[1].get_si()), Int256(v[2].get_si())});
    try {
      return ConeRims<Int256>::arcs(normals);
    } catch (const std::overflow_error&) {
    }
  }
  return ConeRims<mpz_class>::arcs(big);
}

bool cones_cover(const std::vector<BlockingCone>& parts, const BlockingCone& whole) {
  auto covered = [&](const Vec3& d) { return std::any_of(parts.begin(), parts.end(), [&](const BlockingCone& c) { return c.contains(d); }); };
  if (!whole.rays.empty()) {
    // First a few directions inside whole (the rays' sum, and near each ray): each must be
    // inside a part. Most covers that fail, fail here, without the arrangement.
    Vec3 centre{0, 0, 0};
    for (const Vec3& r : whole.rays) centre = centre + r;
    if (!covered(centre)) return false;
    for (const Vec3& r : whole.rays)
      if (!covered(centre + Rational(8) * r)) return false;
  }
  std::vector<GreatArc> arcs = cone_boundary_arcs(whole.normals);
  if (arcs.empty()) return true;  // an empty cone
  for (const BlockingCone& c : parts) {
    if (c.normals.empty()) continue;
    std::vector<GreatArc> own = cone_boundary_arcs(c.normals);
    arcs.insert(arcs.end(), own.begin(), own.end());
  }
  const SphereArrangement arrangement = arrange_great_arcs(arcs);
  auto same = [&](const Vec3& d) { return covered(d) == whole.contains(d); };
  return std::all_of(arrangement.faces.begin(), arrangement.faces.end(), [&](const auto& f) { return same(f.interior); }) &&
         std::all_of(arrangement.edges.begin(), arrangement.edges.end(), [&](const auto& e) { return same(e.interior); }) &&
         std::all_of(arrangement.vertices.begin(), arrangement.vertices.end(), [&](const auto& v) { return same(v.point); });
}

BoundaryCells boundary_cells(const std::vector<std::vector<BlockingCone>>& pair_cones, const std::vector<char>& closed_reading,
                             bool project_unions, const std::vector<std::optional<std::vector<GreatArc>>>& known,
                             const std::vector<Vec3>& extra_points) {
  BoundaryCells out;
  std::vector<RegionBoundary> kept(pair_cones.size());
  std::vector<size_t> input(pair_cones.size(), 0);
  auto start = std::chrono::steady_clock::now();
  parallel_for(pair_cones.size(), [&](size_t p) {
    if (p < known.size() && known[p]) kept[p].arcs = *known[p], input[p] = known[p]->size();
    else kept[p] = region_boundary(pair_cones[p], input[p], p < closed_reading.size() && closed_reading[p], project_unions);
  });
  out.pairs_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  start = std::chrono::steady_clock::now();
  // Both senses of every pair, each arc once: the reverse pair blocks on the antipodal region,
  // and the arc from -s to -t about the same normal is the antipodal arc.
  std::map<ArcKey, size_t> seen;
  std::vector<GreatArc> arcs;
  std::vector<Vec3> points = extra_points;
  for (size_t p = 0; p < kept.size(); ++p) {
    out.input_arcs += 2 * input[p];
    for (const GreatArc& a : kept[p].arcs)
      for (const GreatArc& b : {a, GreatArc{negated(a.source), negated(a.target), a.normal, a.full}})
        if (seen.emplace(key_of(b), arcs.size()).second) arcs.push_back(b);
    for (const Vec3& v : kept[p].points) points.push_back(v), points.push_back(negated(v));
  }
  out.kept_arcs = arcs.size();
  SphereArrangement arrangement = arrange_great_arcs(arcs, {}, points);
  const uint32_t vertices = static_cast<uint32_t>(arrangement.vertices.size());
  const uint32_t edges = static_cast<uint32_t>(arrangement.edges.size());
  for (const auto& v : arrangement.vertices) out.cells.push_back({0, v.point});
  for (const auto& e : arrangement.edges) out.cells.push_back({1, e.interior});
  for (const auto& f : arrangement.faces) out.cells.push_back({2, f.interior});
  for (uint32_t v = 0; v < vertices; ++v)
    if (arrangement.vertices[v].face != SphereArrangement::none)
      out.incidences.push_back({v, vertices + edges + static_cast<uint32_t>(arrangement.vertices[v].face)});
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
