#include "blocking/direction_cells.h"

#include "geometry/blocking_cone.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <set>

namespace apart {
namespace {

struct VecLess {
  bool operator()(const Vec3& a, const Vec3& b) const {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
  }
};

std::vector<Vec3> distinct_planes(const std::vector<Vec3>& normals) {
  std::set<Vec3, VecLess> planes;
  for (const Vec3& n : normals)
    if (!is_zero(n)) planes.insert(canonical_plane(n).first);
  return {planes.begin(), planes.end()};
}

// Angular order of directions on the circle of plane n, starting from basis vector u.
struct AngleLess {
  Vec3 n, u, v;  // v = n x u
  int half(const Vec3& d) const {  // 0 for angles in [0, pi), 1 for [pi, 2 pi)
    Rational y = dot(d, v), x = dot(d, u);
    return (y > 0 || (y == 0 && x > 0)) ? 0 : 1;
  }
  bool operator()(const Vec3& a, const Vec3& b) const {
    int ha = half(a), hb = half(b);
    if (ha != hb) return ha < hb;
    return dot(cross(a, b), n) > 0;  // a comes first when b is counter-clockwise of a
  }
};

Vec3 some_perpendicular(const Vec3& n) {
  Vec3 axis = n.x == 0 ? Vec3{1, 0, 0} : Vec3{0, 0, 1};
  if (is_zero(cross(n, axis))) axis = Vec3{0, 1, 0};
  return cross(n, axis);
}

// A direction strictly between consecutive directions a -> b counter-clockwise about n.
Vec3 between(const Vec3& a, const Vec3& b, const Vec3& n) {
  Rational turn = dot(cross(a, b), n);
  if (turn > 0) {
    // Less than half a turn: a positive combination lies strictly between. Scale both to the
    // same length squared first would need roots; any positive combination works.
    return a + b;
  }
  // Half a turn or more (antipodal, or a single vertex): the perpendicular counter-clockwise of a.
  return cross(n, a);
}

// Integer copies of the planes for the many sign evaluations (no rational canonicalisation).
using IntVec = std::array<mpz_class, 3>;
IntVec integer(const Vec3& primitive_vector) {
  return {primitive_vector.x.get_num(), primitive_vector.y.get_num(), primitive_vector.z.get_num()};
}
mpz_class dot(const IntVec& a, const IntVec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

std::vector<int8_t> signs(const std::vector<IntVec>& planes, const IntVec& d) {
  std::vector<int8_t> s(planes.size());
  for (size_t k = 0; k < planes.size(); ++k) s[k] = static_cast<int8_t>(sgn(dot(planes[k], d)));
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
  std::vector<Vec3> planes = distinct_planes(normals);
  std::vector<DirectionCell> cells;
  if (planes.empty()) return {{2, {0, 0, 1}}};
  // Vertices, and for each circle the vertices on it.
  std::set<Vec3, VecLess> vertex_set;
  std::vector<std::vector<Vec3>> on_circle(planes.size());
  for (size_t i = 0; i < planes.size(); ++i)
    for (size_t j = i + 1; j < planes.size(); ++j) {
      Vec3 d = primitive(cross(planes[i], planes[j]));
      for (const Vec3& v : {d, Rational(-1) * d}) vertex_set.insert(v);
    }
  for (const Vec3& v : vertex_set) {
    cells.push_back({0, v});
    for (size_t k = 0; k < planes.size(); ++k)
      if (dot(planes[k], v) == 0) on_circle[k].push_back(v);
  }
  // Edges: consecutive vertices along each circle; faces: beside each edge, on both sides.
  std::vector<IntVec> integer_planes;
  for (const Vec3& p : planes) integer_planes.push_back(integer(p));
  std::set<std::vector<int8_t>> face_signs;
  for (size_t k = 0; k < planes.size(); ++k) {
    const Vec3& n = planes[k];
    AngleLess order{n, some_perpendicular(n), cross(n, some_perpendicular(n))};
    std::vector<Vec3>& ring = on_circle[k];
    std::sort(ring.begin(), ring.end(), order);
    std::vector<Vec3> arcs;
    if (ring.empty()) arcs.push_back(order.u);  // a circle that meets no other: one closed edge
    for (size_t i = 0; i < ring.size(); ++i) arcs.push_back(between(ring[i], ring[(i + 1) % ring.size()], n));
    const IntVec& ni = integer_planes[k];
    for (const Vec3& arc : arcs) {
      Vec3 e = primitive(arc);
      cells.push_back({1, e});
      IntVec ei = integer(e);
      // Step off the arc along n by t = num / den, less than half the way to any other circle:
      // t < |m.e| / |m.n| for every other plane m with m.n != 0.
      mpz_class num = 1, den = 1;
      for (size_t m = 0; m < planes.size(); ++m) {
        if (m == k) continue;
        mpz_class me = abs(dot(integer_planes[m], ei)), mn = abs(dot(integer_planes[m], ni));
        if (mn == 0 || me == 0) continue;
        if (me * den < num * mn) num = me, den = mn;  // me / mn < num / den
      }
      den *= 2;
      for (int side : {1, -1}) {
        // f = den * e + side * num * n, a positive multiple of e + side * t * n.
        IntVec f;
        for (int c = 0; c < 3; ++c) f[static_cast<size_t>(c)] = den * ei[static_cast<size_t>(c)] + side * num * ni[static_cast<size_t>(c)];
        if (face_signs.insert(signs(integer_planes, f)).second)
          cells.push_back({2, primitive(Vec3{Rational(f[0]), Rational(f[1]), Rational(f[2])})});
      }
    }
  }
  return cells;
}

std::vector<DirectionCell> circle_cells(const std::vector<Vec3>& normals) {
  std::vector<Vec3> flat;
  for (const Vec3& n : normals) flat.push_back({n.x, n.y, 0});
  std::vector<Vec3> lines = distinct_planes(flat);
  const Vec3 z{0, 0, 1};
  if (lines.empty()) return {{1, {1, 0, 0}}};
  std::vector<Vec3> points;
  for (const Vec3& n : lines) {
    Vec3 d = primitive(cross(z, n));  // on the line n.d = 0
    points.push_back(d);
    points.push_back(Rational(-1) * d);
  }
  AngleLess order{z, {1, 0, 0}, {0, 1, 0}};
  std::sort(points.begin(), points.end(), order);
  std::vector<DirectionCell> cells;
  for (size_t i = 0; i < points.size(); ++i) {
    cells.push_back({0, points[i]});
    cells.push_back({1, primitive(between(points[i], points[(i + 1) % points.size()], z))});
  }
  return cells;
}

}  // namespace apart
