#include "geometry/mesh_blocking.h"

#include "core/parallel.h"
#include "geometry/box_pairs.h"
#include "geometry/face_box_tree.h"
#include "geometry/proximity.h"

#include <CGAL/Interval_nt.h>
#include <CGAL/Uncertain.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>
#include <unordered_map>
#include <cstdio>

namespace apart {
namespace {

// Coordinates on the projection plane (u, v) and heights along d, all times the boundary's common
// denominator: exact integers, and intervals holding them (the floating-point filter).
using Interval = CGAL::Interval_nt<false>;
using Z = mpz_class;

template <class N>
struct Point2 {
  N x, y;
};

struct ProjectedVertex {
  Point2<Z> at;
  Z height;
  Point2<Interval> at_i;
  Interval height_i;
  Point2<__int128> at_s{};  // the same on machine integers, where all coordinates are small
  __int128 height_s = 0;
};

// One boundary face (a triangle in 3D, an edge in 2D) by its projected vertices, counter-clockwise.
struct ProjectedFace {
  size_t part;
  std::array<size_t, 3> corner;
  double bottom, top;  // bounds of its heights
};

// The filter's signs on intervals, three-valued: an interval that straddles zero makes the sign
// uncertain, the filter's answer void, and the caller decides exactly. (CGAL's make_certain
// throws instead; on box assemblies most face pairs took that path, and unwinding was a quarter
// of the time.)
struct FilterSigns {
  bool uncertain = false;
  int operator()(const Interval& i) {
    if (i.inf() > 0) return 1;
    if (i.sup() < 0) return -1;
    if (i.inf() == 0 && i.sup() == 0) return 0;
    uncertain = true;
    return 0;
  }
};
template <class N>
N cross2(const Point2<N>& a, const Point2<N>& b) { return a.x * b.y - a.y * b.x; }
template <class N>
Point2<N> minus(const Point2<N>& a, const Point2<N>& b) { return {a.x - b.x, a.y - b.y}; }

// An interval holding an integer: the integer itself where a double holds it (then coplanar
// contacts give exact zeros), else mpz_get_d truncates and the true value is within one ulp.
Interval around(const Z& z) {
  double d = z.get_d();
  if (mpz_sizeinbase(z.get_mpz_t(), 2) <= 53) return Interval(d);
  return Interval(std::nextafter(d, -std::numeric_limits<double>::infinity()),
                  std::nextafter(d, std::numeric_limits<double>::infinity()));
}

// Clips a convex polygon (with an affine height difference carried along) to the closed
// half-plane left of p->q.
template <class N>
struct Vertex {
  Point2<N> at;
  N f;  // height difference h_a - h_b at this point
};
// A convex polygon of at most 9 corners without heap allocation: a triangle clipped by three
// half-planes has at most 6.
template <class N>
struct SmallPolygon {
  std::array<Vertex<N>, 9> corners;
  size_t count = 0;
  size_t size() const { return count; }
  const Vertex<N>& operator[](size_t i) const { return corners[i]; }
  void push_back(const Vertex<N>& v) { corners[count++] = v; }
  const Vertex<N>* begin() const { return corners.data(); }
  const Vertex<N>* end() const { return corners.data() + count; }
};

template <class N>
SmallPolygon<N> clip(const SmallPolygon<N>& poly, const Point2<N>& p, const Point2<N>& q, FilterSigns& sign_of) {
  SmallPolygon<N> out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vertex<N> &s = poly[i], &t = poly[(i + 1) % poly.size()];
    N ss = cross2(minus(q, p), minus(s.at, p)), st = cross2(minus(q, p), minus(t.at, p));
    int sign_s = sign_of(ss), sign_t = sign_of(st);
    if (sign_s >= 0) out.push_back(s);
    if (sign_s * sign_t < 0) {
      N w = ss / (ss - st);
      out.push_back({{s.at.x + w * (t.at.x - s.at.x), s.at.y + w * (t.at.y - s.at.y)}, s.f + w * (t.f - s.f)});
    }
  }
  return out;
}

// Height of a projected triangle's plane at a 2D point (barycentric).
template <class N>
N height_at(const std::array<Point2<N>, 3>& c, const std::array<N, 3>& h, const Point2<N>& at) {
  N det = cross2(minus(c[1], c[0]), minus(c[2], c[0]));
  N wb = cross2(minus(at, c[0]), minus(c[2], c[0])) / det, wc = cross2(minus(c[1], c[0]), minus(at, c[0])) / det;
  return h[0] + wb * (h[1] - h[0]) + wc * (h[2] - h[0]);
}

enum class Witness { none, global, local };

template <class N>
Witness classify(const N& fmax, const N& fmin, FilterSigns& sign_of) {
  int smax = sign_of(fmax), smin = sign_of(fmin);
  if (smax == 0 && smin == 0) return Witness::local;  // coplanar faces in contact
  if (smax > 0) return smin <= 0 ? Witness::local : Witness::global;
  return Witness::none;
}

// Extremes of affine values. On intervals the hull of the candidates' bounds, so that nearly
// equal values (parallel faces) never make the filter give up; only signs need certainty.
Interval larger(const Interval& a, const Interval& b) { return Interval(std::max(a.inf(), b.inf()), std::max(a.sup(), b.sup())); }
Interval smaller(const Interval& a, const Interval& b) { return Interval(std::min(a.inf(), b.inf()), std::min(a.sup(), b.sup())); }

// Entry face a of the obstacle against exit face b of the moving part.
template <class N>
Witness witness_3(const std::array<Point2<N>, 3>& ca, const std::array<N, 3>& ha, const std::array<Point2<N>, 3>& cb,
                  const std::array<N, 3>& hb, FilterSigns& sign_of) {
  // Overlap of the two triangles, carrying f = h_a - h_b, starting from b's corners.
  SmallPolygon<N> poly;
  for (size_t k = 0; k < 3; ++k) poly.push_back({cb[k], N(height_at(ca, ha, cb[k]) - hb[k])});
  for (size_t k = 0; k < 3 && poly.size() >= 3 && !sign_of.uncertain; ++k) poly = clip(poly, ca[k], ca[(k + 1) % 3], sign_of);
  if (sign_of.uncertain || poly.size() < 3) return Witness::none;
  N area = 0;
  for (size_t i = 0; i < poly.size(); ++i) area += cross2(poly[i].at, poly[(i + 1) % poly.size()].at);
  if (sign_of(area) <= 0) return Witness::none;  // interiors do not overlap
  N fmax = poly[0].f, fmin = poly[0].f;
  for (const Vertex<N>& v : poly) fmax = larger(fmax, v.f), fmin = smaller(fmin, v.f);
  return classify(fmax, fmin, sign_of);
}

// 2D: segments on the projection line (x only).
template <class N>
Witness witness_2(const std::array<Point2<N>, 3>& ca, const std::array<N, 3>& ha, const std::array<Point2<N>, 3>& cb,
                  const std::array<N, 3>& hb, FilterSigns& sign_of) {
  auto ordered = [&sign_of](const std::array<Point2<N>, 3>& c) { return sign_of(N(c[1].x - c[0].x)) > 0 ? std::pair{0, 1} : std::pair{1, 0}; };
  auto [a0, a1] = ordered(ca);
  auto [b0, b1] = ordered(cb);
  N lo = larger(ca[a0].x, cb[b0].x), hi = smaller(ca[a1].x, cb[b1].x);
  if (sign_of(N(hi - lo)) <= 0) return Witness::none;
  auto height = [](const std::array<Point2<N>, 3>& c, const std::array<N, 3>& h, const N& x) -> N {
    return h[0] + (x - c[0].x) / (c[1].x - c[0].x) * (h[1] - h[0]);
  };
  N f_lo = height(ca, ha, lo) - height(cb, hb, lo), f_hi = height(ca, ha, hi) - height(cb, hb, hi);
  return classify(larger(f_lo, f_hi), smaller(f_lo, f_hi), sign_of);
}

// The exact decision on integer coordinates (scaled by the common denominator), without
// divisions, on any integer type I that holds the products: GMP integers in general, 128-bit
// machine integers where every coordinate is below 2^16 (the products below have degree at most
// 7 in the coordinates and constant factors under 2^15, so they stay under 2^127). Interiors
// overlap unless an edge line of one triangle has the other on its outer closed side
// (separating axis). The height difference f = h_a - h_b is affine, so its extremes over the
// overlap are at the overlap's vertices: corners of one triangle inside the other, and proper
// edge crossings. F = f * DA * DB (DA, DB twice the projected areas, positive) has f's sign and
// is an integer at integer points; at a crossing its sign follows by interpolation.
using Small = __int128;
int sgn(Small v) { return (v > 0) - (v < 0); }
constexpr size_t small_bits = 16;  // coordinates below 2^16 in magnitude take the 128-bit path

template <class I>
using Corners = std::array<Point2<I>, 3>;
template <class I>
using Heights = std::array<I, 3>;

template <class I>
I cross_z(const Point2<I>& p, const Point2<I>& q, const Point2<I>& r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); }
template <class I>
int orient(const Point2<I>& p, const Point2<I>& q, const Point2<I>& r) { return sgn(cross_z(p, q, r)); }

// Height of a triangle's plane at p, times twice its projected area.
template <class I>
I scaled_height(const Corners<I>& c, const Heights<I>& h, const I& area2, const Point2<I>& p) {
  return h[0] * area2 + cross_z(c[0], p, c[2]) * (h[1] - h[0]) + cross_z(c[0], c[1], p) * (h[2] - h[0]);
}

template <class I>
Witness exact_witness_3(const Corners<I>& ca, const Heights<I>& ha, const Corners<I>& cb, const Heights<I>& hb) {
  for (int pass = 0; pass < 2; ++pass) {
    const auto &edges = pass == 0 ? ca : cb, &other = pass == 0 ? cb : ca;
    for (size_t k = 0; k < 3; ++k) {
      bool separates = true;
      for (const Point2<I>& v : other) separates = separates && orient(edges[k], edges[(k + 1) % 3], v) <= 0;
      if (separates) return Witness::none;
    }
  }
  const I da = cross_z(ca[0], ca[1], ca[2]), db = cross_z(cb[0], cb[1], cb[2]);
  auto F = [&](const Point2<I>& p) -> I { return db * scaled_height(ca, ha, da, p) - da * scaled_height(cb, hb, db, p); };
  int smax = -2, smin = 2;
  auto take = [&](int s) { smax = std::max(smax, s), smin = std::min(smin, s); };
  auto inside = [](const Corners<I>& t, const Point2<I>& p) {
    for (size_t k = 0; k < 3; ++k)
      if (orient(t[k], t[(k + 1) % 3], p) < 0) return false;
    return true;
  };
  for (const Point2<I>& v : cb) if (inside(ca, v)) take(sgn(F(v)));
  for (const Point2<I>& v : ca) if (inside(cb, v)) take(sgn(F(v)));
  for (size_t i = 0; i < 3; ++i)
    for (size_t j = 0; j < 3; ++j) {
      const Point2<I> &s = ca[i], &t = ca[(i + 1) % 3], &p = cb[j], &q = cb[(j + 1) % 3];
      const I ss = cross_z(p, q, s), st = cross_z(p, q, t);
      if (sgn(ss) * sgn(st) >= 0) continue;
      if (orient(s, t, p) * orient(s, t, q) >= 0) continue;
      // X = s + w (t - s) with w = ss / (ss - st): sign F(X) = sign(F(s)(ss - st) + ss(F(t) - F(s))) * sign(ss - st).
      const I fs = F(s), ft = F(t);
      take(sgn(I(fs * (ss - st) + ss * (ft - fs))) * sgn(I(ss - st)));
    }
  if (smax == -2) return Witness::none;  // cannot happen for overlapping interiors
  if (smax == 0 && smin == 0) return Witness::local;
  if (smax > 0) return smin <= 0 ? Witness::local : Witness::global;
  return Witness::none;
}

template <class I>
Witness exact_witness_2(const Corners<I>& ca, const Heights<I>& ha, const Corners<I>& cb, const Heights<I>& hb) {
  auto ordered = [](const Corners<I>& c) { return c[0].x < c[1].x ? std::pair{0, 1} : std::pair{1, 0}; };
  // Plain variables, not structured bindings: clang 14 (the sanitizer build) cannot capture those.
  const std::pair<int, int> a = ordered(ca), b = ordered(cb);
  const int a0 = a.first, a1 = a.second, b0 = b.first, b1 = b.second;
  const I &xa0 = ca[a0].x, &xa1 = ca[a1].x, &xb0 = cb[b0].x, &xb1 = cb[b1].x;
  const I lo = std::max(xa0, xb0), hi = std::min(xa1, xb1);
  if (!(lo < hi)) return Witness::none;
  const I da = xa1 - xa0, db = xb1 - xb0;
  auto F = [&](const I& x) -> I {
    const I h_a = ha[a0] * da + (x - xa0) * (ha[a1] - ha[a0]);
    const I h_b = hb[b0] * db + (x - xb0) * (hb[b1] - hb[b0]);
    return db * h_a - da * h_b;
  };
  const int s_lo = sgn(F(lo)), s_hi = sgn(F(hi));
  const int smax = std::max(s_lo, s_hi), smin = std::min(s_lo, s_hi);
  if (smax == 0 && smin == 0) return Witness::local;
  if (smax > 0) return smin <= 0 ? Witness::local : Witness::global;
  return Witness::none;
}

}  // namespace

struct ExactBoundary::Impl {
  int dimension = 3;
  // Per part its vertices (times `denominator`) and faces: triangles in 3D, polygon edges in 2D
  // (the third index unused), in the order of the part's solids or polygons.
  struct PartBoundary {
    std::vector<std::array<Z, 3>> vertices;
    std::vector<std::array<size_t, 3>> faces;
  };
  std::vector<PartBoundary> parts;
  // Whether two parts' boundaries may share a point (part * parts + part): a local witness is
  // such a point, so any other pair is settled by a global one. In 3D: their exact distance is 0
  // (geometry/proximity.h). Before, every pair whose boxes met was searched; after a clearance
  // few of those touch, and that search was 90 % of the face pairs tested (the bowden module's
  // 15.5 million). In 2D: their closed bounding boxes meet. Sorted keys (part * parts + part,
  // both ways), not a byte per pair: 10^5 parts would need 10 GB.
  std::vector<uint64_t> may_touch;
  bool touch(size_t i, size_t j) const { return std::binary_search(may_touch.begin(), may_touch.end(), uint64_t(i) * parts.size() + j); }
};

ExactBoundary::ExactBoundary(const Assembly& assembly) {
  auto impl = std::make_shared<Impl>();
  impl->dimension = assembly.dimension;
  Z common = 1;
  auto note = [&](const Rational& r) { mpz_lcm(common.get_mpz_t(), common.get_mpz_t(), r.get_den_mpz_t()); };
  for (const Part& part : assembly.parts) {
    for (const TriangleMesh& mesh : part.placed_solids)
      for (const Vec3& p : mesh.vertices) note(p.x), note(p.y), note(p.z);
    for (const Polygon2& polygon : part.placed_polygons)
      for (const Vec2& p : polygon.vertices) note(p.x), note(p.y);
  }
  auto scaled = [&](const Rational& r) -> Z { return r.get_num() * (common / r.get_den()); };
  for (const Part& part : assembly.parts) {
    Impl::PartBoundary boundary;
    for (const TriangleMesh& mesh : part.placed_solids) {
      size_t base = boundary.vertices.size();
      for (const Vec3& p : mesh.vertices) boundary.vertices.push_back({scaled(p.x), scaled(p.y), scaled(p.z)});
      for (const auto& t : mesh.triangles) boundary.faces.push_back({base + t[0], base + t[1], base + t[2]});
    }
    for (const Polygon2& polygon : part.placed_polygons) {
      size_t base = boundary.vertices.size(), n = polygon.vertices.size();
      for (const Vec2& p : polygon.vertices) boundary.vertices.push_back({scaled(p.x), scaled(p.y), Z(0)});
      for (size_t k = 0; k < n; ++k) boundary.faces.push_back({base + k, base + (k + 1) % n, base + k});
    }
    impl->parts.push_back(std::move(boundary));
  }
  const size_t n = impl->parts.size();
  std::vector<std::pair<size_t, size_t>> touching;
  if (assembly.dimension == 3) {
    touching = parts_within(assembly, Rational(0));
  } else {
    std::vector<std::optional<Box3>> boxes(n);
    for (size_t i = 0; i < n; ++i)
      if (const auto& polygons = assembly.parts[i].placed_polygons; !polygons.empty() && !polygons[0].vertices.empty()) boxes[i] = polygon_box(polygons);
    touching = meeting_box_pairs(boxes);  // a superset of the pairs whose closed boxes meet: safe
  }
  for (const auto& [i, j] : touching) impl->may_touch.push_back(uint64_t(i) * n + j), impl->may_touch.push_back(uint64_t(j) * n + i);
  std::sort(impl->may_touch.begin(), impl->may_touch.end());
  impl_ = std::move(impl);
}

ExactBoundary::~ExactBoundary() = default;

namespace {

Z dot_z(const std::array<Z, 3>& p, const std::array<Z, 3>& d) { return p[0] * d[0] + p[1] * d[1] + p[2] * d[2]; }
std::array<Z, 3> cross_z3(const std::array<Z, 3>& a, const std::array<Z, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

DirectionProjection::DirectionProjection(const Assembly& assembly, const Vec3& direction)
    : DirectionProjection(ExactBoundary(assembly), direction) {}

DirectionProjection::DirectionProjection(const ExactBoundary& boundary, const Vec3& direction, bool small_integers) {
  const ExactBoundary::Impl& b = boundary.impl();
  const int dimension = b.dimension;
  parts_ = b.parts.size();
  // Integer basis (u, v, d) with u x v along +d: a face's projection is counter-clockwise exactly
  // when its outward normal points along d (exit face), clockwise when against (entry face).
  Vec3 dp = primitive(direction);
  std::array<Z, 3> d{dp.x.get_num(), dp.y.get_num(), dp.z.get_num()};
  std::array<Z, 3> axis = d[0] == 0 ? std::array<Z, 3>{1, 0, 0} : std::array<Z, 3>{0, 0, 1};
  if (cross_z3(d, axis) == std::array<Z, 3>{0, 0, 0}) axis = {0, 1, 0};
  std::array<Z, 3> u = dimension == 3 ? cross_z3(d, axis) : std::array<Z, 3>{-d[1], d[0], 0};
  std::array<Z, 3> v = dimension == 3 ? cross_z3(d, u) : std::array<Z, 3>{0, 0, 0};

  std::vector<ProjectedVertex> vertices;
  std::vector<size_t> first_vertex;  // per part
  for (const auto& pb : b.parts) {
    first_vertex.push_back(vertices.size());
    for (const auto& p : pb.vertices) {
      ProjectedVertex pv{{dot_z(p, u), dot_z(p, v)}, dot_z(p, d), {}, {}};
      pv.at_i = {around(pv.at.x), around(pv.at.y)};
      pv.height_i = around(pv.height);
      vertices.push_back(std::move(pv));
    }
  }
  // Small coordinates (generated assemblies, most CAD on a fine grid): every pair is decided on
  // 128-bit integers at once, no filter and no GMP temporaries.
  const bool small = small_integers && std::all_of(vertices.begin(), vertices.end(), [](const ProjectedVertex& pv) {
    auto fits = [](const Z& z) { return mpz_sizeinbase(z.get_mpz_t(), 2) <= small_bits; };
    return fits(pv.at.x) && fits(pv.at.y) && fits(pv.height);
  });
  if (small)
    for (ProjectedVertex& pv : vertices) pv.at_s = {pv.at.x.get_si(), pv.at.y.get_si()}, pv.height_s = pv.height.get_si();
  std::vector<ProjectedFace> faces;
  std::vector<std::vector<FaceBox>> entry_boxes(parts_), exit_boxes(parts_);
  for (size_t part = 0; part < parts_; ++part) {
    const auto& pb = b.parts[part];
    size_t base = first_vertex[part];
    for (const auto& f : pb.faces) {
      ProjectedFace face{part, {base + f[0], base + f[1], base + f[2]}, 0, 0};
      const ProjectedVertex &p = vertices[face.corner[0]], &q = vertices[face.corner[1]], &r = vertices[face.corner[2]];
      int facing;
      if (dimension == 3) {
        facing = sgn(Z(cross_z(p.at, q.at, r.at)));
        if (facing < 0) std::swap(face.corner[1], face.corner[2]);
      } else {
        // The outward normal of edge p->q of a counter-clockwise polygon is (dy, -dx); facing is its dot with d.
        const auto &P = pb.vertices[f[0]], &Q = pb.vertices[f[1]];
        facing = sgn(Z((Q[1] - P[1]) * d[0] - (Q[0] - P[0]) * d[1]));
      }
      if (facing == 0) continue;  // contains d: a sliding face never witnesses
      double lo[3], hi[3];  // projection box, then heights
      lo[0] = lo[1] = lo[2] = std::numeric_limits<double>::infinity(), hi[0] = hi[1] = hi[2] = -lo[0];
      for (int k = 0; k < (dimension == 3 ? 3 : 2); ++k) {
        const ProjectedVertex& c = vertices[face.corner[k]];
        lo[0] = std::min(lo[0], c.at_i.x.inf()), hi[0] = std::max(hi[0], c.at_i.x.sup());
        lo[1] = std::min(lo[1], c.at_i.y.inf()), hi[1] = std::max(hi[1], c.at_i.y.sup());
        lo[2] = std::min(lo[2], c.height_i.inf()), hi[2] = std::max(hi[2], c.height_i.sup());
      }
      if (dimension == 2) lo[1] = 0, hi[1] = 1;  // the projection line: one box row, not a line of zero width
      face.bottom = lo[2], face.top = hi[2];
      (facing < 0 ? entry_boxes : exit_boxes)[part].push_back({{lo[0], lo[1]}, {hi[0], hi[1]}, lo[2], hi[2], static_cast<uint32_t>(faces.size())});
      faces.push_back(face);
    }
  }

  auto corners_i = [&](const ProjectedFace& f) {
    std::array<Point2<Interval>, 3> c;
    for (int k = 0; k < 3; ++k) c[k] = vertices[f.corner[k]].at_i;
    return c;
  };
  auto heights_i = [&](const ProjectedFace& f) {
    std::array<Interval, 3> h;
    for (int k = 0; k < 3; ++k) h[k] = vertices[f.corner[k]].height_i;
    return h;
  };
  auto corners_z = [&](const ProjectedFace& f) {
    Corners<Z> c;
    for (int k = 0; k < 3; ++k) c[k] = vertices[f.corner[k]].at;
    return c;
  };
  auto heights_z = [&](const ProjectedFace& f) {
    Heights<Z> h;
    for (int k = 0; k < 3; ++k) h[k] = vertices[f.corner[k]].height;
    return h;
  };
  auto corners_s = [&](const ProjectedFace& f) {
    return Corners<Small>{vertices[f.corner[0]].at_s, vertices[f.corner[1]].at_s, vertices[f.corner[2]].at_s};
  };
  auto heights_s = [&](const ProjectedFace& f) {
    return Heights<Small>{vertices[f.corner[0]].height_s, vertices[f.corner[1]].height_s, vertices[f.corner[2]].height_s};
  };
  // Entry face a of the obstacle against exit face b of the moving part: on machine integers
  // where they suffice, else intervals first and GMP integers when an interval sign is uncertain.
  auto witness = [&](const ProjectedFace& a, const ProjectedFace& bf) {
    ++tests_;
    if (small) {
      ++small_;
      return dimension == 3 ? exact_witness_3(corners_s(a), heights_s(a), corners_s(bf), heights_s(bf))
                            : exact_witness_2(corners_s(a), heights_s(a), corners_s(bf), heights_s(bf));
    }
    FilterSigns signs;
    Witness filtered;
    {
      CGAL::Protect_FPU_rounding<true> rounding;
      filtered = dimension == 3 ? witness_3(corners_i(a), heights_i(a), corners_i(bf), heights_i(bf), signs)
                                : witness_2(corners_i(a), heights_i(a), corners_i(bf), heights_i(bf), signs);
    }
    if (!signs.uncertain) return filtered;
    ++exact_;
    return dimension == 3 ? exact_witness_3(corners_z(a), heights_z(a), corners_z(bf), heights_z(bf))
                          : exact_witness_2(corners_z(a), heights_z(a), corners_z(bf), heights_z(bf));
  };
  // Each part's entry and exit faces in a tree; the part pairs that may meet from a box
  // intersection over the parts (an obstacle's entry faces against a moving part's exit faces:
  // their projections' boxes overlap and some entry face reaches up to some exit face, as the
  // third axis: (-inf, highest entry top] against [lowest exit bottom, inf)). Boxes are
  // half-open throughout: a witness needs the projections' interiors to overlap (witness_3,
  // exact_witness_3), and bounds rounded outwards keep every such pair; projections that only
  // touch (side-by-side cubes: 8 in 9 of a grid's pairs) are never listed.
  std::vector<FaceBoxTree> entry_trees, exit_trees;
  for (size_t part = 0; part < parts_; ++part) {
    entry_trees.emplace_back(std::move(entry_boxes[part]));
    exit_trees.emplace_back(std::move(exit_boxes[part]));
  }
  using PartBox = CGAL::Box_intersection_d::Box_with_info_d<double, 3, size_t>;
  constexpr double infinity = std::numeric_limits<double>::infinity();
  std::vector<PartBox> obstacles, movers;
  for (size_t part = 0; part < parts_; ++part) {
    if (!entry_trees[part].empty()) {
      const FaceBoxTree::Node& n = entry_trees[part].root();
      double lo[3] = {n.lo[0], n.lo[1], -infinity}, hi[3] = {n.hi[0], n.hi[1], std::nextafter(n.max_top, infinity)};
      obstacles.emplace_back(lo, hi, part);
    }
    if (!exit_trees[part].empty()) {
      const FaceBoxTree::Node& n = exit_trees[part].root();
      double lo[3] = {n.lo[0], n.lo[1], n.min_bottom}, hi[3] = {n.hi[0], n.hi[1], infinity};
      movers.emplace_back(lo, hi, part);
    }
  }
  std::vector<std::pair<uint32_t, uint32_t>> candidates;  // (obstacle, moving)
  CGAL::box_intersection_d(
      obstacles.begin(), obstacles.end(), movers.begin(), movers.end(),
      [&](const PartBox& obstacle, const PartBox& moving) {
        if (obstacle.info() != moving.info()) candidates.emplace_back(uint32_t(obstacle.info()), uint32_t(moving.info()));
      },
      std::ptrdiff_t(10), CGAL::Box_intersection_d::HALF_OPEN);
  std::sort(candidates.begin(), candidates.end());  // the table in order, whatever the intersection's
  // Entry face a of the obstacle against exit face b of the moving part, subtree by subtree. The
  // pair's relation is the strongest any face pair witnesses, so the walk stops once nothing
  // can change it: local, or global where the parts do not touch (only a shared point, local,
  // is left to find after global, and faces share none where their parts do not touch or their
  // own heights are apart, bounds rounded outwards).
  for (const auto& [obstacle, moving] : candidates) {
    Relation r = Relation::free;
    const bool touch = b.touch(obstacle, moving);
    walk_overlapping_pairs(
        entry_trees[obstacle], exit_trees[moving],
        [&](const FaceBoxTree::Node& a, const FaceBoxTree::Node& bf) {
          return a.max_top < bf.min_bottom || (r == Relation::global && a.min_bottom > bf.max_top);
        },
        [&](const FaceBox& entry, const FaceBox& exit) {
          const ProjectedFace &a = faces[entry.face], &bf = faces[exit.face];
          if (a.top < bf.bottom) return false;  // entry a entirely behind exit b
          if (r == Relation::global && a.bottom > bf.top) return false;
          const Witness w = witness(a, bf);
          if (w == Witness::local) r = Relation::local;
          else if (w == Witness::global) r = Relation::global;
          return r == Relation::local || (r == Relation::global && !touch);
        });
    if (r != Relation::free) blocking_.push_back({obstacle, moving, r});
  }
}

DirectionProjection::Relation DirectionProjection::relation(size_t obstacle, size_t moving) const {
  auto at = std::lower_bound(blocking_.begin(), blocking_.end(), std::make_pair(obstacle, moving), [](const Blocking& x, const auto& key) {
    return std::make_pair(size_t(x.obstacle), size_t(x.moving)) < key;
  });
  return at != blocking_.end() && at->obstacle == obstacle && at->moving == moving ? at->relation : Relation::free;
}

bool DirectionProjection::blocks(size_t obstacle, size_t moving) const {
  return relation(obstacle, moving) != Relation::free;
}

bool DirectionProjection::blocks_locally(size_t obstacle, size_t moving) const {
  return relation(obstacle, moving) == Relation::local;
}

}  // namespace apart
