#include "geometry/clearance.h"

#include "core/parallel.h"
#include "geometry/internal/solid_checks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <limits>
#include <optional>

namespace apart {
namespace {

using D3 = std::array<double, 3>;

D3 to_d(const Vec3& v) { return {to_double(v.x), to_double(v.y), to_double(v.z)}; }
D3 sub(const D3& a, const D3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const D3& a, const D3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
D3 cross(const D3& a, const D3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
D3 unit(const D3& a) {
  double n = std::sqrt(dot(a, a));
  return n > 0 ? D3{a[0] / n, a[1] / n, a[2] / n} : D3{0, 0, 0};
}

constexpr double kMaxMitre = 3.0;

// The offset is computed in floating point (it is an approximation by design: the exact checks
// decide on what it gives). Its points land on a decimal grid of 10^-9 units, or finer so that a
// grid step stays below a thousandth of the clearance: the shrunk solids keep one common
// denominator, and the exact tests after (self-intersections here, every pair later) run on
// machine numbers instead of rationals with a power of two and one of ten in every denominator.
unsigned grid_places(const Rational& clearance) {
  unsigned places = 9;
  for (Rational step(1, 1000000000); places < 30 && step * 1000 > clearance; step /= 10) ++places;
  return places;
}

}  // namespace

namespace {

struct Shrunk {
  TriangleMesh mesh;
  size_t limited = 0;                                          // vertices an altitude held back
  double least = std::numeric_limits<double>::infinity();  // the smallest face offset at those
};

Shrunk shrink_counted(const TriangleMesh& mesh, const Rational& clearance) {
  size_t n = mesh.vertices.size();
  std::vector<D3> points(n), normal(n, D3{0, 0, 0});
  for (size_t i = 0; i < n; ++i) points[i] = to_d(mesh.vertices[i]);
  std::vector<std::vector<D3>> face_normals(n);
  std::vector<double> limit(n, std::numeric_limits<double>::infinity());
  for (const auto& t : mesh.triangles) {
    D3 area_normal = cross(sub(points[t[1]], points[t[0]]), sub(points[t[2]], points[t[0]]));
    D3 fn = unit(area_normal);
    double twice_area = std::sqrt(dot(area_normal, area_normal)), longest = 0;
    for (int k = 0; k < 3; ++k) {
      D3 e = sub(points[t[(k + 1) % 3]], points[t[k]]);
      longest = std::max(longest, std::sqrt(dot(e, e)));
    }
    double smallest_altitude = longest > 0 ? twice_area / longest : 0;
    for (int k = 0; k < 3; ++k) limit[t[k]] = std::min(limit[t[k]], smallest_altitude / 3);
    for (int k = 0; k < 3; ++k) {
      D3 e1 = unit(sub(points[t[(k + 1) % 3]], points[t[k]])), e2 = unit(sub(points[t[(k + 2) % 3]], points[t[k]]));
      double angle = std::acos(std::clamp(dot(e1, e2), -1.0, 1.0));
      for (int c = 0; c < 3; ++c) normal[t[k]][c] += angle * fn[c];
      face_normals[t[k]].push_back(fn);
    }
  }
  double c = to_double(clearance);
  const unsigned places = grid_places(clearance);
  Shrunk out{mesh};
  for (size_t i = 0; i < n; ++i) {
    D3 m = unit(normal[i]);
    double least = 1;
    for (const D3& fn : face_normals[i]) least = std::min(least, dot(fn, m));
    double mitre = std::min(kMaxMitre, least > 1 / kMaxMitre ? 1 / least : kMaxMitre);
    double scale = std::min(limit[i], c * mitre);
    if (scale < c * mitre) {
      ++out.limited;
      out.least = std::min(out.least, scale / mitre);
    }
    for (int k = 0; k < 3; ++k) out.mesh.vertices[i][k] = rational_on_decimal_grid(points[i][k] - scale * m[k], places);
  }
  return out;
}

// The smallest side of the solid's bounding box: a clearance of half of it or more would turn
// the whole solid inside out, whatever its triangles.
Rational smallest_side(const TriangleMesh& mesh) {
  Box3 box = bounding_box(mesh);
  Rational side = box.max.x - box.min.x;
  for (int k = 1; k < 3; ++k) side = std::min(side, Rational(box.max[k] - box.min[k]));
  return side;
}

std::string round_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

}  // namespace

TriangleMesh shrink(const TriangleMesh& mesh, const Rational& clearance) { return shrink_counted(mesh, clearance).mesh; }

Polygon2 shrink(const Polygon2& polygon, const Rational& clearance) {
  const auto& v = polygon.vertices;
  size_t n = v.size();
  double c = to_double(clearance);
  Polygon2 out = polygon;
  auto edge_normal = [&](size_t i) {  // outward normal of edge i -> i+1 of a counter-clockwise polygon
    const Vec2 &p = v[i], &q = v[(i + 1) % n];
    D3 d = unit({to_double(q.x - p.x), to_double(q.y - p.y), 0});
    return D3{d[1], -d[0], 0};
  };
  for (size_t i = 0; i < n; ++i) {
    D3 a = edge_normal((i + n - 1) % n), b = edge_normal(i);
    D3 m = unit({a[0] + b[0], a[1] + b[1], 0});
    double least = std::min(dot(a, m), dot(b, m));
    double scale = c * std::min(kMaxMitre, least > 1 / kMaxMitre ? 1 / least : kMaxMitre);
    out.vertices[i].x -= rational_from_double(scale * m[0]);
    out.vertices[i].y -= rational_from_double(scale * m[1]);
  }
  return out;
}

ClearanceReport apply_clearance(Assembly& assembly, const Rational& clearance) {
  ClearanceReport report;
  if (clearance == 0) return report;
  // A clearance no solid can take is a mistake (units, a stray digit), not something to cut
  // down quietly: refused, with the size it was meant for.
  std::optional<Rational> thickest;
  auto consider = [&](const Rational& side) {
    if (!thickest || side > *thickest) thickest = side;
  };
  for (const Part& part : assembly.parts) {
    for (const TriangleMesh& mesh : part.placed_solids)
      if (!mesh.triangles.empty()) consider(smallest_side(mesh));
    for (const Polygon2& polygon : part.placed_polygons)
      if (!polygon.vertices.empty()) {
        auto [x0, x1] = std::minmax_element(polygon.vertices.begin(), polygon.vertices.end(), [](auto& a, auto& b) { return a.x < b.x; });
        auto [y0, y1] = std::minmax_element(polygon.vertices.begin(), polygon.vertices.end(), [](auto& a, auto& b) { return a.y < b.y; });
        consider(std::min(Rational(x1->x - x0->x), Rational(y1->y - y0->y)));
      }
  }
  if (thickest && 2 * clearance >= *thickest)
    throw std::invalid_argument("clearance " + format_rational(clearance) + " is more than every solid can take: the thickest solid's"
                                " smallest bounding-box side is " + format_rational(*thickest) + ", so every solid would vanish"
                                " (clearance is meant for the chordal error of tessellated curved faces, a small fraction of a part)");
  // Each solid shrinks on its own (in parallel: the starter motor's casing takes five tries
  // while the other solids take one); the report is gathered in part and solid order after.
  struct Outcome {
    Rational clearance;
    Shrunk applied;
  };
  std::vector<std::pair<size_t, size_t>> solids;  // (part, solid)
  for (size_t p = 0; p < assembly.parts.size(); ++p)
    for (size_t s = 0; s < assembly.parts[p].placed_solids.size(); ++s) solids.emplace_back(p, s);
  std::vector<Outcome> outcomes(solids.size());
  parallel_for(solids.size(), [&](size_t k) {
    TriangleMesh& mesh = assembly.parts[solids[k].first].placed_solids[solids[k].second];
    // A solid that already self-intersects (a defect reported elsewhere) may not get worse;
    // its own count is only needed when the shrunk one is not clean.
    std::optional<size_t> allowed;
    Rational c = clearance;
    Shrunk applied;
    for (int attempt = 0; attempt <= 8; ++attempt, c /= 2) {
      Shrunk shrunk = shrink_counted(mesh, c);
      size_t pairs = internal::self_intersections(shrunk.mesh).pairs;
      if (pairs > 0 && !allowed) allowed = internal::self_intersections(mesh).pairs;
      if (pairs == 0 || pairs <= *allowed) {
        applied = std::move(shrunk);
        mesh = std::move(applied.mesh);  // only its counts are kept
        break;
      }
      if (attempt == 8) c = 0;
    }
    outcomes[k] = {c, std::move(applied)};
  });
  bool held_back = false;
  for (size_t k = 0, p = 0; p < assembly.parts.size(); ++p) {
    Part& part = assembly.parts[p];
    // Vertices held back, summed over the part's solids: one line per part (the bowden module's
    // 20 parts printed 40 lines).
    size_t limited = 0, vertices = 0, solids_limited = 0;
    double least = 0;
    for (size_t s = 0; s < part.placed_solids.size(); ++s, ++k) {
      const Outcome& o = outcomes[k];
      const std::string solid = "part '" + part.name + "' solid " + std::to_string(s);
      if (o.clearance != clearance)
        report.reduced.push_back(solid + ": clearance " + format_rational(o.clearance) + " (a thinner wall would self-intersect)");
      else if (o.applied.limited > 0) {
        least = solids_limited++ == 0 ? o.applied.least : std::min(least, o.applied.least);
        limited += o.applied.limited, vertices += part.placed_solids[s].vertices.size();
      }
    }
    if (limited > 0) {
      report.reduced.push_back("part '" + part.name + "': " + std::to_string(limited) + " of " + std::to_string(vertices) +
                               " vertices" + (solids_limited > 1 ? " in " + std::to_string(solids_limited) + " solids" : "") +
                               " moved less than the clearance, the least by " + round_text(least));
      held_back = true;
    }
    for (auto& polygon : part.placed_polygons) polygon = shrink(polygon, clearance);
  }
  if (held_back)
    report.reduced.push_back("(a vertex moves at most a third of its triangles' smallest altitude, so that no triangle folds)");
  assembly.clearance = clearance;
  return report;
}

}  // namespace apart
