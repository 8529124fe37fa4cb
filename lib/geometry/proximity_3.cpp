// parts_within (geometry/proximity.h): boxes widened by the gap (rounded outwards) choose the
// triangle pairs; CGAL's exact squared distance of two triangles decides each.
#include "geometry/proximity.h"

#include "core/parallel.h"
#include "geometry/box_pairs.h"
#include "geometry/internal/cgal_types.h"

#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>
#include <CGAL/squared_distance_3.h>

#include <cmath>
#include <limits>

namespace apart {
namespace {

using K = cgal::Kernel;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, size_t>;

struct PartTriangles {
  std::vector<K::Triangle_3> triangles;
  std::vector<Box> boxes;  // each triangle's, widened by the gap
  CGAL::Bbox_3 all;        // the part's, widened
};

PartTriangles collect(const Part& part, double widen) {
  PartTriangles out;
  for (const TriangleMesh& mesh : part.placed_solids) {
    std::vector<K::Point_3> points;
    points.reserve(mesh.vertices.size());
    for (const Vec3& p : mesh.vertices) points.push_back(cgal::to_point(p));
    for (const auto& t : mesh.triangles) {
      out.triangles.emplace_back(points[t[0]], points[t[1]], points[t[2]]);
      const CGAL::Bbox_3 b = out.triangles.back().bbox();  // the interval bounds hold the exact triangle
      const CGAL::Bbox_3 wide(b.xmin() - widen, b.ymin() - widen, b.zmin() - widen, b.xmax() + widen, b.ymax() + widen,
                              b.zmax() + widen);
      out.boxes.emplace_back(wide, out.triangles.size() - 1);
      out.all += wide;
    }
  }
  return out;
}

bool within(const PartTriangles& a, const PartTriangles& b, const K::FT& gap_squared) {
  // Within no gap: whether two triangles meet (an exact filtered predicate), no distance built.
  const bool touch = CGAL::is_zero(gap_squared);
  if (!CGAL::do_overlap(a.all, b.all)) return false;
  std::vector<Box> ba = a.boxes, bb = b.boxes;  // the sweep sorts them; the parts' are shared between threads
  struct Met {};  // stops the sweep at the first pair within the gap
  try {
    CGAL::box_intersection_d(ba.begin(), ba.end(), bb.begin(), bb.end(), [&](const Box& x, const Box& y) {
      const K::Triangle_3 &s = a.triangles[x.info()], &t = b.triangles[y.info()];
      const bool exact_meet = touch && !s.is_degenerate() && !t.is_degenerate();  // do_intersect needs proper triangles
      if (exact_meet ? CGAL::do_intersect(s, t) : CGAL::squared_distance(s, t) <= gap_squared) throw Met{};
    });
  } catch (const Met&) {
    return true;
  }
  return false;
}

// Each box widened by half the gap (rounded up, plus a margin for the boxes' own rounding):
// two widened boxes meet wherever the triangles may be within the gap.
double widening(const Rational& gap) {
  return std::nextafter(to_double(gap) / 2, std::numeric_limits<double>::infinity()) * (1 + 1e-12) + 1e-300;
}

}  // namespace

bool parts_within(const Assembly& assembly, size_t first, size_t second, const Rational& gap) {
  const double widen = widening(gap);
  return within(collect(assembly.parts.at(first), widen), collect(assembly.parts.at(second), widen), cgal::to_ft(gap) * cgal::to_ft(gap));
}

std::vector<std::pair<size_t, size_t>> parts_within(const Assembly& assembly, const Rational& gap) {
  const double widen = widening(gap);
  std::vector<PartTriangles> parts(assembly.parts.size());
  parallel_for(parts.size(), [&](size_t i) { parts[i] = collect(assembly.parts[i], widen); });
  // The candidates from the broad phase (geometry/box_pairs.h) on the exact boxes widened by half
  // the gap each: parts within the gap have boxes within it. Not every pair: a grid of 10^4
  // parts has 5 * 10^7.
  std::vector<std::optional<Box3>> boxes(assembly.parts.size());
  const Rational half = gap / 2;
  for (size_t i = 0; i < boxes.size(); ++i)
    if ((boxes[i] = placed_box(assembly.parts[i])))
      for (int c = 0; c < 3; ++c) boxes[i]->min[c] -= half, boxes[i]->max[c] += half;
  const std::vector<std::pair<size_t, size_t>> pairs = meeting_box_pairs(boxes);
  const K::FT gap_squared = cgal::to_ft(gap) * cgal::to_ft(gap);
  std::vector<char> near(pairs.size(), 0);
  parallel_for(pairs.size(), [&](size_t k) { near[k] = within(parts[pairs[k].first], parts[pairs[k].second], gap_squared); });
  std::vector<std::pair<size_t, size_t>> out;
  for (size_t k = 0; k < pairs.size(); ++k)
    if (near[k]) out.push_back(pairs[k]);
  return out;
}

}  // namespace apart
