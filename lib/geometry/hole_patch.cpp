// CGAL's hole filling, in a translation unit of its own (geometry/internal/solid_checks.h).
#include "geometry/internal/solid_checks.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include <iterator>

namespace apart::internal {

std::vector<std::array<uint32_t, 3>> hole_patch(const std::vector<Vec3>& loop, const std::vector<Vec3>& third_corners) {
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  auto point = [](const Vec3& v) { return Point(to_double(v.x), to_double(v.y), to_double(v.z)); };
  std::vector<Point> points, thirds;
  for (const Vec3& v : loop) points.push_back(point(v));
  for (const Vec3& v : third_corners) thirds.push_back(point(v));
  std::vector<CGAL::Triple<int, int, int>> patch;
  CGAL::Polygon_mesh_processing::triangulate_hole_polyline(points, thirds, std::back_inserter(patch));
  std::vector<std::array<uint32_t, 3>> out;
  for (const auto& t : patch)
    out.push_back({static_cast<uint32_t>(t.first), static_cast<uint32_t>(t.second), static_cast<uint32_t>(t.third)});
  return out;
}

}  // namespace apart::internal
