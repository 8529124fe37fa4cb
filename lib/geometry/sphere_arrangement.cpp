// CGAL's sphere arrangement behind arrange_great_arcs (NOTES-GEOMETRY.md: aggregated insertion
// only, no point location, no edge removal in CGAL 5.5).
#include "geometry/sphere_arrangement.h"

#include <CGAL/Arr_geodesic_arc_on_sphere_traits_2.h>
#include <CGAL/Arr_spherical_topology_traits_2.h>
#include <CGAL/Arrangement_on_surface_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost_mp.h>
#include <CGAL/mpz_class.h>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace apart {
namespace {

// Integer coordinates throughout: the arcs' ends and normals come as integer vectors, and the sweep
// only takes cross products (crossings of circles), so no division is needed. First in 256-bit
// integers that throw on overflow (no allocation), then, if they overflow, in GMP integers.
// (Epeck's lazy numbers spent a fifth of the time in std::call_once, one per lazy node, and most
// of the rest in allocation; GMP integers still spend most of it in malloc.)
using Int256 = boost::multiprecision::number<
    boost::multiprecision::cpp_int_backend<256, 256, boost::multiprecision::signed_magnitude, boost::multiprecision::checked, void>>;

mpz_class to_mpz(const mpz_class& x) { return x; }
mpz_class to_mpz(const Int256& x) {
  if (x >= std::numeric_limits<long>::min() && x <= std::numeric_limits<long>::max()) return mpz_class(x.convert_to<long>());
  return mpz_class(x.str());
}
template <class NT> NT from_mpz(const mpz_class& x);
template <> mpz_class from_mpz<mpz_class>(const mpz_class& x) { return x; }
template <> Int256 from_mpz<Int256>(const mpz_class& x) {
  if (x.fits_slong_p()) return Int256(x.get_si());
  return Int256(x.get_str());  // throws std::overflow_error past 256 bits
}

template <class NT>
struct Sphere {
  using Kernel = CGAL::Simple_cartesian<NT>;
  using Traits = CGAL::Arr_geodesic_arc_on_sphere_traits_2<Kernel>;
  using Topology = CGAL::Arr_spherical_topology_traits_2<Traits>;
  using Arrangement = CGAL::Arrangement_on_surface_2<Traits, Topology>;
  using Direction = typename Kernel::Direction_3;
  using Halfedge = typename Arrangement::Halfedge_const_handle;

// Directions and normals are scale-free: integer vectors in, integer vectors out.
static Direction to_direction(const Vec3& v) {
  Vec3 p = primitive(v);
  return Direction(from_mpz<NT>(p.x.get_num()), from_mpz<NT>(p.y.get_num()), from_mpz<NT>(p.z.get_num()));
}
static Vec3 to_vec(const Direction& d) { return {Rational(to_mpz(d.dx())), Rational(to_mpz(d.dy())), Rational(to_mpz(d.dz()))}; }

// The circle a halfedge runs on, oriented so that it runs counter-clockwise about it: then its
// incident face (CGAL: on its left in the parameter space, longitude right and latitude up, which
// is the left seen from outside the sphere) lies on the normal's positive side.
static Vec3 left_normal(Halfedge h) {
  Vec3 n = to_vec(h->curve().normal());
  bool along = (h->direction() == CGAL::ARR_LEFT_TO_RIGHT) == h->curve().is_directed_right();
  return along ? n : Rational(-1) * n;
}

struct Boundary {
  std::vector<Vec3> planes;  // the circles of the face's boundary edges
};

static Boundary boundary_of(typename Arrangement::Face_const_handle f) {
  Boundary b;
  auto add_ccb = [&](typename Arrangement::Ccb_halfedge_const_circulator first) {
    auto h = first;
    do b.planes.push_back(to_vec(h->curve().normal()));
    while (++h != first);
  };
  for (auto it = f->outer_ccbs_begin(); it != f->outer_ccbs_end(); ++it) add_ccb(*it);
  for (auto it = f->inner_ccbs_begin(); it != f->inner_ccbs_end(); ++it) add_ccb(*it);
  return b;
}

// A point strictly inside the face on the left of h: from a point m inside h, a step along the
// left normal T shorter than the way to any boundary circle (a step that crosses no circle of the
// face's boundary stays in the face). m avoids every other boundary circle, so that the step
// cannot run along one of them.
static Vec3 inside_face(Halfedge h, const Boundary& boundary) {
  const Vec3 s = to_vec(h->source()->point()), t = to_vec(h->target()->point()), T = left_normal(h);
  Vec3 m;
  for (int k = 1;; ++k) {
    m = point_inside_arc(s, t, T, k);
    bool clear = true;
    for (const Vec3& p : boundary.planes)
      if (!is_zero(cross(p, T)) && dot(p, m) == 0) clear = false;
    if (clear) break;
  }
  Rational step = 1;
  for (const Vec3& p : boundary.planes) {
    Rational pm = abs(dot(p, m)), pt = abs(dot(p, T));
    if (pm != 0 && pt != 0 && pm / pt < step) step = pm / pt;
  }
  return primitive(m + Rational(step / 2) * T);
}

static bool same_circle(Halfedge a, Halfedge b) {
  return is_zero(cross(to_vec(a->curve().normal()), to_vec(b->curve().normal())));
}

static SphereArrangement arrange(const std::vector<GreatArc>& arcs) {
  Traits traits;
  Arrangement arr(&traits);
  std::vector<typename Traits::Curve_2> curves;
  curves.reserve(arcs.size());
  auto point = traits.construct_point_2_object();
  auto curve = traits.construct_curve_2_object();
  // A whole circle goes in as two half circles: CGAL 5.5's sweep crashed on whole circles that
  // overlap (the same circle twice, from two cones).
  for (const GreatArc& a : arcs) {
    if (a.full) {
      Vec3 u = cross(a.normal, is_zero(cross(a.normal, Vec3{1, 0, 0})) ? Vec3{0, 1, 0} : Vec3{1, 0, 0});
      Direction n = to_direction(a.normal), forward = to_direction(u), back = to_direction(Rational(-1) * u);
      curves.push_back(curve(point(forward), point(back), n));
      curves.push_back(curve(point(back), point(forward), n));
    } else {
      curves.push_back(curve(point(to_direction(a.source)), point(to_direction(a.target)), to_direction(a.normal)));
    }
  }
  CGAL::insert(arr, curves.begin(), curves.end());

  SphereArrangement out;
  std::unordered_map<const void*, size_t> face_index, vertex_index;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    face_index[&*f] = out.faces.size();
    Vec3 interior{0, 0, 1};
    Boundary b = boundary_of(f);
    if (f->number_of_outer_ccbs() > 0) interior = inside_face(*f->outer_ccbs_begin(), b);
    else if (f->number_of_inner_ccbs() > 0) interior = inside_face(*f->inner_ccbs_begin(), b);
    out.faces.push_back({interior});
  }
  // A vertex where exactly one circle passes on (degree 2, both edges on it) is a split point.
  auto is_split = [](typename Arrangement::Vertex_const_handle v) {
    if (v->degree() != 2) return false;
    auto around = v->incident_halfedges();
    Halfedge a = around;
    Halfedge b = ++around;
    return same_circle(a, b);
  };
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v)
    if (!is_split(v)) {
      vertex_index[&*v] = out.vertices.size();
      out.vertices.push_back({primitive(to_vec(v->point())), {}});
    }
  // Edges: from a real vertex (or anywhere on a circle without one) along h, h->next(), ... over
  // split points, which keep the face on the left.
  std::unordered_map<const void*, bool> taken;  // halfedges already in an edge, either sense
  auto trace = [&](Halfedge first) {
    SphereArrangement::Edge e;
    e.left = face_index.at(&*first->face());
    e.right = face_index.at(&*first->twin()->face());
    e.normal = primitive(left_normal(first));
    e.interior = primitive(point_inside_arc(to_vec(first->source()->point()), to_vec(first->target()->point()), left_normal(first), 1));
    Halfedge h = first;
    for (;;) {
      taken[&*h] = taken[&*h->twin()] = true;
      e.pieces.push_back({to_vec(h->source()->point()), to_vec(h->target()->point()), left_normal(h), false});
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
  };
  for (auto h = arr.halfedges_begin(); h != arr.halfedges_end(); ++h)
    if (!taken.count(&*h) && !is_split(h->source())) trace(h);
  for (auto h = arr.halfedges_begin(); h != arr.halfedges_end(); ++h)
    if (!taken.count(&*h)) trace(h);  // circles with no real vertex
  return out;
}
};  // struct Sphere

}  // namespace

Vec3 point_inside_arc(const Vec3& s, const Vec3& t, const Vec3& n, int k) {
  int turn = sgn(dot(cross(s, t), n));
  Vec3 weighted = Rational(k) * s + t;
  if (turn > 0) return weighted;
  if (turn < 0) return Rational(-1) * weighted;
  // a s + b (n x s) with b > 0 lies inside the half turn from s; with (a, b) not along s, inside
  // the whole turn from s back to s
  Vec3 quarter = cross(n, s);
  if (dot(s, t) < 0) return Rational(k - 1) * s + quarter;
  return Rational(-1) * s + Rational(k - 1) * quarter;
}

namespace {

// A shear M = [[1, 0, -a], [0, 1, -b], [0, 0, 1]] (integer, determinant 1, so directions, great
// circles, orientation and integrality survive it), chosen so that no circle passes through the
// poles in the sheared frame: then no arc is vertical (CGAL 5.5's sweep crashed on overlapping
// arcs through the poles). Directions map by M, normals by M^-T (n . d is unchanged).
struct Shear {
  Rational a = 0, b = 0;
  Vec3 direction_in(const Vec3& d) const { return {d.x - a * d.z, d.y - b * d.z, d.z}; }
  Vec3 direction_out(const Vec3& d) const { return {d.x + a * d.z, d.y + b * d.z, d.z}; }
  Vec3 normal_in(const Vec3& n) const { return {n.x, n.y, a * n.x + b * n.y + n.z}; }
  Vec3 normal_out(const Vec3& n) const { return {n.x, n.y, n.z - a * n.x - b * n.y}; }
};

Shear shear_avoiding_poles(const std::vector<GreatArc>& arcs) {
  for (int r = 0;; ++r)  // the candidates (a, b) on squares of growing radius; each circle rules out one line of them
    for (int a = -r; a <= r; ++a)
      for (int b = -r; b <= r; ++b) {
        if (std::max(std::abs(a), std::abs(b)) != r) continue;
        Shear s{a, b};
        if (std::none_of(arcs.begin(), arcs.end(), [&](const GreatArc& arc) { return s.normal_in(arc.normal).z == 0; }))
          return s;
      }
}

SphereArrangement arrange_sheared(const std::vector<GreatArc>& arcs) {
  try {
    return Sphere<Int256>::arrange(arcs);
  } catch (const std::overflow_error&) {
    return Sphere<mpz_class>::arrange(arcs);
  }
}

}  // namespace

SphereArrangement arrange_great_arcs(const std::vector<GreatArc>& given) {
  Shear shear = shear_avoiding_poles(given);
  std::vector<GreatArc> arcs;
  for (const GreatArc& a : given)
    arcs.push_back({shear.direction_in(a.source), shear.direction_in(a.target), shear.normal_in(a.normal), a.full});
  SphereArrangement out = arrange_sheared(arcs);
  for (auto& v : out.vertices) v.point = primitive(shear.direction_out(v.point));
  for (auto& f : out.faces) f.interior = primitive(shear.direction_out(f.interior));
  for (auto& e : out.edges) {
    e.interior = primitive(shear.direction_out(e.interior));
    e.normal = primitive(shear.normal_out(e.normal));
    for (GreatArc& piece : e.pieces)
      piece = {shear.direction_out(piece.source), shear.direction_out(piece.target), shear.normal_out(piece.normal), false};
  }
  return out;
}


}  // namespace apart
