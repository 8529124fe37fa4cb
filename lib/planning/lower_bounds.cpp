#include "planning/lower_bounds.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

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
    // Tools as indices, once: the bound is asked at every state.
    std::map<std::string, uint32_t> index;
    for (size_t p = 0; p < n; ++p) tool_of_.push_back(index.try_emplace(problem.tools()[p], static_cast<uint32_t>(index.size())).first->second);
    start_tool_ = index.try_emplace(problem.objective().start_tool, static_cast<uint32_t>(index.size())).first->second;
    tool_targets_.resize(index.size());
    for (size_t p : parts_of(problem.targets())) tool_targets_[tool_of_[p]].insert(p);
    abstract_tool_of_.resize(index.size());
    for (const auto& [tool, i] : index) abstract_tool_of_[i] = changes_->tool_index(tool);
  }
  if (options.travel && kind == ObjectiveKind::costa && n <= max_matrix_parts) {
    // Distances as Problem::travel computes them, once: the bound is asked at every state.
    std::vector<std::array<double, 3>> points = problem.points();
    points.push_back(problem.objective().start);
    distance_.resize(points.size() * points.size());
    member_of_.assign(n, -1);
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
  double bound = tools_bound(remaining, left, last);
  if (options_.travel && kind == ObjectiveKind::costa) bound += travel_bound(left, last);
  return bound;
}

double RemainingBound::tools_bound(const Mask& remaining, const Mask& left, const std::optional<StepChoice>& last) const {
  const ObjectiveKind kind = problem_.objective().kind;
  if (!options_.tools || (kind != ObjectiveKind::costa && kind != ObjectiveKind::tool_changes)) return 0;
  // The tool in hand: a subassembly step's is the start tool (Problem::step_tool).
  const uint32_t now = last && !last->moving ? tool_of_[last->part] : start_tool_;
  size_t needed = 0;
  for (uint32_t t = 0; t < tool_targets_.size(); ++t) needed += t != now && left.intersects(tool_targets_[t]);
  const size_t changes = std::max<size_t>(needed, changes_->changes(remaining, abstract_tool_of_[now]));
  return static_cast<double>(changes) * (kind == ObjectiveKind::costa ? problem_.objective().tool_change_penalty : 1.0);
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
  members_.clear();
  for (size_t p = left.first(); p != Mask::npos; p = left.next(p)) members_.push_back(p);
  return nearest(left, last) + prim(nullptr, nullptr);
}

double RemainingBound::nearest(const Mask& left, const std::optional<StepChoice>& last) const {
  const size_t stride = problem_.part_count() + 1;
  const double* row = &distance_[(last ? last->part : problem_.part_count()) * stride];
  double first = std::numeric_limits<double>::infinity();
  for (size_t p = left.first(); p != Mask::npos; p = left.next(p)) first = std::min(first, row[p]);
  return first;
}

// Prim over members_ (at least one). With `weights`, each member's edge to the tree when it
// joined (its parent in `parents`, -1 for the first) and the order they joined (order_). One pass
// over the members still out per member taken: it updates their reach from the one just taken
// and finds the next, the first of the nearest in member order (ties as a plain Prim takes them).
double RemainingBound::prim(double* weights, int* parents) const {
  const size_t stride = problem_.part_count() + 1;
  const size_t m = members_.size();
  reach_.assign(m, std::numeric_limits<double>::infinity());
  from_.assign(m, -1);
  order_.clear();
  out_.resize(m);
  for (size_t i = 0; i < m; ++i) out_[i] = i;
  reach_[0] = 0;
  double tree = 0;
  size_t pick = 0, left = m;
  for (size_t k = 0; k < m; ++k) {
    tree += reach_[pick];
    if (weights) weights[pick] = reach_[pick], parents[pick] = from_[pick], order_.push_back(pick);
    const double* row = &distance_[members_[pick] * stride];
    size_t next = m, kept = 0;
    for (size_t r = 0; r < left; ++r) {
      const size_t i = out_[r];
      if (i == pick) continue;
      const double d = row[members_[i]];
      if (d < reach_[i]) reach_[i] = d, from_[i] = static_cast<int>(pick);
      if (next == m || reach_[i] < reach_[next]) next = i;
      out_[kept++] = i;
    }
    left = kept, pick = next;
  }
  return tree;
}

void RemainingBound::expand(const Mask& remaining) const {
  expanded_ = false;
  floor_part_ = Mask::npos;
  const Mask left = remaining & problem_.targets();
  if (distance_.empty() || !left || problem_.subassemblies() || problem_.objective().kind != ObjectiveKind::costa ||
      !options_.travel)
    return;
  for (size_t p : tree_members_) member_of_[p] = -1;
  members_.clear();
  for (size_t p = left.first(); p != Mask::npos; p = left.next(p)) members_.push_back(p);
  const size_t m = members_.size();
  tree_weight_.resize(m), tree_parent_.resize(m);
  expanded_tree_ = prim(tree_weight_.data(), tree_parent_.data());
  tree_members_ = members_, tree_order_ = order_;
  for (size_t i = 0; i < m; ++i) member_of_[members_[i]] = static_cast<int>(i);
  expanded_left_ = left;
  expanded_ = true;
}

double RemainingBound::child_floor(const Mask& remaining, const StepChoice& step) const {
  floor_part_ = Mask::npos;
  const Mask left = remaining & problem_.targets();
  if (!expanded_ || step.moving || !left) return child(remaining, step);
  check_child(left, step);
  floor_part_ = step.part;
  floor_rest_ = tools_bound(remaining, left, step) + nearest(left, step);
  floor_tree_ = expanded_left_.has(step.part) ? tree_kept(step.part) : expanded_tree_;
  return floor_rest_ + floor_tree_;
}

void RemainingBound::check_child(const Mask& left, const StepChoice& step) const {
  if (!(left == (expanded_left_.has(step.part) ? expanded_left_ - Mask::single(step.part) : expanded_left_)))
    throw std::logic_error("RemainingBound::child: not a child of the state expanded");
}

double RemainingBound::child(const Mask& remaining, const StepChoice& step) const {
  if (expanded_ && !step.moving && step.part == floor_part_) {  // child_floor(remaining, step) came first
    floor_part_ = Mask::npos;
    return floor_rest_ + (expanded_left_.has(step.part) ? floor_tree_ + rejoin() : floor_tree_);
  }
  const Mask left = remaining & problem_.targets();
  if (!expanded_ || step.moving || !left) return (*this)(remaining, step);
  check_child(left, step);
  const double rest = tools_bound(remaining, left, step) + nearest(left, step);
  if (!expanded_left_.has(step.part)) return rest + expanded_tree_;
  const double kept = tree_kept(step.part);  // before rejoin(), which joins the pieces it labels
  return rest + (kept + rejoin());
}

// The expanded tree's edges that do not meet `part`, summed; each member labelled with its piece
// (piece_, -1 for the part), pieces_ of them.
double RemainingBound::tree_kept(size_t part) const {
  const int out = member_of_[part];
  double tree = 0;
  pieces_ = 0;
  piece_.assign(tree_members_.size(), -1);
  for (size_t j : tree_order_) {  // parents before children
    if (static_cast<int>(j) == out) continue;
    const int parent = tree_parent_[j];
    if (parent == out || parent < 0) {
      piece_[j] = static_cast<int>(pieces_++);  // a piece of its own: it hung from the part, or is the root
    } else {
      piece_[j] = piece_[static_cast<size_t>(parent)];
      tree += tree_weight_[j];
    }
  }
  return tree;
}

// What joins tree_kept's pieces again: a minimum spanning tree over their cheapest edges between
// each other (0 where the part was a leaf: one piece).
double RemainingBound::rejoin() const {
  const size_t pieces = pieces_;
  if (pieces <= 1) return 0;
  const size_t m = tree_members_.size();
  // Members grouped by piece (counting sort), so only pairs across pieces are looked at.
  piece_start_.assign(pieces + 1, 0);
  for (size_t a = 0; a < m; ++a)
    if (piece_[a] >= 0) ++piece_start_[static_cast<size_t>(piece_[a]) + 1];
  for (size_t k = 0; k < pieces; ++k) piece_start_[k + 1] += piece_start_[k];
  by_piece_.resize(m);
  out_.assign(piece_start_.begin(), piece_start_.end() - 1);
  for (size_t a = 0; a < m; ++a)
    if (piece_[a] >= 0) by_piece_[out_[static_cast<size_t>(piece_[a])]++] = tree_members_[a];
  const size_t stride = problem_.part_count() + 1;
  between_.assign(pieces * pieces, std::numeric_limits<double>::infinity());
  for (size_t pa = 0; pa < pieces; ++pa)
    for (size_t x = piece_start_[pa]; x < piece_start_[pa + 1]; ++x) {
      const double* row = &distance_[by_piece_[x] * stride];
      for (size_t pb = pa + 1; pb < pieces; ++pb) {
        double e = between_[pa * pieces + pb];
        for (size_t y = piece_start_[pb]; y < piece_start_[pb + 1]; ++y) e = std::min(e, row[by_piece_[y]]);
        between_[pa * pieces + pb] = between_[pb * pieces + pa] = e;
      }
    }
  // Prim over the pieces.
  reach_.assign(pieces, std::numeric_limits<double>::infinity());
  reach_[0] = 0;
  double tree = 0;
  for (size_t k = 0; k < pieces; ++k) {
    size_t pick = pieces;
    for (size_t i = 0; i < pieces; ++i)
      if (reach_[i] >= 0 && (pick == pieces || reach_[i] < reach_[pick])) pick = i;
    tree += reach_[pick];
    reach_[pick] = -1;
    for (size_t i = 0; i < pieces; ++i)
      if (reach_[i] >= 0) reach_[i] = std::min(reach_[i], between_[pick * pieces + i]);
  }
  return tree;
}

}  // namespace apart
