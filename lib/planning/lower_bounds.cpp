#include "planning/lower_bounds.h"

#include <bit>
#include <cmath>
#include <limits>
#include <set>

namespace apart {
namespace {

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

double spanning_tree(const std::vector<std::array<double, 3>>& points) {
  const size_t n = points.size();
  if (n < 2) return 0;
  std::vector<double> reach(n, std::numeric_limits<double>::infinity());
  std::vector<bool> in(n, false);
  reach[0] = 0;
  double total = 0;
  for (size_t k = 0; k < n; ++k) {
    size_t pick = n;
    for (size_t i = 0; i < n; ++i)
      if (!in[i] && (pick == n || reach[i] < reach[pick])) pick = i;
    in[pick] = true;
    total += reach[pick];
    for (size_t i = 0; i < n; ++i)
      if (!in[i]) reach[i] = std::min(reach[i], distance(points[pick], points[i]));
  }
  return total;
}

}  // namespace

double remaining_lower_bound(const Problem& problem, const Mask& remaining, const std::optional<StepChoice>& last,
                             const BoundOptions& options) {
  const Mask left = remaining & problem.targets();
  // One subassembly step can take several targets at once, with the start tool, to a mean point:
  // none of the bounds below holds then.
  if (!left || problem.subassemblies()) return 0;
  const ObjectiveKind kind = problem.objective().kind;
  if (kind == ObjectiveKind::removals) return options.removals ? static_cast<double>(left.count()) : 0.0;
  double bound = 0;
  if (options.tools && (kind == ObjectiveKind::costa || kind == ObjectiveKind::tool_changes)) {
    std::set<std::string> needed;
    for (size_t p = 0; p < problem.part_count(); ++p)
      if (left.has(p) && problem.tools()[p] != problem.tool_before(last)) needed.insert(problem.tools()[p]);
    bound += static_cast<double>(needed.size()) * (kind == ObjectiveKind::costa ? problem.objective().tool_change_penalty : 1.0);
  }
  if (options.travel && kind == ObjectiveKind::costa) {
    std::vector<std::array<double, 3>> points{last ? problem.step_point(*last) : problem.objective().start};
    for (size_t p = 0; p < problem.part_count(); ++p)
      if (left.has(p)) points.push_back(problem.points()[p]);
    bound += spanning_tree(points);
  }
  return bound;
}

}  // namespace apart
