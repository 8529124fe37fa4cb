// CGAL's sphere arrangement behind arrange_great_arcs (NOTES-GEOMETRY.md: aggregated insertion
// only, no point location, no edge removal in CGAL 5.5).
//
// Integer coordinates throughout: the arcs' ends and normals come as integer vectors and the
// sweep only takes cross products (the crossings of circles), so no division is needed; the
// representatives are integer combinations too. First in 256-bit integers that throw on overflow
// (no allocation), and if they overflow, all again in GMP integers. (A 128-bit first try was
// slower on the stick puzzles: it overflowed on most part pairs.) (Measured on the 18-stick log
// cabin: Epeck's lazy numbers spent a fifth of the time in std::call_once, one per lazy node, and
// most of the rest in allocation, as did GMP integers and rationals around the sweep.)
#include "geometry/sphere_arrangement.h"

#include <CGAL/Arr_geodesic_arc_on_sphere_traits_2.h>
#include <CGAL/Arr_spherical_topology_traits_2.h>
#include <CGAL/Arrangement_on_surface_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost_mp.h>
#include <CGAL/mpz_class.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <limits>
#include <list>
#include <map>
#include <set>
#include <stdexcept>
#include <unordered_map>

namespace apart {
namespace {

using Int256 = boost::multiprecision::number<
    boost::multiprecision::cpp_int_backend<256, 256, boost::multiprecision::signed_magnitude, boost::multiprecision::checked, void>>;

mpz_class to_mpz(const mpz_class& x) { return x; }
template <class Fixed>
mpz_class to_mpz(const Fixed& x) {
  if (x >= std::numeric_limits<long>::min() && x <= std::numeric_limits<long>::max()) return mpz_class(x.template convert_to<long>());
  return mpz_class(x.str());
}
template <class NT> NT from_mpz(const mpz_class& x);
template <> mpz_class from_mpz<mpz_class>(const mpz_class& x) { return x; }
template <class Fixed>
Fixed fixed_from_mpz(const mpz_class& x) {
  if (x.fits_slong_p()) return Fixed(x.get_si());
  return Fixed(x.get_str());  // throws std::overflow_error past its bits
}
template <> Int256 from_mpz<Int256>(const mpz_class& x) { return fixed_from_mpz<Int256>(x); }
mpz_class gcd_of(const mpz_class& a, const mpz_class& b) { return gcd(a, b); }
Int256 gcd_of(const Int256& a, const Int256& b) { return boost::multiprecision::gcd(a, b); }
size_t bit_length(const mpz_class& x) { return x == 0 ? 0 : mpz_sizeinbase(x.get_mpz_t(), 2); }
size_t bit_length(const Int256& x) { return x == 0 ? 0 : boost::multiprecision::msb(boost::multiprecision::abs(x)) + 1; }
double approximate(const mpz_class& x) { return x.get_d(); }
double approximate(const Int256& x) { return x.template convert_to<double>(); }

template <class NT>
struct Sphere {
  using Kernel = CGAL::Simple_cartesian<NT>;
  using Traits = CGAL::Arr_geodesic_arc_on_sphere_traits_2<Kernel>;
  using Topology = CGAL::Arr_spherical_topology_traits_2<Traits>;
  using Arrangement = CGAL::Arrangement_on_surface_2<Traits, Topology>;
  using Direction = typename Kernel::Direction_3;
  using Halfedge = typename Arrangement::Halfedge_const_handle;
  using V = std::array<NT, 3>;

  static V cross(const V& a, const V& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
  static NT dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  static int sign(const NT& x) { return x > 0 ? 1 : x < 0 ? -1 : 0; }
  static bool zero(const V& a) { return a[0] == 0 && a[1] == 0 && a[2] == 0; }
  static V combine(const NT& p, const V& a, const NT& q, const V& b) { return {p * a[0] + q * b[0], p * a[1] + q * b[1], p * a[2] + q * b[2]}; }
  static V negated(const V& a) { return {-a[0], -a[1], -a[2]}; }
  static NT magnitude(const NT& x) { return x < 0 ? NT(-x) : x; }
  static size_t bits(const V& v) { return std::max({bit_length(v[0]), bit_length(v[1]), bit_length(v[2])}); }
  static NT power_of_two(size_t e) {
    NT p = 1;
    for (size_t i = 0; i < e; ++i) p *= 2;
    return p;
  }
  static V primitive(V v) {
    NT g = gcd_of(gcd_of(magnitude(v[0]), magnitude(v[1])), magnitude(v[2]));
    if (g > 1)
      for (NT& c : v) c /= g;
    return v;
  }
  // Integer vectors in (a rational vector is scaled to its primitive integer one), out as Vec3.
  static V from_vec(const Vec3& v) {
    if (v.x.get_den() == 1 && v.y.get_den() == 1 && v.z.get_den() == 1)
      return {from_mpz<NT>(v.x.get_num()), from_mpz<NT>(v.y.get_num()), from_mpz<NT>(v.z.get_num())};
    return from_vec(apart::primitive(v));
  }
  static Vec3 to_vec(const V& v) { return {Rational(to_mpz(v[0])), Rational(to_mpz(v[1])), Rational(to_mpz(v[2]))}; }
  static V of(const Direction& d) { return {d.dx(), d.dy(), d.dz()}; }

  // A shear M = [[1, 0, -a], [0, 1, -b], [0, 0, 1]] (integer, determinant 1: directions, great
  // circles, orientation and integrality survive it), chosen so that no circle passes through
  // the poles in the sheared frame: then no arc is vertical (CGAL 5.5's sweep crashed on
  // overlapping arcs through the poles). Directions map by M, normals by M^-T (n . d unchanged).
  struct Shear {
    NT a = 0, b = 0;
    V direction_in(const V& d) const { return {d[0] - a * d[2], d[1] - b * d[2], d[2]}; }
    V direction_out(const V& d) const { return {d[0] + a * d[2], d[1] + b * d[2], d[2]}; }
    V normal_in(const V& n) const { return {n[0], n[1], a * n[0] + b * n[1] + n[2]}; }
    V normal_out(const V& n) const { return {n[0], n[1], n[2] - a * n[0] - b * n[1]}; }
  };
  static Shear shear_avoiding_poles(const std::vector<V>& normals) {
    for (int r = 0;; ++r)  // candidates (a, b) on squares of growing radius; each circle rules out one line of them
      for (int a = -r; a <= r; ++a)
        for (int b = -r; b <= r; ++b) {
          if (std::max(std::abs(a), std::abs(b)) != r) continue;
          Shear s{a, b};
          if (std::none_of(normals.begin(), normals.end(), [&](const V& n) { return s.normal_in(n)[2] == 0; })) return s;
        }
  }

  // A direction strictly inside the arc from s counter-clockwise about n to t (s == t: the whole
  // circle but s), weighted k : 1 where that is possible: other weights give other points. Inside
  // a half turn a s + b (n x s) with b > 0 is, inside a whole turn any (a, b) not along s.
  static V inside_arc(const V& s, const V& t, const V& n, int k) {
    int turn = sign(dot(cross(s, t), n));
    // Weighted by the other end's length (to within a factor 2, powers of two): s + t of ends whose
    // lengths differ by orders (decimal CAD coordinates) lies next to the longer end, and the face
    // points stepped from it next to a corner; ends of like length keep the plain sum.
    NT ws = 1, wt = 1;
    const size_t bs = bits(s), bt = bits(t);
    if (bs > bt + 1) wt = power_of_two(bs - bt);
    if (bt > bs + 1) ws = power_of_two(bt - bs);
    if (turn > 0) return combine(k * ws, s, wt, t);
    if (turn < 0) return combine(-k * ws, s, -wt, t);
    V quarter = cross(n, s);
    if (dot(s, t) < 0) return combine(k - 1, s, 1, quarter);
    return combine(-1, s, k - 1, quarter);
  }

  // The circle a halfedge runs on, oriented so that it runs counter-clockwise about it: then its
  // incident face (CGAL: on its left in the parameter space, longitude right and latitude up,
  // which is the left seen from outside the sphere) lies on the normal's positive side.
  static V left_normal(Halfedge h) {
    V n = of(h->curve().normal());
    bool along = (h->direction() == CGAL::ARR_LEFT_TO_RIGHT) == h->curve().is_directed_right();
    return along ? n : negated(n);
  }

  static std::vector<V> boundary_planes(typename Arrangement::Face_const_handle f) {
    std::vector<V> planes;
    auto add_ccb = [&](typename Arrangement::Ccb_halfedge_const_circulator first) {
      auto h = first;
      do planes.push_back(of(h->curve().normal()));
      while (++h != first);
    };
    for (auto it = f->outer_ccbs_begin(); it != f->outer_ccbs_end(); ++it) add_ccb(*it);
    for (auto it = f->inner_ccbs_begin(); it != f->inner_ccbs_end(); ++it) add_ccb(*it);
    return planes;
  }

  // A point strictly inside the face on the left of h: from a point m inside h, a step along the
  // left normal T shorter than the way to any circle of the face's boundary (a step that crosses
  // none of them stays in the face). m avoids every other boundary circle, so that the step
  // cannot run along one of them. The step is num / (2 den) of T: the point 2 den m + num T, or
  // shorter (2 j den m + num T) where that is one of the face's isolated vertices `avoid`: each
  // can be hit by one step only.
  static V inside_face(Halfedge h, const std::vector<V>& planes, const std::vector<V>& avoid) {
    const V s = of(h->source()->point()), t = of(h->target()->point()), T = left_normal(h);
    V m;
    for (int k = 1;; ++k) {
      m = inside_arc(s, t, T, k);
      bool clear = true;
      for (const V& p : planes)
        if (!zero(cross(p, T)) && dot(p, m) == 0) clear = false;
      if (clear) break;
    }
    NT num = 1, den = 1;
    for (const V& p : planes) {
      NT pm = magnitude(dot(p, m)), pt = magnitude(dot(p, T));
      if (pm != 0 && pt != 0 && pm * den < num * pt) num = pm, den = pt;
    }
    for (NT j = 1;; j += 1) {
      V r = combine(2 * j * den, m, num, T);
      if (std::none_of(avoid.begin(), avoid.end(), [&](const V& a) { return zero(cross(a, r)) && dot(a, r) > 0; })) return r;
    }
  }

  // A face's point r as a person would write the direction: the first of r rounded to 1, 2, 4,
  // ... 2^20 units that lies strictly on r's side of every circle of the face's boundary (then
  // in the face: a region no such circle crosses meets no boundary arc) and is none of its
  // isolated vertices; r itself where none is, or where r lies on one of those circles. Exact:
  // the doubles only propose. A plan reads (1, 1, 2), not a 19-digit vector beside it.
  static V rounded_inside(const V& r, const std::vector<V>& planes, const std::vector<V>& avoid, const Shear& shear) {
    std::vector<int> side;
    for (const V& p : planes) {
      side.push_back(sign(dot(p, r)));
      if (side.back() == 0) return r;
    }
    const V out = shear.direction_out(r);
    const double x = approximate(out[0]), y = approximate(out[1]), z = approximate(out[2]);
    const double length = std::sqrt(x * x + y * y + z * z);
    if (!(length > 0) || !std::isfinite(length)) return r;
    for (long units = 1; units <= (1L << 20); units *= 2) {
      const double scale = static_cast<double>(units) / length;
      const V c = shear.direction_in(V{NT(static_cast<long>(std::llround(x * scale))), NT(static_cast<long>(std::llround(y * scale))), NT(static_cast<long>(std::llround(z * scale)))});
      if (zero(c)) continue;
      bool inside = true;
      for (size_t i = 0; i < planes.size() && inside; ++i) inside = sign(dot(planes[i], c)) == side[i];
      if (inside && std::none_of(avoid.begin(), avoid.end(), [&](const V& a) { return zero(cross(a, c)) && dot(a, c) > 0; })) return c;
    }
    return r;
  }

  static bool same_circle(Halfedge a, Halfedge b) { return zero(cross(of(a->curve().normal()), of(b->curve().normal()))); }

  struct Arc {
    V source, target, normal;
    bool full;
  };

  // The same point set with no two arcs overlapping: per great circle the union of its arcs as
  // disjoint arcs (or the whole circle). CGAL 5.5's sweep asserts (Surface_sweep_2_impl.h:634,
  // with assertions on; without them it went on) on overlapping arcs of one circle, which the
  // cones of a part pair give all the time. The cells depend only on the union of the arcs, so
  // nothing changes: an end inside a merged arc was a split point.
  static std::vector<Arc> without_overlaps(const std::vector<Arc>& arcs) {
    std::map<V, std::vector<Arc>> by_circle;
    for (Arc a : arcs) {
      V n = primitive(a.normal);
      int first = sign(n[0] != 0 ? n[0] : n[1] != 0 ? n[1] : n[2]);
      if (first < 0) {  // the arc from s counter-clockwise about -n to t runs from t about n to s
        n = negated(n);
        std::swap(a.source, a.target);
      }
      a.normal = n;
      by_circle[n].push_back(a);
    }
    std::vector<Arc> out;
    for (const auto& circle : by_circle) {
      const V& n = circle.first;  // (a named copy: clang 14 lambdas cannot capture structured bindings)
      const std::vector<Arc>& on = circle.second;
      const V u = zero(cross(n, V{1, 0, 0})) ? cross(n, V{0, 1, 0}) : cross(n, V{1, 0, 0}), w = cross(n, u);
      auto half = [&](const V& d) {
        int y = sign(dot(d, w)), x = sign(dot(d, u));
        return (y > 0 || (y == 0 && x > 0)) ? 0 : 1;
      };
      struct End {
        V d;
        bool turn;  // the end of the first turn (u seen again after a whole turn)
      };
      auto less = [&](const End& a, const End& b) {
        if (a.turn != b.turn) return !a.turn;
        int ha = half(a.d), hb = half(b.d);
        return ha != hb ? ha < hb : sign(dot(cross(a.d, b.d), n)) > 0;
      };
      bool full = false;
      std::vector<std::pair<End, End>> spans;
      for (const Arc& a : on) {
        End start{a.source, false}, end{a.target, false};
        if (a.full || (!less(start, end) && !less(end, start))) full = true;  // a whole circle, or s round to s
        else if (less(start, end)) spans.push_back({start, end});
        else {  // past u: split there
          spans.push_back({start, End{u, true}});
          if (less(End{u, false}, end)) spans.push_back({End{u, false}, end});
        }
      }
      if (!full) {
        std::sort(spans.begin(), spans.end(), [&](const auto& a, const auto& b) { return less(a.first, b.first); });
        std::vector<std::pair<End, End>> merged;
        for (const auto& span : spans) {
          if (!merged.empty() && !less(merged.back().second, span.first)) {
            if (less(merged.back().second, span.second)) merged.back().second = span.second;
          } else {
            merged.push_back(span);
          }
        }
        full = merged.size() == 1 && !less(End{u, false}, merged[0].first) && merged[0].second.turn;
        if (!full)
          for (const auto& [a, b] : merged) out.push_back({a.d, b.d, n, false});
      }
      if (full) out.push_back({{}, {}, n, true});
    }
    return out;
  }

  static SphereArrangement arrange(const std::vector<GreatArc>& given, const KeepEdges& keep, const std::vector<Vec3>& given_points) {
    std::vector<Arc> arcs;
    std::vector<V> normals;
    for (const GreatArc& a : given) {
      arcs.push_back({a.full ? V{} : from_vec(a.source), a.full ? V{} : from_vec(a.target), from_vec(a.normal), a.full});
      normals.push_back(arcs.back().normal);
    }
    const Shear shear = shear_avoiding_poles(normals);
    for (Arc& a : arcs) a = {shear.direction_in(a.source), shear.direction_in(a.target), shear.normal_in(a.normal), a.full};
    arcs = without_overlaps(arcs);
    Traits traits;
    Arrangement arr(&traits);
    std::vector<typename Traits::Curve_2> curves;
    curves.reserve(arcs.size());
    auto point = traits.construct_point_2_object();
    auto curve = traits.construct_curve_2_object();
    auto direction = [](const V& v) { return Direction(v[0], v[1], v[2]); };
    // A whole circle goes in as two half circles: CGAL 5.5's sweep crashed on whole circles
    // that overlap (the same circle twice, from two cones).
    for (const Arc& a : arcs) {
      const V& n = a.normal;
      if (a.full) {
        V u = cross(n, zero(cross(n, V{1, 0, 0})) ? V{0, 1, 0} : V{1, 0, 0});
        curves.push_back(curve(point(direction(u)), point(direction(negated(u))), direction(n)));
        curves.push_back(curve(point(direction(negated(u))), point(direction(u)), direction(n)));
      } else {
        curves.push_back(curve(point(direction(a.source)), point(direction(a.target)), direction(n)));
      }
    }
    // The curves' x-monotone pieces and the points in one sweep (what CGAL::insert does for
    // curves alone, with the points added to the isolated ones).
    std::list<typename Traits::X_monotone_curve_2> xcurves;
    std::list<typename Traits::Point_2> points;
    CGAL::Ss2::make_x_monotone(curves.begin(), curves.end(), std::back_inserter(xcurves), std::back_inserter(points), &traits);
    std::set<V> wanted;  // the given points, sheared, primitive
    for (const Vec3& p : given_points) {
      const V d = primitive(shear.direction_in(from_vec(p)));
      if (wanted.insert(d).second) points.push_back(point(direction(d)));
    }
    CGAL::insert_empty(arr, xcurves.begin(), xcurves.end(), points.begin(), points.end());

    auto direction_out = [&](const V& d) { return to_vec(primitive(shear.direction_out(d))); };
    SphereArrangement out;
    std::unordered_map<const void*, size_t> face_index, vertex_index;
    for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
      face_index[&*f] = out.faces.size();
      Vec3 interior{0, 0, 1};
      std::vector<V> isolated;
      for (auto v = f->isolated_vertices_begin(); v != f->isolated_vertices_end(); ++v) isolated.push_back(of(v->point()));
      if (f->number_of_outer_ccbs() + f->number_of_inner_ccbs() > 0) {
        const std::vector<V> planes = boundary_planes(f);
        const Halfedge h = f->number_of_outer_ccbs() > 0 ? Halfedge(*f->outer_ccbs_begin()) : Halfedge(*f->inner_ccbs_begin());
        interior = direction_out(rounded_inside(inside_face(h, planes, isolated), planes, isolated, shear));
      }
      else if (!isolated.empty()) {
        // The whole sphere but points: a direction none of them is.
        V d{0, 0, 1};
        for (NT k = 1; std::any_of(isolated.begin(), isolated.end(), [&](const V& a) { return zero(cross(a, d)) && dot(a, d) > 0; }); k += 1)
          d = V{k, k * k, 1};
        interior = direction_out(d);
      }
      out.faces.push_back({interior});
    }
    // A vertex where exactly one circle passes on (degree 2, both edges on it) is a split point,
    // unless it is a given point.
    auto is_split = [&](typename Arrangement::Vertex_const_handle v) {
      if (v->degree() != 2 || wanted.count(primitive(of(v->point())))) return false;
      auto around = v->incident_halfedges();
      Halfedge a = around;
      Halfedge b = ++around;
      return same_circle(a, b);
    };
    for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v)
      if (!is_split(v)) {
        vertex_index[&*v] = out.vertices.size();
        out.vertices.push_back({direction_out(of(v->point())), {}, v->is_isolated() ? face_index.at(&*v->face()) : SphereArrangement::none});
      }
    // Edges: from a real vertex (or anywhere on a circle without one) along h, h->next(), ...
    // over split points, which keep the face on the left.
    std::unordered_map<const void*, bool> taken;  // halfedges already in an edge, either sense
    std::vector<std::vector<Halfedge>> chains;
    auto trace = [&](Halfedge first) {
      SphereArrangement::Edge e;
      e.left = face_index.at(&*first->face());
      e.right = face_index.at(&*first->twin()->face());
      const V T = left_normal(first);
      e.normal = to_vec(primitive(shear.normal_out(T)));
      e.interior = direction_out(inside_arc(of(first->source()->point()), of(first->target()->point()), T, 1));
      std::vector<Halfedge> chain;
      Halfedge h = first;
      for (;;) {
        taken[&*h] = taken[&*h->twin()] = true;
        chain.push_back(h);
        if (!is_split(h->target()) || h->next() == first) break;
        h = h->next();
      }
      auto start = vertex_index.find(&*first->source()), end = vertex_index.find(&*h->target());
      if (start != vertex_index.end()) {
        e.ends[0] = start->second, e.ends[1] = end->second;
        out.vertices[e.ends[0]].edges.push_back(out.edges.size());
        out.vertices[e.ends[1]].edges.push_back(out.edges.size());
      }
      out.edges.push_back(std::move(e));
      chains.push_back(std::move(chain));
    };
    for (auto h = arr.halfedges_begin(); h != arr.halfedges_end(); ++h)
      if (!taken.count(&*h) && !is_split(h->source())) trace(h);
    for (auto h = arr.halfedges_begin(); h != arr.halfedges_end(); ++h)
      if (!taken.count(&*h)) trace(h);  // circles with no real vertex
    if (keep) {
      std::vector<bool> wanted = keep(out);
      for (size_t e = 0; e < out.edges.size(); ++e)
        if (e < wanted.size() && wanted[e])
          for (Halfedge h : chains[e])
            out.edges[e].pieces.push_back({direction_out(of(h->source()->point())), direction_out(of(h->target()->point())),
                                           to_vec(primitive(shear.normal_out(left_normal(h)))), false});
    }
    return out;
  }
};  // struct Sphere

}  // namespace

SphereArrangement arrange_great_arcs(const std::vector<GreatArc>& arcs, const KeepEdges& keep, const std::vector<Vec3>& points) {
  try {
    return Sphere<Int256>::arrange(arcs, keep, points);
  } catch (const std::overflow_error&) {
    return Sphere<mpz_class>::arrange(arcs, keep, points);
  }
}

}  // namespace apart
