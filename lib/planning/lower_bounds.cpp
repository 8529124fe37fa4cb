#include "planning/lower_bounds.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <map>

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

RemainingBound::RemainingBound(const Problem& problem, const BoundOptions& options) : problem_(problem), options_(options) {
  const ObjectiveKind kind = problem.objective().kind;
  const size_t n = problem.part_count();
  if (options.tools && (kind == ObjectiveKind::costa || kind == ObjectiveKind::tool_changes)) {
    changes_.emplace(problem);
    std::map<std::string, uint32_t> index;
    for (size_t p = 0; p < n; ++p) tool_of_.push_back(index.try_emplace(problem.tools()[p], static_cast<uint32_t>(index.size())).first->second);
    tool_seen_.assign(index.size(), 0);
  }
  if (options.travel && kind == ObjectiveKind::costa && n <= max_matrix_parts) {
    // Distances as Problem::travel computes them, once: the bound is asked at every state.
    std::vector<std::array<double, 3>> points = problem.points();
    points.push_back(problem.objective().start);
    distance_.resize(points.size() * points.size());
    for (size_t a = 0; a < points.size(); ++a)
      for (size_t b = 0; b < points.size(); ++b) distance_[a * points.size() + b] = distance(points[a], points[b]);
  }
}

double RemainingBound::operator()(const Mask& remaining, const std::optional<StepChoice>& last) const {
  const Problem& problem = problem_;
  const Mask left = remaining & problem.targets();
  // One subassembly step can take several targets at once, with the start tool, to a mean point:
  // none of the bounds below holds then.
  if (!left || problem.subassemblies()) return 0;
  const ObjectiveKind kind = problem.objective().kind;
  if (kind == ObjectiveKind::removals) return options_.removals ? static_cast<double>(left.count()) : 0.0;
  double bound = 0;
  if (options_.tools && (kind == ObjectiveKind::costa || kind == ObjectiveKind::tool_changes)) {
    const std::string& now = problem.tool_before(last);
    ++stamp_;
    size_t needed = 0;
    for (size_t p = left.first(); p != Mask::npos; p = left.next(p))
      if (tool_seen_[tool_of_[p]] != stamp_ && problem.tools()[p] != now) tool_seen_[tool_of_[p]] = stamp_, ++needed;
    const size_t changes = std::max<size_t>(needed, changes_->changes(remaining, now));
    bound += static_cast<double>(changes) * (kind == ObjectiveKind::costa ? problem.objective().tool_change_penalty : 1.0);
  }
  if (options_.travel && kind == ObjectiveKind::costa) bound += travel_bound(left, last);
  return bound;
}

// A path from the current point c through the set R starts with an edge from c and then spans R:
// at least the nearest distance from c to R plus R's minimum spanning tree (Prim). That is never
// below the spanning tree of R and c together, and it is consistent: a step to p pays at least
// c's nearest distance, and R's tree is at most R minus p's tree plus p's nearest edge.
double RemainingBound::travel_bound(const Mask& left, const std::optional<StepChoice>& last) const {
  if (distance_.empty()) {  // too many parts for the matrix: the plain tree through c and R
    std::vector<std::array<double, 3>> points{last ? problem_.step_point(*last) : problem_.objective().start};
    for (size_t p = left.first(); p != Mask::npos; p = left.next(p)) points.push_back(problem_.points()[p]);
    return spanning_tree(points);
  }
  const size_t stride = problem_.part_count() + 1;
  const size_t from = last ? last->part : problem_.part_count();
  members_.clear();
  for (size_t p = left.first(); p != Mask::npos; p = left.next(p)) members_.push_back(p);
  const size_t m = members_.size();
  double first = std::numeric_limits<double>::infinity();
  for (size_t p : members_) first = std::min(first, distance_[from * stride + p]);
  reach_.assign(m, std::numeric_limits<double>::infinity());
  reach_[0] = 0;
  double tree = 0;
  for (size_t k = 0; k < m; ++k) {
    size_t pick = m;
    for (size_t i = 0; i < m; ++i)
      if (reach_[i] >= 0 && (pick == m || reach_[i] < reach_[pick])) pick = i;
    tree += reach_[pick];
    reach_[pick] = -1;  // in the tree
    const double* row = &distance_[members_[pick] * stride];
    for (size_t i = 0; i < m; ++i)
      if (reach_[i] >= 0) reach_[i] = std::min(reach_[i], row[members_[i]]);
  }
  return first + tree;
}

}  // namespace apart
