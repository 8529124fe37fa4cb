// Contact classification between two touching solid sets: the highest-dimensional exact
// intersection of their boundary triangles. Coplanar triangles with opposite normals that share
// area make a face contact; a shared segment an edge contact; a shared point a point contact.
// Called only for solids that do not interpenetrate, so every boundary intersection is a contact.
// The intersections run on the exact kernel itself, not the lazy one: on coplanar triangles the
// lazy kernel's interval result may have another shape than the exact one (a polygon against a
// segment), and CGAL 5.5 then throws boost::bad_get while refining it (found on the log cabin).
#include "geometry/internal/cgal_types.h"
#include "geometry/internal/solid_checks.h"

#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <cmath>

namespace apart {
namespace {

using K = cgal::Kernel::Exact_kernel;
using Point = K::Point_3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, size_t>;

struct Triangles {
  std::vector<K::Triangle_3> triangles;
  std::vector<Box> boxes;
};

Triangles collect(const std::vector<const TriangleMesh*>& solids) {
  Triangles out;
  for (const TriangleMesh* mesh : solids) {
    std::vector<Point> points;
    points.reserve(mesh->vertices.size());
    for (const Vec3& p : mesh->vertices) points.emplace_back(p.x, p.y, p.z);
    for (const auto& t : mesh->triangles) {
      K::Triangle_3 tri(points[t[0]], points[t[1]], points[t[2]]);
      out.boxes.emplace_back(tri.bbox(), out.triangles.size());
      out.triangles.push_back(tri);
    }
  }
  return out;
}

double polygon_area(const std::vector<Point>& polygon) {
  // Half the length of the Newell normal; computed exactly, rounded once.
  K::FT nx = 0, ny = 0, nz = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const auto &p = polygon[i], &q = polygon[(i + 1) % polygon.size()];
    nx += (p.y() - q.y()) * (p.z() + q.z());
    ny += (p.z() - q.z()) * (p.x() + q.x());
    nz += (p.x() - q.x()) * (p.y() + q.y());
  }
  return std::sqrt(CGAL::to_double(nx * nx + ny * ny + nz * nz)) / 2;
}

// Length of the union of segments: segments found by several triangle pairs (an edge contact is
// seen from both triangles beside each edge) are merged exactly on their common line.
double union_length(const std::vector<K::Segment_3>& segments) {
  std::vector<bool> done(segments.size(), false);
  double total = 0;
  for (size_t i = 0; i < segments.size(); ++i) {
    if (done[i]) continue;
    const K::Line_3 line = segments[i].supporting_line();
    const K::Vector_3 u = line.to_vector();
    std::vector<std::pair<K::FT, K::FT>> intervals;  // parameters along u, scaled by |u|^2
    for (size_t j = i; j < segments.size(); ++j) {
      if (done[j] || !line.has_on(segments[j].source()) || !line.has_on(segments[j].target())) continue;
      done[j] = true;
      K::FT s = (segments[j].source() - line.point()) * u, t = (segments[j].target() - line.point()) * u;
      intervals.emplace_back(CGAL::min(s, t), CGAL::max(s, t));
    }
    std::sort(intervals.begin(), intervals.end());
    K::FT covered = 0, start = intervals.front().first, end = intervals.front().second;
    for (const auto& [s, t] : intervals) {
      if (s > end) {
        covered += end - start;
        start = s;
      }
      end = CGAL::max(end, t);
    }
    covered += end - start;
    total += CGAL::to_double(covered) / std::sqrt(CGAL::to_double(u.squared_length()));
  }
  return total;
}

}  // namespace

std::optional<Contact> internal::contact_3(const std::vector<const TriangleMesh*>& a,
                                           const std::vector<const TriangleMesh*>& b) {
  Triangles ta = collect(a), tb = collect(b);
  std::optional<Contact> best;
  double face_area = 0;
  std::vector<K::Segment_3> segments;
  auto record = [&](ContactKind kind, const Point& at) {
    if (!best || static_cast<int>(kind) > static_cast<int>(best->kind)) {
      best = Contact{};
      best->kind = kind;
      best->point = Vec3{at.x(), at.y(), at.z()};
      best->where = approx(best->point);
    }
  };
  auto visit = [&](const Box& ba, const Box& bb) {
    const K::Triangle_3 &s = ta.triangles[ba.info()], &t = tb.triangles[bb.info()];
    auto result = CGAL::intersection(s, t);
    if (!result) return;
    if (const auto* p = boost::get<Point>(&*result)) {
      record(ContactKind::point, *p);
    } else if (const auto* seg = boost::get<K::Segment_3>(&*result)) {
      record(ContactKind::edge, seg->source());
      segments.push_back(*seg);
    } else {
      std::vector<Point> polygon;
      if (const auto* tri = boost::get<K::Triangle_3>(&*result)) polygon = {tri->vertex(0), tri->vertex(1), tri->vertex(2)};
      else polygon = boost::get<std::vector<Point>>(*result);
      record(ContactKind::face, polygon.front());
      face_area += polygon_area(polygon);
    }
  };
  CGAL::box_intersection_d(ta.boxes.begin(), ta.boxes.end(), tb.boxes.begin(), tb.boxes.end(), visit);
  if (best) {
    best->measure = best->kind == ContactKind::face   ? face_area
                    : best->kind == ContactKind::edge ? union_length(segments)
                                                      : 0;
  }
  return best;
}

bool internal::boundaries_meet(const TriangleMesh& a, const TriangleMesh& b) {
  // The lazy kernel's filtered predicate: exact, and decided on intervals where they suffice
  // (only constructions misbehave on it, above; do_intersect constructs nothing).
  using LK = cgal::Kernel;
  auto triangles = [](const TriangleMesh& mesh, std::vector<LK::Triangle_3>& out, std::vector<Box>& boxes) {
    std::vector<LK::Point_3> points;
    points.reserve(mesh.vertices.size());
    for (const Vec3& p : mesh.vertices) points.push_back(cgal::to_point(p));
    for (const auto& t : mesh.triangles) {
      out.emplace_back(points[t[0]], points[t[1]], points[t[2]]);
      boxes.emplace_back(out.back().bbox(), out.size() - 1);
    }
  };
  std::vector<LK::Triangle_3> ta, tb;
  std::vector<Box> ba, bb;
  triangles(a, ta, ba);
  triangles(b, tb, bb);
  struct Met {};  // stops the box sweep at the first meeting pair
  try {
    CGAL::box_intersection_d(ba.begin(), ba.end(), bb.begin(), bb.end(), [&](const Box& x, const Box& y) {
      if (CGAL::do_intersect(ta[x.info()], tb[y.info()])) throw Met{};
    });
  } catch (const Met&) {
    return true;
  }
  return false;
}

}  // namespace apart
