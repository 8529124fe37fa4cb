#include "geometry/clearance.h"

#include "geometry/internal/solid_checks.h"

#include <algorithm>
#include <array>
#include <cmath>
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

}  // namespace

TriangleMesh shrink(const TriangleMesh& mesh, const Rational& clearance) {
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
  TriangleMesh out = mesh;
  for (size_t i = 0; i < n; ++i) {
    D3 m = unit(normal[i]);
    double least = 1;
    for (const D3& fn : face_normals[i]) least = std::min(least, dot(fn, m));
    double scale = std::min(limit[i], c * std::min(kMaxMitre, least > 1 / kMaxMitre ? 1 / least : kMaxMitre));
    for (int k = 0; k < 3; ++k) out.vertices[i][k] -= rational_from_double(scale * m[k]);
  }
  return out;
}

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
  for (Part& part : assembly.parts) {
    for (size_t s = 0; s < part.placed_solids.size(); ++s) {
      TriangleMesh& mesh = part.placed_solids[s];
      // A solid that already self-intersects (a defect reported elsewhere) may not get worse;
      // its own count is only needed when the shrunk one is not clean.
      std::optional<size_t> allowed;
      Rational c = clearance;
      for (int attempt = 0; attempt <= 8; ++attempt, c /= 2) {
        TriangleMesh shrunk = shrink(mesh, c);
        size_t pairs = internal::self_intersections(shrunk).pairs;
        if (pairs > 0 && !allowed) allowed = internal::self_intersections(mesh).pairs;
        if (pairs == 0 || pairs <= *allowed) {
          mesh = std::move(shrunk);
          break;
        }
        if (attempt == 8) c = 0;
      }
      if (c != clearance)
        report.reduced.push_back("part '" + part.name + "' solid " + std::to_string(s) + ": clearance " + format_rational(c) +
                                 " (a thinner wall would self-intersect)");
    }
    for (auto& polygon : part.placed_polygons) polygon = shrink(polygon, clearance);
  }
  assembly.clearance = format_rational(clearance);
  return report;
}

}  // namespace apart
