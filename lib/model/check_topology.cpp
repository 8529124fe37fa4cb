#include "model/check_topology.h"

#include "core/error.h"
#include "core/parallel.h"
#include "core/union_find.h"
#include "model/integer_coordinates.h"
#include "model/polygon_triangulation.h"

#include <algorithm>
#include <optional>
#include <tuple>
#include <numeric>

namespace apart {
namespace {

std::string edge_text(const TriangleMesh& m, uint32_t a, uint32_t b) {
  return "edge " + approx(m.vertices[a]) + "-" + approx(m.vertices[b]);
}

void add(Findings& out, Defect d, size_t count, const std::string& what, const std::string& where) {
  if (count == 0) return;
  out.push_back({d, "", 0, where, std::to_string(count) + " " + what});
}

int orient2(const Vec2& a, const Vec2& b, const Vec2& c) { return sgn(cross(b - a, c - a)); }

}  // namespace

Findings check_mesh_topology(const TriangleMesh& mesh) {
  Findings out;
  size_t degenerate = 0;
  std::string first_degenerate;
  // Collinear corners, decided on integer coordinates where they fit (a similarity: the same answer).
  const std::optional<IntegerCoordinates> integers = integer_coordinates(mesh.vertices, 62);
  auto collinear = [&](const std::array<uint32_t, 3>& t) {
    if (!integers)
      return is_zero(cross(mesh.vertices[t[1]] - mesh.vertices[t[0]], mesh.vertices[t[2]] - mesh.vertices[t[0]]));
    const auto &a = integers->points[t[0]], &b = integers->points[t[1]], &c = integers->points[t[2]];
    __int128 u[3], v[3];
    for (int k = 0; k < 3; ++k) u[k] = static_cast<__int128>(b[k]) - a[k], v[k] = static_cast<__int128>(c[k]) - a[k];
    return u[1] * v[2] == u[2] * v[1] && u[2] * v[0] == u[0] * v[2] && u[0] * v[1] == u[1] * v[0];
  };
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    bool bad = t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || collinear(t);
    if (bad && degenerate++ == 0) first_degenerate = "face " + std::to_string(f) + " " + approx(mesh.vertices[t[0]]);
  }
  add(out, Defect::degenerate_face, degenerate, "degenerate faces", first_degenerate);

  // Each undirected edge with the faces using it and the direction they traverse it.
  // One record per face side, sorted so that the sides of an edge are neighbours.
  struct Side {
    uint32_t low, high;
    size_t face;
    bool forward;  // traversed from the smaller to the larger vertex index
    bool operator<(const Side& o) const { return std::tie(low, high, face) < std::tie(o.low, o.high, o.face); }
  };
  std::vector<Side> sides;
  sides.reserve(3 * mesh.triangles.size());
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      uint32_t a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
      if (a == b) continue;
      sides.push_back({std::min(a, b), std::max(a, b), f, a < b});
    }
  std::sort(sides.begin(), sides.end());
  size_t open = 0, nonmanifold = 0, flipped = 0;
  std::string first_open, first_nonmanifold, first_flipped;
  UnionFind corners(3 * mesh.triangles.size());
  auto corner_of = [&](size_t face, uint32_t v) {
    for (size_t k = 0; k < 3; ++k)
      if (mesh.triangles[face][k] == v) return 3 * face + k;
    return 3 * face;
  };
  for (size_t begin = 0, end = 0; begin < sides.size(); begin = end) {
    const Side& edge = sides[begin];
    while (end < sides.size() && sides[end].low == edge.low && sides[end].high == edge.high) ++end;
    const size_t uses = end - begin;
    if (uses == 1 && open++ == 0) first_open = edge_text(mesh, edge.low, edge.high);
    if (uses > 2 && nonmanifold++ == 0) first_nonmanifold = edge_text(mesh, edge.low, edge.high);
    if (uses == 2) {
      const Side& other = sides[begin + 1];
      if (edge.forward == other.forward && flipped++ == 0) first_flipped = edge_text(mesh, edge.low, edge.high);
      for (uint32_t v : {edge.low, edge.high}) corners.join(corner_of(edge.face, v), corner_of(other.face, v));
    }
  }
  add(out, Defect::open_boundary, open, "boundary edges", first_open);
  add(out, Defect::nonmanifold_edge, nonmanifold, "non-manifold edges", first_nonmanifold);
  add(out, Defect::inconsistent_orientation, flipped, "edges traversed the same way by both faces", first_flipped);

  // A manifold vertex has its faces in one fan: the corners joined across shared edges are one set.
  if (nonmanifold == 0) {
    std::vector<std::vector<size_t>> roots(mesh.vertices.size());
    for (size_t c = 0; c < corners.parent.size(); ++c) {
      uint32_t v = mesh.triangles[c / 3][c % 3];
      size_t r = corners.find(c);
      if (std::find(roots[v].begin(), roots[v].end(), r) == roots[v].end()) roots[v].push_back(r);
    }
    size_t pinched = 0;
    std::string first_pinched;
    for (size_t v = 0; v < roots.size(); ++v)
      if (roots[v].size() > 1 && pinched++ == 0) first_pinched = "vertex " + approx(mesh.vertices[v]);
    add(out, Defect::nonmanifold_vertex, pinched, "vertices where separate fans of faces meet", first_pinched);
  }

  if (open == 0 && nonmanifold == 0 && flipped == 0 && degenerate == 0) {
    int volume_sign = sgn(six_signed_volume(mesh));
    if (volume_sign < 0) out.push_back({Defect::inward_orientation, "", 0, "", "negative volume: every face is flipped"});
    if (volume_sign == 0) out.push_back({Defect::degenerate_face, "", 0, "", "zero volume"});
  }
  return out;
}

bool is_convex(const TriangleMesh& mesh) {
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    Vec3 normal = cross(mesh.vertices[t[1]] - a, mesh.vertices[t[2]] - a);
    for (const Vec3& p : mesh.vertices)
      if (dot(normal, p - a) > 0) return false;
  }
  return true;
}

Findings check_polygon(const Polygon2& polygon) {
  Findings out;
  const auto& v = polygon.vertices;
  size_t n = v.size();
  for (size_t i = 0; i < n; ++i)
    if (v[i] == v[(i + 1) % n] || (orient2(v[i], v[(i + 1) % n], v[(i + 2) % n]) == 0 &&
                                      dot(v[(i + 1) % n] - v[i], v[(i + 2) % n] - v[(i + 1) % n]) <= 0)) {
      out.push_back({Defect::degenerate_face, "", 0, "vertex " + approx(v[(i + 1) % n]), "repeated vertex or spike"});
      return out;
    }
  // O(n log n) sweep; the edges that meet are looked for only to name them.
  if (!is_simple_ring(v)) {
    const auto edges = meeting_edges(v);
    out.push_back({Defect::not_simple_polygon, "", 0,
                   edges ? "edges from " + approx(v[edges->first]) + " and " + approx(v[edges->second]) : "", ""});
    return out;
  }
  int s = sgn(twice_signed_area(polygon));
  if (s < 0) out.push_back({Defect::clockwise_polygon, "", 0, "", "list the vertices counter-clockwise"});
  if (s == 0) out.push_back({Defect::degenerate_face, "", 0, "", "zero area"});
  return out;
}

Findings check_topology(const Assembly& assembly) {
  // Parts on every core, each into its own slot, gathered in part order: the same findings on
  // any number of threads (10^5 cubes: 7 s on one).
  std::vector<Findings> per_part(assembly.parts.size());
  parallel_for(assembly.parts.size(), [&](size_t i) {
    const Part& part = assembly.parts[i];
    Findings& all = per_part[i];
    auto tag = [&](Findings found, size_t solid) {
      for (Finding& f : found) {
        f.part = part.name;
        f.solid = static_cast<int>(solid);
        all.push_back(f);
      }
    };
    for (size_t s = 0; s < part.placed_solids.size(); ++s) {
      Findings found = check_mesh_topology(part.placed_solids[s]);
      if (found.empty() && part.convex_pieces && !is_convex(part.placed_solids[s]))
        found.push_back({Defect::not_convex, "", 0, "", "a vertex lies outside a face plane"});
      tag(found, s);
    }
    for (size_t s = 0; s < part.placed_polygons.size(); ++s) {
      Findings found = check_polygon(part.placed_polygons[s]);
      if (found.empty() && part.convex_pieces)
        if (long corner = reflex_corner(part.placed_polygons[s]); corner >= 0)
          found.push_back({Defect::not_convex, "", 0,
                           "vertex " + approx(part.placed_polygons[s].vertices[static_cast<size_t>(corner)]), "reflex corner"});
      tag(found, s);
    }
  });
  Findings all;
  for (Findings& found : per_part) all.insert(all.end(), std::make_move_iterator(found.begin()), std::make_move_iterator(found.end()));
  return all;
}

void require_sound_solids(const Assembly& assembly, const std::string& source) {
  Findings defects = check_topology(assembly);
  if (defects.empty()) return;
  std::string list;
  for (const Finding& f : defects) list += "\n  " + f.describe();
  throw_input_error(source, 0,
                    std::to_string(defects.size()) + " defective solids, blocking needs sound ones (see apart inspect; "
                    "`repair`, `exclude`):" + list);
}

}  // namespace apart
