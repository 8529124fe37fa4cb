#include "geometry/mesh_blocking.h"

#include <CGAL/Interval_nt.h>
#include <CGAL/Uncertain.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace apart {
namespace {

// One boundary face projected along d: 2D polygon (a triangle in 3D, a segment in 2D given as its
// two ends with y = 0), the exact heights at its corners, and a conservative box in doubles.
using Interval = CGAL::Interval_nt<false>;

template <class N>
struct Point2 {
  N x, y;
};

struct ProjectedFace {
  std::vector<Vec2> corners;  // counter-clockwise in 3D
  std::vector<Rational> heights;
  std::vector<Point2<mpz_class>> corners_z;  // the same times the direction's common denominator
  std::vector<mpz_class> heights_z;
  std::vector<Point2<Interval>> corners_i;  // the same, as intervals: the floating-point filter
  std::vector<Interval> heights_i;
  double lo[2], hi[2], hmin, hmax;
};

// The filter's arithmetic on intervals: an uncertain sign throws
// CGAL::Uncertain_conversion_exception and the caller decides exactly instead.
int sign_of(const Interval& i) { return static_cast<int>(CGAL::make_certain(CGAL::sign(i))); }
template <class N>
N cross2(const Point2<N>& a, const Point2<N>& b) { return a.x * b.y - a.y * b.x; }
template <class N>
Point2<N> minus(const Point2<N>& a, const Point2<N>& b) { return {a.x - b.x, a.y - b.y}; }

struct PartFaces {
  std::vector<ProjectedFace> entry, exit;  // sorted by lo[0]
};

double down(const Rational& r) { return std::nextafter(to_double(r), -std::numeric_limits<double>::infinity()); }
double up(const Rational& r) { return std::nextafter(to_double(r), std::numeric_limits<double>::infinity()); }

// An interval holding the exact value: the double is within one unit in the last place.
Interval around(const Rational& r) { return Interval(down(r), up(r)); }

void finish_box(ProjectedFace& f) {
  for (size_t k = 0; k < f.corners.size(); ++k) {
    f.corners_i.push_back({around(f.corners[k].x), around(f.corners[k].y)});
    f.heights_i.push_back(around(f.heights[k]));
  }
  f.lo[0] = f.lo[1] = f.hmin = std::numeric_limits<double>::infinity();
  f.hi[0] = f.hi[1] = f.hmax = -std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < f.corners.size(); ++k) {
    f.lo[0] = std::min(f.lo[0], down(f.corners[k].x)), f.hi[0] = std::max(f.hi[0], up(f.corners[k].x));
    f.lo[1] = std::min(f.lo[1], down(f.corners[k].y)), f.hi[1] = std::max(f.hi[1], up(f.corners[k].y));
    f.hmin = std::min(f.hmin, down(f.heights[k])), f.hmax = std::max(f.hmax, up(f.heights[k]));
  }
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
SmallPolygon<N> clip(const SmallPolygon<N>& poly, const Point2<N>& p, const Point2<N>& q) {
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
N height_at(const std::vector<Point2<N>>& c, const std::vector<N>& h, const Point2<N>& at) {
  N det = cross2(minus(c[1], c[0]), minus(c[2], c[0]));
  N wb = cross2(minus(at, c[0]), minus(c[2], c[0])) / det, wc = cross2(minus(c[1], c[0]), minus(at, c[0])) / det;
  return h[0] + wb * (h[1] - h[0]) + wc * (h[2] - h[0]);
}

enum class Witness { none, global, local };

template <class N>
Witness classify(const N& fmax, const N& fmin) {
  int smax = sign_of(fmax), smin = sign_of(fmin);
  if (smax == 0 && smin == 0) return Witness::local;  // coplanar faces in contact
  if (smax > 0) return smin <= 0 ? Witness::local : Witness::global;
  return Witness::none;
}

template <class N>
N larger(const N& a, const N& b) { return sign_of(N(a - b)) >= 0 ? a : b; }
template <class N>
N smaller(const N& a, const N& b) { return sign_of(N(a - b)) <= 0 ? a : b; }

// Entry face a of the obstacle against exit face b of the moving part.
template <class N>
Witness witness_3(const std::vector<Point2<N>>& ca, const std::vector<N>& ha, const std::vector<Point2<N>>& cb,
                  const std::vector<N>& hb) {
  // Overlap of the two triangles, carrying f = h_a - h_b, starting from b's corners.
  SmallPolygon<N> poly;
  for (size_t k = 0; k < 3; ++k) poly.push_back({cb[k], N(height_at(ca, ha, cb[k]) - hb[k])});
  for (size_t k = 0; k < 3 && poly.size() >= 3; ++k) poly = clip(poly, ca[k], ca[(k + 1) % 3]);
  if (poly.size() < 3) return Witness::none;
  N area = 0;
  for (size_t i = 0; i < poly.size(); ++i) area += cross2(poly[i].at, poly[(i + 1) % poly.size()].at);
  if (sign_of(area) <= 0) return Witness::none;  // interiors do not overlap
  N fmax = poly[0].f, fmin = poly[0].f;
  for (const Vertex<N>& v : poly) fmax = larger(fmax, v.f), fmin = smaller(fmin, v.f);
  return classify(fmax, fmin);
}

// 2D: segments on the projection line (x only).
template <class N>
Witness witness_2(const std::vector<Point2<N>>& ca, const std::vector<N>& ha, const std::vector<Point2<N>>& cb,
                  const std::vector<N>& hb) {
  auto ordered = [](const std::vector<Point2<N>>& c) { return sign_of(N(c[1].x - c[0].x)) > 0 ? std::pair{0, 1} : std::pair{1, 0}; };
  auto [a0, a1] = ordered(ca);
  auto [b0, b1] = ordered(cb);
  N lo = larger(ca[a0].x, cb[b0].x), hi = smaller(ca[a1].x, cb[b1].x);
  if (sign_of(N(hi - lo)) <= 0) return Witness::none;
  auto height = [](const std::vector<Point2<N>>& c, const std::vector<N>& h, const N& x) -> N {
    return h[0] + (x - c[0].x) / (c[1].x - c[0].x) * (h[1] - h[0]);
  };
  N f_lo = height(ca, ha, lo) - height(cb, hb, lo), f_hi = height(ca, ha, hi) - height(cb, hb, hi);
  return classify(larger(f_lo, f_hi), smaller(f_lo, f_hi));
}

// The exact decision on integer coordinates (scaled by the common denominator), without
// divisions. Interiors overlap unless an edge line of one triangle has the other on its outer
// closed side (separating axis). The height difference f = h_a - h_b is affine, so its extremes
// over the overlap are at the overlap's vertices: corners of one triangle inside the other, and
// proper edge crossings. F = f * DA * DB (DA, DB twice the projected areas, positive) has f's
// sign and is an integer at integer points; at a crossing its sign follows by interpolation.
using Z = mpz_class;
using PZ = Point2<Z>;

int orient(const PZ& p, const PZ& q, const PZ& r) { return sgn(Z((q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x))); }
Z cross_z(const PZ& p, const PZ& q, const PZ& r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); }

// Height of a triangle's plane at p, times twice its projected area.
Z scaled_height(const std::vector<PZ>& c, const std::vector<Z>& h, const Z& area2, const PZ& p) {
  return h[0] * area2 + cross_z(c[0], p, c[2]) * (h[1] - h[0]) + cross_z(c[0], c[1], p) * (h[2] - h[0]);
}

Witness exact_witness_3(const ProjectedFace& a, const ProjectedFace& b) {
  const auto &ca = a.corners_z, &cb = b.corners_z;
  for (int pass = 0; pass < 2; ++pass) {
    const auto &edges = pass == 0 ? ca : cb, &other = pass == 0 ? cb : ca;
    for (size_t k = 0; k < 3; ++k) {
      bool separates = true;
      for (const PZ& v : other) separates = separates && orient(edges[k], edges[(k + 1) % 3], v) <= 0;
      if (separates) return Witness::none;
    }
  }
  Z da = cross_z(ca[0], ca[1], ca[2]), db = cross_z(cb[0], cb[1], cb[2]);
  auto F = [&](const PZ& p) -> Z { return db * scaled_height(ca, a.heights_z, da, p) - da * scaled_height(cb, b.heights_z, db, p); };
  int smax = -2, smin = 2;
  auto take = [&](int s) { smax = std::max(smax, s), smin = std::min(smin, s); };
  auto inside = [](const std::vector<PZ>& t, const PZ& p) {
    for (size_t k = 0; k < 3; ++k)
      if (orient(t[k], t[(k + 1) % 3], p) < 0) return false;
    return true;
  };
  for (const PZ& v : cb) if (inside(ca, v)) take(sgn(F(v)));
  for (const PZ& v : ca) if (inside(cb, v)) take(sgn(F(v)));
  for (size_t i = 0; i < 3; ++i)
    for (size_t j = 0; j < 3; ++j) {
      const PZ &s = ca[i], &t = ca[(i + 1) % 3], &p = cb[j], &q = cb[(j + 1) % 3];
      Z ss = cross_z(p, q, s), st = cross_z(p, q, t);
      if (sgn(ss) * sgn(st) >= 0) continue;
      if (orient(s, t, p) * orient(s, t, q) >= 0) continue;
      // X = s + w (t - s) with w = ss / (ss - st): sign F(X) = sign(F(s)(ss - st) + ss(F(t) - F(s))) * sign(ss - st).
      Z fs = F(s), ft = F(t);
      take(sgn(Z(fs * (ss - st) + ss * (ft - fs))) * sgn(Z(ss - st)));
    }
  if (smax == -2) return Witness::none;  // cannot happen for overlapping interiors
  if (smax == 0 && smin == 0) return Witness::local;
  if (smax > 0) return smin <= 0 ? Witness::local : Witness::global;
  return Witness::none;
}

Witness exact_witness_2(const ProjectedFace& a, const ProjectedFace& b) {
  auto ordered = [](const ProjectedFace& f) { return f.corners_z[0].x < f.corners_z[1].x ? std::pair{0, 1} : std::pair{1, 0}; };
  auto [a0, a1] = ordered(a);
  auto [b0, b1] = ordered(b);
  const Z &xa0 = a.corners_z[a0].x, &xa1 = a.corners_z[a1].x, &xb0 = b.corners_z[b0].x, &xb1 = b.corners_z[b1].x;
  Z lo = std::max(xa0, xb0), hi = std::min(xa1, xb1);
  if (!(lo < hi)) return Witness::none;
  Z da = xa1 - xa0, db = xb1 - xb0;
  auto F = [&](const Z& x) -> Z {
    Z ha = a.heights_z[a0] * da + (x - xa0) * (a.heights_z[a1] - a.heights_z[a0]);
    Z hb = b.heights_z[b0] * db + (x - xb0) * (b.heights_z[b1] - b.heights_z[b0]);
    return db * ha - da * hb;
  };
  int s_lo = sgn(F(lo)), s_hi = sgn(F(hi));
  int smax = std::max(s_lo, s_hi), smin = std::min(s_lo, s_hi);
  if (smax == 0 && smin == 0) return Witness::local;
  if (smax > 0) return smin <= 0 ? Witness::local : Witness::global;
  return Witness::none;
}

// Filtered: intervals first, exact integers when an interval sign is uncertain.
Witness witness(int dimension, const ProjectedFace& a, const ProjectedFace& b) {
  try {
    CGAL::Protect_FPU_rounding<true> rounding;
    return dimension == 3 ? witness_3(a.corners_i, a.heights_i, b.corners_i, b.heights_i)
                          : witness_2(a.corners_i, a.heights_i, b.corners_i, b.heights_i);
  } catch (const CGAL::Uncertain_conversion_exception&) {
  }
  return dimension == 3 ? exact_witness_3(a, b) : exact_witness_2(a, b);
}

}  // namespace

struct DirectionProjection::Impl {
  int dimension;
  std::vector<PartFaces> parts;

  Witness strongest(size_t obstacle, size_t moving, bool want_local) const {
    const auto& entries = parts[obstacle].entry;
    const auto& exits = parts[moving].exit;
    Witness best = Witness::none;
    // Entries sorted by lo[0]: for each exit face, scan entries until they start past its box.
    for (const ProjectedFace& b : exits) {
      for (auto it = entries.begin(); it != entries.end() && it->lo[0] <= b.hi[0]; ++it) {
        const ProjectedFace& a = *it;
        if (a.hi[0] < b.lo[0]) continue;
        if (dimension == 3 && (a.hi[1] < b.lo[1] || b.hi[1] < a.lo[1])) continue;
        if (a.hmax < b.hmin) continue;  // a entirely behind b
        Witness w = witness(dimension, a, b);
        if (w == Witness::local) return w;
        if (w == Witness::global) {
          best = w;
          if (!want_local) return w;
        }
      }
    }
    return best;
  }
};

DirectionProjection::DirectionProjection(const Assembly& assembly, const Vec3& d) : impl_(std::make_unique<Impl>()) {
  impl_->dimension = assembly.dimension;
  // Orthogonal rational basis (u, v, d): coordinates (p.u, p.v) on the projection plane, height p.d.
  Vec3 axis = d.x == 0 ? Vec3{1, 0, 0} : Vec3{0, 0, 1};
  if (is_zero(cross(d, axis))) axis = {0, 1, 0};
  Vec3 u = assembly.dimension == 3 ? cross(d, axis) : Vec3{-d.y, d.x, 0};
  Vec3 v = cross(d, u);
  for (const Part& part : assembly.parts) {
    PartFaces faces;
    auto add = [&](ProjectedFace face, const Rational& facing) {
      finish_box(face);
      (facing < 0 ? faces.entry : faces.exit).push_back(std::move(face));
    };
    if (assembly.dimension == 3) {
      for (const TriangleMesh& mesh : part.placed_solids)
        for (const auto& t : mesh.triangles) {
          const Vec3 &p = mesh.vertices[t[0]], &q = mesh.vertices[t[1]], &r = mesh.vertices[t[2]];
          Rational facing = dot(cross(q - p, r - p), d);
          if (facing == 0) continue;  // contains d: a sliding face never witnesses
          ProjectedFace face;
          for (const Vec3* c : {&p, &q, &r}) {
            face.corners.push_back({dot(*c, u), dot(*c, v)});
            face.heights.push_back(dot(*c, d));
          }
          if (cross(face.corners[1] - face.corners[0], face.corners[2] - face.corners[0]) < 0) {
            std::swap(face.corners[1], face.corners[2]);
            std::swap(face.heights[1], face.heights[2]);
          }
          add(std::move(face), facing);
        }
    } else {
      for (const Polygon2& polygon : part.placed_polygons)
        for (size_t k = 0; k < polygon.vertices.size(); ++k) {
          const Vec2 &p = polygon.vertices[k], &q = polygon.vertices[(k + 1) % polygon.vertices.size()];
          Vec3 normal{q.y - p.y, p.x - q.x, 0};  // outward for a counter-clockwise polygon
          Rational facing = dot(normal, d);
          if (facing == 0) continue;
          ProjectedFace face;
          for (const Vec2* c : {&p, &q}) {
            Vec3 c3{c->x, c->y, 0};
            face.corners.push_back({dot(c3, u), 0});
            face.heights.push_back(dot(c3, d));
          }
          add(std::move(face), facing);
        }
    }
    for (auto* list : {&faces.entry, &faces.exit})
      std::sort(list->begin(), list->end(), [](const ProjectedFace& a, const ProjectedFace& b) { return a.lo[0] < b.lo[0]; });
    impl_->parts.push_back(std::move(faces));
  }
  // One common denominator for the direction, so the exact decisions run on integers.
  mpz_class common = 1;
  for (const PartFaces& p : impl_->parts)
    for (const auto* list : {&p.entry, &p.exit})
      for (const ProjectedFace& f : *list) {
        for (const Vec2& c : f.corners) {
          mpz_lcm(common.get_mpz_t(), common.get_mpz_t(), c.x.get_den_mpz_t());
          mpz_lcm(common.get_mpz_t(), common.get_mpz_t(), c.y.get_den_mpz_t());
        }
        for (const Rational& h : f.heights) mpz_lcm(common.get_mpz_t(), common.get_mpz_t(), h.get_den_mpz_t());
      }
  auto scaled = [&](const Rational& r) -> mpz_class { return r.get_num() * (common / r.get_den()); };
  for (PartFaces& p : impl_->parts)
    for (auto* list : {&p.entry, &p.exit})
      for (ProjectedFace& f : *list) {
        for (const Vec2& c : f.corners) f.corners_z.push_back({scaled(c.x), scaled(c.y)});
        for (const Rational& h : f.heights) f.heights_z.push_back(scaled(h));
      }
}

DirectionProjection::~DirectionProjection() = default;
DirectionProjection::DirectionProjection(DirectionProjection&&) noexcept = default;

DirectionProjection::Relation DirectionProjection::relation(size_t obstacle, size_t moving) const {
  Witness w = impl_->strongest(obstacle, moving, true);
  return w == Witness::local ? Relation::local : w == Witness::global ? Relation::global : Relation::free;
}

bool DirectionProjection::blocks(size_t obstacle, size_t moving) const {
  return impl_->strongest(obstacle, moving, false) != Witness::none;
}

bool DirectionProjection::blocks_locally(size_t obstacle, size_t moving) const {
  return relation(obstacle, moving) == Relation::local;
}

}  // namespace apart
