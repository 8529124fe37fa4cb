#include "geometry/convolution.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

namespace apart {
namespace {

using D3 = std::array<double, 3>;

double dot_d(const D3& a, const D3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
constexpr double kUnsure = std::numeric_limits<double>::quiet_NaN();

// Whether direction s (in the arc's plane) lies on the arc from a to b (shorter than a half
// circle; p = a x b, zero for an arc that is a point).
bool on_arc(const Vec3& s, const Vec3& a, const Vec3& b, const Vec3& p) {
  if (is_zero(p)) return is_zero(cross(s, a)) && dot(s, a) > 0;
  return dot(s, p) == 0 && dot(cross(a, s), p) >= 0 && dot(cross(s, b), p) >= 0;
}

// Whether the arcs a-b and c-d of the sphere of directions share a direction, exactly.
bool arcs_meet(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 p = cross(a, b), q = cross(c, d);
  if (is_zero(p)) return on_arc(a, c, d, q);
  if (is_zero(q)) return on_arc(c, a, b, p);
  const Vec3 r = cross(p, q);
  if (is_zero(r)) return on_arc(a, c, d, q) || on_arc(b, c, d, q) || on_arc(c, a, b, p) || on_arc(d, a, b, p);
  const Vec3 minus_r = Vec3{} - r;
  return (on_arc(r, a, b, p) && on_arc(r, c, d, q)) || (on_arc(minus_r, a, b, p) && on_arc(minus_r, c, d, q));
}

D3 cross_d(const D3& a, const D3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double norm_d(const D3& a) { return std::sqrt(dot_d(a, a)); }

// arcs_meet on unit doubles where every sign it reads is far from zero (normals rounded by about
// 1e-16, arcs not near points, circles not near one circle, so each product is off by far less
// than the margins); nullopt where one is near zero: the exact test decides.
std::optional<bool> arcs_meet_in_doubles(const D3& a, const D3& b, const D3& c, const D3& d) {
  const D3 p = cross_d(a, b), q = cross_d(c, d);
  const double np = norm_d(p), nq = norm_d(q);
  if (np < 1e-5 || nq < 1e-5) return std::nullopt;
  const D3 r = cross_d(p, q);
  const double nr = norm_d(r);
  if (nr < 1e-5 * np * nq) return std::nullopt;
  // 1: s inside the arc x-y about pp; 0: outside; -1: too near an end to tell.
  auto side = [](const D3& s, const D3& x, const D3& y, const D3& pp) {
    const double tolerance = 1e-4 * norm_d(s) * norm_d(pp);
    const double v1 = dot_d(cross_d(x, s), pp), v2 = dot_d(cross_d(s, y), pp);
    if (v1 < -tolerance || v2 < -tolerance) return 0;
    if (v1 > tolerance && v2 > tolerance) return 1;
    return -1;
  };
  bool unsure = false;
  for (const D3& s : {r, D3{-r[0], -r[1], -r[2]}}) {
    const int first = side(s, a, b, p), second = side(s, c, d, q);
    if (first == 1 && second == 1) return true;
    if ((first == -1 && second != 0) || (second == -1 && first != 0)) unsure = true;
  }
  if (unsure) return std::nullopt;
  return false;
}

// n.e >= 0 for every edge e leaving vertex v of `part`: -n is in the part's normal cone at v.
bool supports_vertex(const PartBoundary& part, uint32_t v, const Vec3& n, const D3& unit_n) {
  const auto& units = part.unit_edges[v];
  bool sure = true;
  for (const D3& e : units) {
    const double value = dot_d(unit_n, e);
    if (value < -1e-9) return false;  // negative beyond any rounding of unit vectors
    if (!(value > 1e-9)) sure = false;  // small, or an edge too short for doubles (NaN)
  }
  if (sure) return true;
  for (uint32_t u : part.neighbours[v])
    if (dot(n, part.vertices[u] - part.vertices[v]) < 0) return false;
  return true;
}

// A patch with outward normal n through the point p - q (the obstacle's point minus the moving
// one's) faces the origin: n.(q - p) > 0, the origin strictly on its outer side. In doubles where
// the value is far beyond their rounding (about 1e-15 of the points' size), else exactly.
bool faces_the_origin(const Vec3& n, const D3& unit_n, const Vec3& q, const D3& qd, const Vec3& p, const D3& pd) {
  const D3 offset{qd[0] - pd[0], qd[1] - pd[1], qd[2] - pd[2]};
  const double value = dot_d(unit_n, offset);
  const double size = std::abs(qd[0]) + std::abs(qd[1]) + std::abs(qd[2]) + std::abs(pd[0]) + std::abs(pd[1]) + std::abs(pd[2]);
  if (value > 1e-12 * size) return true;
  if (value < -1e-12 * size) return false;
  return sgn(dot(n, q - p)) > 0;
}

}  // namespace

PartBoundary part_boundary(const Part& part) {
  PartBoundary out;
  for (const TriangleMesh& mesh : part.placed_solids) {
    const auto offset = static_cast<uint32_t>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
    out.neighbours.resize(out.vertices.size());
    // Each undirected edge: the face holding it from its lower vertex to its higher, and the other.
    std::map<std::pair<uint32_t, uint32_t>, std::array<int64_t, 2>> edges;
    for (const auto& t : mesh.triangles) {
      const auto face = static_cast<int64_t>(out.faces.size());
      const std::array<uint32_t, 3> f{t[0] + offset, t[1] + offset, t[2] + offset};
      out.faces.push_back(f);
      // Primitive integer normals: every test reads only their directions, and integers are
      // cheaper than the fractions of a clearance's grid.
      out.face_normals.push_back(primitive(cross(out.vertices[f[1]] - out.vertices[f[0]], out.vertices[f[2]] - out.vertices[f[0]])));
      out.unit_face_normals.push_back(unit_doubles(out.face_normals.back()));
      for (int k = 0; k < 3; ++k) {
        const uint32_t from = f[static_cast<size_t>(k)], to = f[static_cast<size_t>((k + 1) % 3)];
        auto& slot = edges.try_emplace({std::min(from, to), std::max(from, to)}, std::array<int64_t, 2>{-1, -1}).first->second;
        slot[from < to ? 0 : 1] = face;
      }
    }
    for (const auto& [key, faces] : edges) {
      const auto [low, high] = key;
      out.neighbours[low].push_back(high), out.neighbours[high].push_back(low);
      if (faces[0] < 0 || faces[1] < 0) continue;  // not a closed solid: no edge to support
      // Convex: the second face's far corner below the first face's plane. A flat edge (the
      // two faces in one plane, as every planar CAD face triangulated has them) adds no patch:
      // a point of M from it slides, along the other edge, to one from a face and a vertex or
      // from a convex edge of that plane (a reflex one supports nothing, so never one), so the
      // other patches cover M's boundary without it.
      const auto& second = out.faces[static_cast<size_t>(faces[1])];
      uint32_t far = second[0];
      for (uint32_t v : second)
        if (v != low && v != high) far = v;
      const Vec3& first_normal = out.face_normals[static_cast<size_t>(faces[0])];
      if (dot(first_normal, out.vertices[far] - out.vertices[low]) >= 0) continue;  // reflex or flat
      out.convex_edges.push_back({low, high, first_normal, out.face_normals[static_cast<size_t>(faces[1])]});
    }
  }
  for (const Vec3& v : out.vertices) out.points.push_back({v.x.get_d(), v.y.get_d(), v.z.get_d()});
  out.unit_edges.resize(out.vertices.size());
  for (size_t v = 0; v < out.vertices.size(); ++v) {
    const D3 at{out.vertices[v].x.get_d(), out.vertices[v].y.get_d(), out.vertices[v].z.get_d()};
    const double size = std::abs(at[0]) + std::abs(at[1]) + std::abs(at[2]) + 1;
    for (uint32_t u : out.neighbours[v]) {
      const D3 e{out.vertices[u].x.get_d() - at[0], out.vertices[u].y.get_d() - at[1], out.vertices[u].z.get_d() - at[2]};
      const double length = std::sqrt(dot_d(e, e));
      // Doubles round each coordinate by about 1e-16 of its size: an edge a million times
      // shorter than that has no trustworthy direction in them.
      out.unit_edges[v].push_back(length > 1e-6 * size ? D3{e[0] / length, e[1] / length, e[2] / length} : D3{kUnsure, kUnsure, kUnsure});
    }
  }
  for (const PartBoundary::Edge& e : out.convex_edges) {
    const D3 a = unit_doubles(e.left), b = unit_doubles(e.right);
    out.edge_left_unit.push_back(a), out.edge_right_unit.push_back(b);
    D3 c{a[0] + b[0], a[1] + b[1], a[2] + b[2]};
    const double n = std::sqrt(dot_d(c, c));
    if (n > 1e-12)
      for (double& x : c) x /= n;
    out.edge_cap_centre.push_back(c);
    out.edge_cap_radius.push_back(std::acos(std::clamp(dot_d(a, c), -1.0, 1.0)));
    out.edge_cap_cos.push_back(std::cos(out.edge_cap_radius.back())), out.edge_cap_sin.push_back(std::sin(out.edge_cap_radius.back()));
  }
  return out;
}

std::vector<ConvolutionPatch> convolution_patches(const PartBoundary& obstacle, const PartBoundary& moving) {
  std::vector<ConvolutionPatch> out;
  // Face of the obstacle, vertex of the moving part: -n_f in the moving part's normal cone.
  for (size_t f = 0; f < obstacle.faces.size(); ++f)
    for (uint32_t v = 0; v < moving.vertices.size(); ++v)
      if (supports_vertex(moving, v, obstacle.face_normals[f], obstacle.unit_face_normals[f]) &&
          faces_the_origin(obstacle.face_normals[f], obstacle.unit_face_normals[f], moving.vertices[v], moving.points[v],
                           obstacle.vertices[obstacle.faces[f][0]], obstacle.points[obstacle.faces[f][0]])) {
        ConvolutionPatch p;
        p.obstacle = obstacle.faces[f], p.obstacle_count = 3, p.moving = {v, 0, 0}, p.moving_count = 1;
        out.push_back(p);
      }
  // Vertex of the obstacle, face of the moving part: n_g.e >= 0 for the obstacle's edges at v.
  for (size_t g = 0; g < moving.faces.size(); ++g)
    for (uint32_t v = 0; v < obstacle.vertices.size(); ++v)
      if (supports_vertex(obstacle, v, moving.face_normals[g], moving.unit_face_normals[g]) &&
          faces_the_origin(moving.face_normals[g], moving.unit_face_normals[g], obstacle.vertices[v], obstacle.points[v],
                           moving.vertices[moving.faces[g][0]], moving.points[moving.faces[g][0]])) {
        ConvolutionPatch p;
        p.obstacle = {v, 0, 0}, p.obstacle_count = 1, p.moving = moving.faces[g], p.moving_count = 3;
        out.push_back(p);
      }
  // Two convex edges whose normal arcs meet, the moving one's negated: a cap test in doubles
  // first (apart by more than any rounding), then exactly.
  for (size_t a = 0; a < obstacle.convex_edges.size(); ++a)
    for (size_t b = 0; b < moving.convex_edges.size(); ++b) {
      // Apart: the angle between the caps' centres beyond the sum of their radii (compared as
      // cosines, the sum below a half turn), by a margin no rounding reaches.
      const double ra = obstacle.edge_cap_radius[a], rb = moving.edge_cap_radius[b];
      if (ra + rb < 3.1) {
        const double cos_sum = obstacle.edge_cap_cos[a] * moving.edge_cap_cos[b] - obstacle.edge_cap_sin[a] * moving.edge_cap_sin[b];
        if (-dot_d(obstacle.edge_cap_centre[a], moving.edge_cap_centre[b]) < cos_sum - 1e-6) continue;
      }
      const PartBoundary::Edge &e = obstacle.convex_edges[a], &g = moving.convex_edges[b];
      const D3 &gl = moving.edge_left_unit[b], &gr = moving.edge_right_unit[b];
      const std::optional<bool> quick =
          arcs_meet_in_doubles(obstacle.edge_left_unit[a], obstacle.edge_right_unit[a], D3{-gl[0], -gl[1], -gl[2]}, D3{-gr[0], -gr[1], -gr[2]});
      if (quick ? !*quick : !arcs_meet(e.left, e.right, Vec3{} - g.left, Vec3{} - g.right)) continue;
      // The patch's outward normal: along the edges' cross product, the sense on the obstacle's
      // normal arc (within its half-width, below a quarter turn, of the arc's middle; exactly
      // where doubles cannot tell).
      Vec3 normal = cross(obstacle.vertices[e.to] - obstacle.vertices[e.from], moving.vertices[g.to] - moving.vertices[g.from]);
      if (is_zero(normal)) continue;  // parallel edges: the patch is a segment, no interior
      const double towards = dot_d(unit_doubles(normal), obstacle.edge_cap_centre[a]);
      const bool along = std::abs(towards) > 1e-6 ? towards > 0 : on_arc(normal, e.left, e.right, cross(e.left, e.right));
      if (!along) normal = Vec3{} - normal;
      if (!faces_the_origin(normal, unit_doubles(normal), moving.vertices[g.from], moving.points[g.from], obstacle.vertices[e.from], obstacle.points[e.from]))
        continue;
      ConvolutionPatch p;
      p.obstacle = {e.from, e.to, 0}, p.obstacle_count = 2, p.moving = {g.from, g.to, 0}, p.moving_count = 2;
      out.push_back(p);
    }
  return out;
}

}  // namespace apart
