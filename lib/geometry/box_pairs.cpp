#include "geometry/box_pairs.h"

#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace apart {

std::vector<std::pair<size_t, size_t>> meeting_box_pairs(const std::vector<std::optional<Box3>>& boxes) {
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, size_t, CGAL::Box_intersection_d::ID_EXPLICIT>;
  std::vector<Box> wide;
  wide.reserve(boxes.size());
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < boxes.size(); ++i) {
    if (!boxes[i]) continue;
    double lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {  // to_double rounds to nearest: one step outward is enough
      lo[k] = std::nextafter(to_double(boxes[i]->min[k]), -inf);
      hi[k] = std::nextafter(to_double(boxes[i]->max[k]), inf);
    }
    wide.emplace_back(lo, hi, i);
  }
  std::vector<std::pair<size_t, size_t>> out;
  CGAL::box_self_intersection_d(wide.begin(), wide.end(), [&](const Box& a, const Box& b) {
    out.emplace_back(std::min(a.info(), b.info()), std::max(a.info(), b.info()));
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace apart
