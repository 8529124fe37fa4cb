#include "blocking/direction_cells.h"

#include "core/integer_vector.h"
#include "core/vector_order.h"
#include "geometry/blocking_cone.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <set>

namespace apart {
namespace {

std::vector<Vec3> distinct_planes(const std::vector<Vec3>& normals) {
  std::set<Vec3, Vec3Less> planes;
  for (const Vec3& n : normals)
    if (!is_zero(n)) planes.insert(canonical_plane(n).first);
  return {planes.begin(), planes.end()};
}

Vec3 some_perpendicular(const Vec3& n) {
  Vec3 axis = n.x == 0 ? Vec3{1, 0, 0} : Vec3{0, 0, 1};
  if (is_zero(cross(n, axis))) axis = Vec3{0, 1, 0};
  return cross(n, axis);
}

// Integer arithmetic for the many evaluations: planes and directions as primitive integer vectors.
using Z = mpz_class;
using ZVec = std::array<Z, 3>;
ZVec zvec(const IntegerVector& v) { return {v[0], v[1], v[2]}; }
ZVec zcross(const ZVec& a, const ZVec& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
Z zdot(const ZVec& a, const ZVec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
IntegerVector primitive_z(ZVec v) {
  Z g = 0;
  for (const Z& c : v) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), c.get_mpz_t());
  if (g > 1)
    for (Z& c : v) mpz_divexact(c.get_mpz_t(), c.get_mpz_t(), g.get_mpz_t());
  return IntegerVector(std::move(v[0]), std::move(v[1]), std::move(v[2]));
}

// Angular order on the circle of plane n, from u counter-clockwise (v = n x u).
struct IntegerAngleLess {
  ZVec n;
  IntegerVector u, v;
  int half(const IntegerVector& d) const {  // 0 for angles in [0, pi), 1 for [pi, 2 pi)
    int y = sign_of_dot(d, v), x = sign_of_dot(d, u);
    return (y > 0 || (y == 0 && x > 0)) ? 0 : 1;
  }
  bool operator()(const IntegerVector& a, const IntegerVector& b) const {
    int ha = half(a), hb = half(b);
    if (ha != hb) return ha < hb;
    return sgn(zdot(zcross(zvec(a), zvec(b)), n)) > 0;
  }
};

// A direction strictly inside the arc from a counter-clockwise to b about n: a + b when they are
// less than half a turn apart, else the perpendicular n x a (an antipodal pair, or a lone vertex).
IntegerVector between(const IntegerVector& a, const IntegerVector& b, const ZVec& n, bool alone) {
  ZVec za = zvec(a), zb = zvec(b);
  bool less_than_half = !alone && sgn(zdot(zcross(za, zb), n)) > 0;
  return primitive_z(less_than_half ? ZVec{za[0] + zb[0], za[1] + zb[1], za[2] + zb[2]} : zcross(n, za));
}

std::vector<int8_t> signs(const std::vector<IntegerVector>& planes, const IntegerVector& d) {
  std::vector<int8_t> s(planes.size());
  for (size_t k = 0; k < planes.size(); ++k) s[k] = static_cast<int8_t>(sign_of_dot(planes[k], d));
  return s;
}

}  // namespace

std::pair<Vec3, int> canonical_plane(const Vec3& normal) {
  Vec3 p = primitive(normal);
  int first = p.x != 0 ? sgn(p.x) : p.y != 0 ? sgn(p.y) : sgn(p.z);
  if (first < 0) p = Rational(-1) * p;
  return {p, first};
}

std::vector<DirectionCell> sphere_cells(const std::vector<Vec3>& normals) {
  std::vector<IntegerVector> planes;
  for (const Vec3& p : distinct_planes(normals)) planes.emplace_back(p);
  std::vector<DirectionCell> cells;
  if (planes.empty()) return {{2, {0, 0, 1}}};
  // Vertices, each with the circles through it: every circle through a vertex meets every other
  // there, so the pairs list them all.
  std::map<IntegerVector, std::vector<size_t>> vertices;
  for (size_t i = 0; i < planes.size(); ++i)
    for (size_t j = i + 1; j < planes.size(); ++j) {
      ZVec d = zcross(zvec(planes[i]), zvec(planes[j]));
      for (int side : {1, -1}) {
        auto& on = vertices[primitive_z({side * d[0], side * d[1], side * d[2]})];
        on.push_back(i), on.push_back(j);
      }
    }
  std::vector<std::vector<IntegerVector>> on_circle(planes.size());
  for (auto& [v, on] : vertices) {
    cells.push_back({0, v.to_vec()});
    std::sort(on.begin(), on.end());
    on.erase(std::unique(on.begin(), on.end()), on.end());
    for (size_t k : on) on_circle[k].push_back(v);
  }
  // Edges: consecutive vertices along each circle; faces: beside each edge, on both sides.
  std::set<std::vector<int8_t>> face_signs;
  for (size_t k = 0; k < planes.size(); ++k) {
    const ZVec n = zvec(planes[k]);
    IntegerVector u(some_perpendicular(planes[k].to_vec()));
    IntegerVector v = IntegerVector(cross(planes[k].to_vec(), u.to_vec()));
    IntegerAngleLess order{n, u, v};
    std::vector<IntegerVector>& ring = on_circle[k];
    std::sort(ring.begin(), ring.end(), order);
    std::vector<IntegerVector> arcs;
    if (ring.empty()) arcs.push_back(u);  // a circle that meets no other: one closed edge
    for (size_t i = 0; i < ring.size(); ++i) arcs.push_back(between(ring[i], ring[(i + 1) % ring.size()], n, ring.size() == 1));
    for (const IntegerVector& e : arcs) {
      cells.push_back({1, e.to_vec()});
      const ZVec ez = zvec(e);
      // Step off the arc along n by t = num / den, less than half the way to any other circle:
      // t < |m.e| / |m.n| for every other plane m with m.n != 0.
      // (GMP calls into reused integers: this loop runs edges x planes times.)
      Z num = 1, den = 1, me, mn, lhs, rhs;
      auto abs_dot = [](Z& out, const IntegerVector& a, const ZVec& b) {
        mpz_mul(out.get_mpz_t(), a[0].get_mpz_t(), b[0].get_mpz_t());
        mpz_addmul(out.get_mpz_t(), a[1].get_mpz_t(), b[1].get_mpz_t());
        mpz_addmul(out.get_mpz_t(), a[2].get_mpz_t(), b[2].get_mpz_t());
        mpz_abs(out.get_mpz_t(), out.get_mpz_t());
      };
      for (size_t m = 0; m < planes.size(); ++m) {
        if (m == k || sign_of_dot(planes[m], e) == 0 || sign_of_dot(planes[m], planes[k]) == 0) continue;
        abs_dot(me, planes[m], ez), abs_dot(mn, planes[m], n);
        mpz_mul(lhs.get_mpz_t(), me.get_mpz_t(), den.get_mpz_t());
        mpz_mul(rhs.get_mpz_t(), num.get_mpz_t(), mn.get_mpz_t());
        if (lhs < rhs) num = me, den = mn;  // me / mn < num / den
      }
      den *= 2;
      for (int side : {1, -1}) {
        // f = den * e + side * num * n, a positive multiple of e + side * t * n.
        ZVec f;
        for (size_t c = 0; c < 3; ++c) f[c] = den * ez[c] + side * num * n[c];
        IntegerVector face = primitive_z(f);
        if (face_signs.insert(signs(planes, face)).second) cells.push_back({2, face.to_vec()});
      }
    }
  }
  return cells;
}

std::vector<DirectionCell> circle_cells(const std::vector<Vec3>& normals) {
  std::vector<Vec3> flat;
  for (const Vec3& n : normals) flat.push_back({n.x, n.y, 0});
  std::vector<Vec3> lines = distinct_planes(flat);
  if (lines.empty()) return {{1, {1, 0, 0}}};
  const ZVec z{0, 0, 1};
  std::vector<IntegerVector> points;
  for (const Vec3& n : lines) {
    IntegerVector d = primitive_z(zcross(z, zvec(IntegerVector(n))));  // on the line n.d = 0
    points.push_back(d);
    points.push_back(IntegerVector(-d[0], -d[1], -d[2]));
  }
  std::sort(points.begin(), points.end(), IntegerAngleLess{z, IntegerVector(Vec3{1, 0, 0}), IntegerVector(Vec3{0, 1, 0})});
  std::vector<DirectionCell> cells;
  for (size_t i = 0; i < points.size(); ++i) {
    cells.push_back({0, points[i].to_vec()});
    cells.push_back({1, between(points[i], points[(i + 1) % points.size()], z, points.size() == 1).to_vec()});
  }
  return cells;
}

}  // namespace apart
