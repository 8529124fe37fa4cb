// The stick maze (families.h): a touching lattice of sticks along three axes held together by
// n-gon pegs. Everything is integer or rational: tight pegs are integer polygons; loose ones are
// regular polygons written as decimals (SGAL's kind), smaller than their holes. Holes are cut
// into convex sectors by rays from the hole's centre through the polygon's corners.
#include "datasets/families.h"

#include "core/union_find.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <stdexcept>

namespace apart::datasets {
namespace {

constexpr int kCell = 3000;       // edge of a lattice cell (a stick's square section)
constexpr int kPegRadius = 1000;  // circumradius of a peg's polygon
constexpr int kPegDepth = 1000;   // peg length = hole depth
constexpr int kFirst = -1, kLast = 5;  // a stick's cells along its axis (it sticks out of the 0..4 lattice)

using Cell = std::array<int, 3>;

// A peg and its hole. Tight: one integer n-gon for both. Loose: the hole a regular n-gon of
// circumradius kPegRadius, the peg one of kLoosePeg and kLooseLength long (so it touches neither
// the hole's walls nor its bottom), each corner's coordinates written as 15-digit decimals, as
// SGAL's files have them: rounded where they lie, so that polygons at different places are not
// translates of each other and their facets are nearly, not exactly, parallel.
constexpr int kLoosePeg = 950, kLooseLength = 950;

Rational fifteen_digits(double x) {
  char text[64];
  std::snprintf(text, sizeof text, "%.15g", x);
  return parse_rational(text);
}
struct PegShape {
  int sides;
  bool loose;
};

Vec3 point(int axis_u, const Rational& u, const Rational& v, const Rational& w) {
  // (u, v, w) along the axes (h+1, h+2, h) of a right-handed cyclic frame, h = the normal axis.
  Vec3 p;
  p[(axis_u + 2) % 3] = w;
  p[axis_u] = u;
  p[(axis_u + 1) % 3] = v;
  return p;
}

// A convex polygon of the (u, v) plane (counter-clockwise) extruded along the third axis `h`
// from w0 to w1 > w0: a closed, outward-oriented mesh. (u, v, h) is a cyclic frame, so
// counter-clockwise in (u, v) faces +h.
TriangleMesh prism(const std::vector<Vec2>& polygon, int h, const Rational& w0, const Rational& w1) {
  TriangleMesh mesh;
  const int u = (h + 1) % 3;
  const auto n = static_cast<uint32_t>(polygon.size());
  for (const Vec2& p : polygon) mesh.vertices.push_back(point(u, p.x, p.y, w0));
  for (const Vec2& p : polygon) mesh.vertices.push_back(point(u, p.x, p.y, w1));
  for (uint32_t k = 1; k + 1 < n; ++k) {
    mesh.triangles.push_back({0, k + 1, k});          // bottom, facing -h
    mesh.triangles.push_back({n, n + k, n + k + 1});  // top, facing +h
  }
  for (uint32_t k = 0; k < n; ++k) {
    const uint32_t next = (k + 1) % n;
    mesh.triangles.push_back({k, next, n + next});
    mesh.triangles.push_back({k, n + next, n + k});
  }
  return mesh;
}

// The peg's section: a regular n-gon of circumradius kPegRadius about `centre`, corners rounded to
// integers, turned by pi/n so that the square is axis-aligned. Refused where rounding would leave
// it not strictly convex.
// Loose: the regular n-gon of circumradius `radius`, corners on the decimal grid.
std::vector<Vec2> peg_polygon(int sides, const Vec2& centre, bool loose = false, int radius = kPegRadius) {
  std::vector<Vec2> out;
  for (int k = 0; k < sides; ++k) {
    const double angle = std::numbers::pi * (2 * k + 1) / sides;
    if (loose)
      out.push_back({fifteen_digits(centre.x.get_d() + radius * std::cos(angle)), fifteen_digits(centre.y.get_d() + radius * std::sin(angle))});
    else
      out.push_back({centre.x + Rational(std::lround(radius * std::cos(angle))), centre.y + Rational(std::lround(radius * std::sin(angle)))});
  }
  for (int k = 0; k < sides; ++k)
    if (cross(out[(k + 1) % sides] - out[k], out[(k + 2) % sides] - out[(k + 1) % sides]) <= 0)
      throw std::invalid_argument("stick_maze: a " + std::to_string(sides) + "-gon of radius " + std::to_string(kPegRadius) +
                                  " is not strictly convex on integers");
  return out;
}

// The square [centre - half, centre + half]^2 less the convex polygon about its centre, as convex
// sectors: from each polygon corner a cut out to the square's boundary, roughly along the ray from
// the centre (where that ray leaves the square, rounded to an integer point of the same side, so
// that every coordinate stays an integer and the cone engine's hulls stay on small integers;
// `exact`: where it leaves, a rational point); between two consecutive cuts the part of the
// square outside the polygon. Convex when each cut runs inside the normal cone of its corner
// (between the outward normals of the corner's two edges): checked exactly, and refused otherwise.
std::vector<std::vector<Vec2>> annulus_sectors(const std::vector<Vec2>& polygon, const Vec2& centre, const Rational& half, bool exact = false) {
  const std::vector<Vec2> corners = {{centre.x + half, centre.y + half}, {centre.x - half, centre.y + half},
                                     {centre.x - half, centre.y - half}, {centre.x + half, centre.y - half}};
  auto round = [&](const Rational& x) { return exact ? x : Rational(static_cast<long>(std::lround(x.get_d()))); };
  const size_t n = polygon.size();
  std::vector<Vec2> cuts;
  for (size_t k = 0; k < n; ++k) {
    const Vec2 w = polygon[k] - centre;
    const Rational ax = w.x < 0 ? -w.x : w.x, ay = w.y < 0 ? -w.y : w.y;
    Vec2 exit;
    const Rational right = centre.x + half, left = centre.x - half, top = centre.y + half, bottom = centre.y - half;
    if (ax >= ay) exit = Vec2{w.x > 0 ? right : left, round(centre.y + half / ax * w.y)};
    else exit = Vec2{round(centre.x + half / ay * w.x), w.y > 0 ? top : bottom};
    const Vec2 before = polygon[k] - polygon[(k + n - 1) % n], after = polygon[(k + 1) % n] - polygon[k];
    const Vec2 out_before{before.y, -before.x}, out_after{after.y, -after.x}, d = exit - polygon[k];
    if (cross(out_before, d) < 0 || cross(d, out_after) < 0)
      throw std::logic_error("stick_maze: a sector cut leaves its corner's normal cone");
    cuts.push_back(exit);
  }
  std::vector<std::vector<Vec2>> sectors;
  for (size_t k = 0; k < n; ++k) {
    const Vec2 &a = polygon[k], &b = polygon[(k + 1) % n], &ea = cuts[k], &eb = cuts[(k + 1) % n];
    std::vector<Vec2> passed;
    for (const Vec2& q : corners)
      if (cross(ea - centre, q - centre) > 0 && cross(q - centre, eb - centre) > 0) passed.push_back(q);
    std::sort(passed.begin(), passed.end(), [&](const Vec2& p, const Vec2& q) { return cross(p - centre, q - centre) > 0; });
    std::vector<Vec2> sector = {a, ea};
    sector.insert(sector.end(), passed.begin(), passed.end());
    sector.push_back(eb);
    sector.push_back(b);
    for (size_t i = 0; i < sector.size(); ++i) {
      const Vec2 &p = sector[i], &q = sector[(i + 1) % sector.size()], &r = sector[(i + 2) % sector.size()];
      if (cross(q - p, r - q) <= 0) throw std::logic_error("stick_maze: a hole sector is not strictly convex");
    }
    sectors.push_back(std::move(sector));
  }
  return sectors;
}

struct Stick {
  int axis;  // 0, 1, 2: x, y, z
  int a, b;  // its lattice coordinates on axes axis + 1 (even) and axis + 2 (odd)
  std::string name;
};

Cell cell_of(const Stick& s, int along) {
  Cell c{};
  c[s.axis] = along, c[(s.axis + 1) % 3] = s.a, c[(s.axis + 2) % 3] = s.b;
  return c;
}

// Two sticks touching across one face of a lattice cell: `normal` the face's axis, `sense` from
// the first stick's cell to the second's.
struct Contact {
  size_t first, second;
  Cell first_cell;
  int normal, sense;
};

// A peg of one stick in the other's hole, at a contact.
struct Peg {
  size_t owner, holed;
  Cell owner_cell;
  int normal, sense;  // from the owner's cell into the holed stick's
};

std::vector<Stick> lattice_sticks() {
  std::vector<Stick> sticks;
  const char* axes = "xyz";
  for (int axis = 0; axis < 3; ++axis)
    for (int a : {0, 2, 4})
      for (int b : {1, 3})
        sticks.push_back({axis, a, b,
                          std::string(1, axes[axis]) + "_" + axes[(axis + 1) % 3] + std::to_string(a) + "_" + axes[(axis + 2) % 3] +
                              std::to_string(b)});
  return sticks;
}

std::vector<Contact> lattice_contacts(const std::vector<Stick>& sticks) {
  std::map<Cell, size_t> owner;
  for (size_t s = 0; s < sticks.size(); ++s)
    for (int t = kFirst; t <= kLast; ++t) owner[cell_of(sticks[s], t)] = s;
  std::vector<Contact> contacts;
  for (size_t s = 0; s < sticks.size(); ++s)
    for (int t = kFirst; t <= kLast; ++t)
      for (int normal = 0; normal < 3; ++normal)
        for (int sense : {-1, 1}) {
          Cell next = cell_of(sticks[s], t);
          next[normal] += sense;
          auto it = owner.find(next);
          if (it != owner.end() && it->second > s) contacts.push_back({s, it->second, cell_of(sticks[s], t), normal, sense});
        }
  return contacts;
}

// Pegs so that, for each axis, the pegs across it (their axis another one) join all sticks but
// `loose`: the first useful contact in lattice order gets a peg, owned alternately by either stick.
std::vector<Peg> choose_pegs(const std::vector<Contact>& contacts, size_t sticks, size_t loose) {
  std::vector<UnionFind> across(3, UnionFind(sticks));  // across[b]: pegs whose axis is not b
  std::vector<Peg> pegs;
  for (const Contact& c : contacts) {
    if (c.first == loose || c.second == loose) continue;
    bool useful = false;
    for (int b = 0; b < 3; ++b)
      if (b != c.normal && across[b].find(c.first) != across[b].find(c.second)) useful = true;
    if (!useful) continue;
    for (int b = 0; b < 3; ++b)
      if (b != c.normal) across[b].join(c.first, c.second);
    Cell other = c.first_cell;
    other[c.normal] += c.sense;
    if (pegs.size() % 2 == 0) pegs.push_back({c.first, c.second, c.first_cell, c.normal, c.sense});
    else pegs.push_back({c.second, c.first, other, c.normal, -c.sense});
  }
  for (int b = 0; b < 3; ++b)
    for (size_t s = 0; s < sticks; ++s)
      if (s != loose && across[b].find(s) != across[b].find(loose == 0 ? 1 : 0))
        throw std::logic_error("stick_maze: the lattice's contacts do not join every stick");
  return pegs;
}

// One stick as convex pieces: runs of plain cells as boxes; a cell with holes as the box left
// between its holed faces and, per holed face, the sectors around the hole; its pegs.
Part stick_part(const Stick& stick, const std::vector<Peg>& pegs, size_t index, const PegShape& shape) {
  struct Face {
    int normal, sense;
  };
  std::map<int, std::vector<Face>> holes;  // cell along the axis -> holed faces
  for (const Peg& p : pegs)
    if (p.holed == index) {
      Cell c = p.owner_cell;
      c[p.normal] += p.sense;
      holes[c[stick.axis]].push_back({p.normal, -p.sense});
    }
  auto lo = [](int t) { return Rational(t * kCell); };
  auto box = [&](int from, int to) {  // cells from..to - 1 along the axis
    Vec3 a, b;
    a[stick.axis] = lo(from), b[stick.axis] = lo(to);
    for (int k : {1, 2}) {
      const int axis = (stick.axis + k) % 3, coordinate = k == 1 ? stick.a : stick.b;
      a[axis] = lo(coordinate), b[axis] = lo(coordinate + 1);
    }
    return std::pair{a, b};
  };
  Part part;
  part.name = stick.name;
  part.convex_pieces = true;
  int run = kFirst;
  for (int t = kFirst; t <= kLast + 1; ++t) {
    const bool holed = holes.count(t) > 0;
    if ((holed || t == kLast + 1) && run < t) {
      auto [a, b] = box(run, t);
      part.solids.push_back(box_mesh(a, b));
    }
    if (!holed) continue;
    run = t + 1;
    auto [a, b] = box(t, t + 1);
    const int h = holes[t].front().normal, u = (h + 1) % 3, v = (h + 2) % 3;
    const Vec2 centre{a[u] + Rational(kCell / 2), a[v] + Rational(kCell / 2)};
    const std::vector<Vec2> polygon = peg_polygon(shape.sides, centre, shape.loose);
    Vec3 rest_lo = a, rest_hi = b;
    for (const Face& f : holes[t]) {
      if (f.normal != h) throw std::logic_error("stick_maze: holes on two crossing faces of one cell");
      const Rational w0 = f.sense > 0 ? b[h] - kPegDepth : a[h], w1 = w0 + kPegDepth;
      (f.sense > 0 ? rest_hi : rest_lo)[h] = f.sense > 0 ? w0 : w1;
      for (const auto& sector : annulus_sectors(polygon, centre, Rational(kCell / 2), shape.loose)) part.solids.push_back(prism(sector, h, w0, w1));
    }
    part.solids.push_back(box_mesh(rest_lo, rest_hi));
  }
  for (const Peg& p : pegs)
    if (p.owner == index) {
      const int h = p.normal, u = (h + 1) % 3, v = (h + 2) % 3;
      const Vec2 centre{Rational(p.owner_cell[u] * kCell + kCell / 2), Rational(p.owner_cell[v] * kCell + kCell / 2)};
      const Rational face = Rational((p.owner_cell[h] + (p.sense > 0 ? 1 : 0)) * kCell);
      const int length = shape.loose ? kLooseLength : kPegDepth;
      const Rational w0 = p.sense > 0 ? face : face - length;
      part.solids.push_back(prism(peg_polygon(shape.sides, centre, shape.loose, shape.loose ? kLoosePeg : kPegRadius), h, w0, w0 + length));
    }
  return part;
}

}  // namespace

size_t stick_maze_loose_stick() {
  const std::vector<Stick> sticks = lattice_sticks();
  return static_cast<size_t>(std::find_if(sticks.begin(), sticks.end(), [](const Stick& s) { return s.name == "x_y2_z1"; }) -
                             sticks.begin());
}

Assembly stick_maze(int peg_sides, bool interlocked, PegFit fit) {
  if (peg_sides < 3) throw std::invalid_argument("stick_maze: a peg needs at least 3 sides");
  const std::vector<Stick> sticks = lattice_sticks();
  const std::vector<Contact> contacts = lattice_contacts(sticks);
  const size_t loose = stick_maze_loose_stick();
  std::vector<Peg> pegs = choose_pegs(contacts, sticks.size(), loose);
  if (interlocked) {
    // The loose stick's one peg: up (+z) into the y stick above it at x = 1 (cell (1, 2, 1)).
    const Stick& s = sticks[loose];
    auto above = std::find_if(sticks.begin(), sticks.end(), [](const Stick& t) { return t.axis == 1 && t.a == 2 && t.b == 1; });
    pegs.push_back({loose, static_cast<size_t>(above - sticks.begin()), cell_of(s, 1), 2, 1});
  }
  Assembly a;
  const PegShape shape{peg_sides, fit == PegFit::loose_decimal};
  for (size_t s = 0; s < sticks.size(); ++s) a.parts.push_back(stick_part(sticks[s], pegs, s, shape));
  a.source = "stick_maze(" + std::to_string(peg_sides) + (interlocked ? ", interlocked" : ", separable") + (shape.loose ? ", loose decimal" : "") + ")";
  place_geometry(a);
  return a;
}

}  // namespace apart::datasets
