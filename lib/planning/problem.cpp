#include "planning/problem.h"

#include "planning/free_parts.h"

#include "blocking/reach_sets.h"

#include <algorithm>
#include <unordered_map>
#include <bit>
#include <cmath>
#include <stdexcept>

namespace apart {

std::optional<ObjectiveKind> parse_objective(const std::string& name) {
  if (name == "costa") return ObjectiveKind::costa;
  if (name == "removals") return ObjectiveKind::removals;
  if (name == "tool-changes") return ObjectiveKind::tool_changes;
  if (name == "direction-changes") return ObjectiveKind::direction_changes;
  return std::nullopt;
}

std::string objective_name(ObjectiveKind kind) {
  switch (kind) {
    case ObjectiveKind::costa: return "costa";
    case ObjectiveKind::removals: return "removals";
    case ObjectiveKind::tool_changes: return "tool-changes";
    case ObjectiveKind::direction_changes: return "direction-changes";
  }
  return "?";
}

const char* objective_names() { return "costa, removals, tool-changes, direction-changes"; }

std::optional<ReferencePoint> parse_reference(const std::string& name) {
  if (name == "centroid") return ReferencePoint::centroid;
  if (name == "bbox-centre" || name == "bbox-center") return ReferencePoint::bbox_centre;
  if (name == "origin") return ReferencePoint::origin;
  return std::nullopt;
}

Problem::Problem(std::shared_ptr<const BlockingTable> table, Scope scope, Mask fixed, Mask targets, Objective objective,
                 std::vector<std::string> tools, std::vector<std::array<double, 3>> points)
    : table_(std::move(table)), names_(table_->part_names()), scope_(scope), objective_(std::move(objective)),
      tools_(std::move(tools)), points_(std::move(points)), blockers_(*table_, scope) {
  const size_t n = names_.size();
  if (tools_.size() != n || points_.size() != n) throw std::invalid_argument("Problem: tools and points need one entry per part");
  all_ = Mask::first_n(n);
  fixed_ = fixed & all_;
  selective_ = targets.intersects(all_);
  targets_ = selective_ ? targets & all_ : all_ - fixed_;
  if (targets_.intersects(fixed_)) throw std::invalid_argument("a target part is fixed: " + mask_to_string(targets_ & fixed_, names_));
  // Simplest directions first (smallest |x| + |y| + |z| of the primitive representative, then
  // table order): a part free along an axis leaves along it, not along a skew vertex cell.
  cell_order_.resize(table_->cell_count());
  std::vector<Rational> size(table_->cell_count());
  for (size_t c = 0; c < table_->cell_count(); ++c) {
    const Vec3& d = table_->cells()[c].representative;
    size[c] = abs(d.x) + abs(d.y) + abs(d.z);
    cell_order_[c] = c;
  }
  std::stable_sort(cell_order_.begin(), cell_order_.end(), [&](size_t a, size_t b) { return size[a] < size[b]; });
  keep_one_cell_per_graph();
}

// Cells with one blocking graph (in this scope) are one choice to the searches: the first in
// cell order stands for them all, its direction the simplest. The first free cell of a part, the
// sets that leave together and so every plan are those over every cell (a later cell of the same
// graph is free exactly where the first is). Continuous cells on tessellated CAD number tens of
// thousands with far fewer graphs (as1: 70,150 cells), and every search step scanned them all.
// Where the direction is part of the cost, every cell stays a choice of its own.
void Problem::keep_one_cell_per_graph() {
  if (direction_matters()) return;
  std::unordered_map<size_t, std::vector<size_t>> kept_by_hash;
  std::vector<size_t> kept;
  for (size_t c : cell_order_) {
    std::vector<size_t>& same_hash = kept_by_hash[blockers_.cell_hash(c)];
    const bool seen = std::any_of(same_hash.begin(), same_hash.end(), [&](size_t k) { return blockers_.same_cells(c, k); });
    if (seen) continue;
    same_hash.push_back(c);
    kept.push_back(c);
  }
  cell_order_ = std::move(kept);
}

std::optional<size_t> Problem::first_free_cell(size_t part, const Mask& remaining) const {
  for (size_t c : cell_order_)
    if (free_in(part, c, remaining)) return c;
  return std::nullopt;
}

bool Problem::set_free_in(const Mask& moving, size_t cell, const Mask& remaining) const {
  const Mask rest = remaining - moving;
  for (size_t p = moving.first(); p != Mask::npos; p = moving.next(p))
    if (blockers_.meets(p, cell, rest)) return false;
  return true;
}

template <>
struct SetOps<Mask> {
  static constexpr size_t npos = Mask::npos;
  static size_t first(const Mask& s) { return s.first(); }
  static size_t next(const Mask& s, size_t p) { return s.next(p); }
  static bool empty(const Mask& s) { return !s; }
  static bool subset(const Mask& a, const Mask& b) { return a.subset_of(b); }
  static Mask none_like(const Mask&) { return Mask(); }
};

Mask Problem::reach_set(size_t part, size_t cell, const Mask& remaining) const {
  return apart::reach_set(Mask::single(part), [&](size_t q) { return blockers_.within(q, cell, remaining); });
}

std::vector<StepChoice> Problem::subassembly_choices(const Mask& remaining) const {
  std::vector<Mask> sets;
  std::vector<size_t> found_in;  // the simplest cell each set was found in
  for (size_t c : cell_order_)
    for (size_t p = 0; p < names_.size(); ++p) {
      if (!remaining.has(p) || fixed_.has(p)) continue;
      const Mask reach = reach_set(p, c, remaining);
      if (reach.count() < 2 || reach == remaining || reach.intersects(fixed_)) continue;
      if (std::find(sets.begin(), sets.end(), reach) != sets.end()) continue;
      sets.push_back(reach);
      found_in.push_back(c);
    }
  std::vector<StepChoice> minimal;
  for (size_t i : minimal_set_indices(sets)) minimal.push_back({sets[i].first(), found_in[i], sets[i]});
  std::stable_sort(minimal.begin(), minimal.end(), [](const StepChoice& a, const StepChoice& b) { return a.moving < b.moving; });
  if (!direction_matters()) return minimal;
  std::vector<StepChoice> every_cell;  // the direction is part of the cost: each cell is its own step
  for (const StepChoice& m : minimal) {
    every_cell.push_back(m);
    for (size_t c : cell_order_)
      if (c != m.cell && set_free_in(m.moving, c, remaining)) every_cell.push_back({m.part, c, m.moving});
  }
  return every_cell;
}

bool Problem::is_subassembly_choice(const Mask& moving, const Mask& remaining) const {
  const std::vector<StepChoice> sets = subassembly_choices(remaining);
  return std::any_of(sets.begin(), sets.end(), [&](const StepChoice& s) { return s.moving == moving; });
}

std::optional<std::vector<StepChoice>> Problem::split_into_choices(const Mask& moving, size_t cell, const Mask& remaining) const {
  if (!set_free_in(moving, cell, remaining) || moving.intersects(fixed_) || !moving.subset_of(remaining) || moving == remaining)
    throw std::invalid_argument("Problem::split_into_choices: the set does not leave along the cell");
  std::vector<StepChoice> steps;
  Mask left = moving, here = remaining;
  while (left) {
    // `left` still leaves `here` along `cell`: the reach set of its first part there lies within it.
    const size_t p = left.first();
    const Mask reach = reach_set(p, cell, here);
    StepChoice step{p, cell};
    if (reach.count() > 1) {
      // reach is one of the sets subassembly_choices starts from, so a minimal one lies within it.
      const std::vector<StepChoice> sets = subassembly_choices(here);
      auto within = std::find_if(sets.begin(), sets.end(), [&](const StepChoice& s) { return s.moving.subset_of(reach); });
      if (within == sets.end()) throw std::logic_error("Problem::split_into_choices: no minimal set within a reach set");
      auto along = std::find_if(within, sets.end(), [&](const StepChoice& s) { return s.moving == within->moving && s.cell == cell; });
      step = along != sets.end() ? *along : *within;
    }
    const Mask taken = moving_mask(step);
    if (!keeps_connected(here, taken)) return std::nullopt;
    steps.push_back(step);
    here -= taken;
    left -= taken;
  }
  return steps;
}

void Problem::require_connected(std::vector<Mask> neighbours) {
  if (neighbours.size() != names_.size()) throw std::invalid_argument("Problem: neighbours need one entry per part");
  for (size_t p = 0; p < neighbours.size(); ++p)
    for (size_t q : parts_of(neighbours[p]))
      if (q >= names_.size() || q == p || !neighbours[q].has(p))
        throw std::invalid_argument("Problem: neighbours must be symmetric, without self-loops");
  neighbours_ = std::move(neighbours);
  // An isolated part would make every plan "floating" at once; it is its own group all along.
}

size_t Problem::floating_groups(const Mask& remaining) const {
  size_t floating = 0;
  for_each_group(remaining, [&](const Mask&, bool floats) { floating += floats; });
  return floating;
}

std::vector<StepChoice> Problem::choices(const Mask& remaining) const {
  std::vector<StepChoice> out = unconnected_choices(remaining);
  drop_floating(out, remaining);
  return out;
}

std::vector<StepChoice> Problem::unconnected_choices(const Mask& remaining) const {
  std::vector<StepChoice> out;
  for (size_t p = 0; p < names_.size(); ++p) {
    if (!remaining.has(p) || fixed_.has(p)) continue;
    if (direction_matters()) {
      for (size_t c : cell_order_)
        if (free_in(p, c, remaining)) out.push_back({p, c});
    } else if (auto c = first_free_cell(p, remaining)) {
      out.push_back({p, *c});
    }
  }
  if (subassemblies_)
    for (const StepChoice& s : subassembly_choices(remaining)) out.push_back(s);
  return out;
}

void Problem::drop_floating(std::vector<StepChoice>& choices, const Mask& remaining) const {
  if (!connected_required()) return;
  const size_t before = floating_groups(remaining);
  std::erase_if(choices, [&](const StepChoice& c) { return floating_groups(remaining - moving_mask(c)) > before; });
}

std::array<double, 3> Problem::step_point(const StepChoice& c) const {
  if (!c.moving) return points_[c.part];
  std::array<double, 3> sum{0, 0, 0};
  int count = 0;
  for (size_t p : parts_of(c.moving)) {
    for (int k = 0; k < 3; ++k) sum[static_cast<size_t>(k)] += points_[p][static_cast<size_t>(k)];
    ++count;
  }
  for (double& v : sum) v /= count;
  return sum;
}

const std::string& Problem::step_tool(const StepChoice& c) const { return c.moving ? objective_.start_tool : tools_[c.part]; }

std::string Problem::step_name(const StepChoice& c) const { return c.moving ? mask_to_string(c.moving, names_) : names_[c.part]; }

Mask Problem::stuck_residue() const {
  // Whatever is free goes, until nothing is (the order does not matter: removal only frees).
  FreeParts parts(*this);
  while (parts.free()) parts.remove(parts.free().first());
  return parts.remaining();
}

Mask Problem::never_removable() const { return stuck_residue() & targets_; }

const std::string& Problem::tool_before(const std::optional<StepChoice>& previous) const {
  return previous ? step_tool(*previous) : objective_.start_tool;
}

double Problem::travel(const std::optional<StepChoice>& previous, const StepChoice& next) const {
  const std::array<double, 3> from = previous ? step_point(*previous) : objective_.start;
  const std::array<double, 3> to = step_point(next);
  return std::sqrt((to[0] - from[0]) * (to[0] - from[0]) + (to[1] - from[1]) * (to[1] - from[1]) +
                   (to[2] - from[2]) * (to[2] - from[2]));
}

bool Problem::tool_change(const std::optional<StepChoice>& previous, const StepChoice& next) const {
  return step_tool(next) != tool_before(previous);
}

double Problem::step_cost(const std::optional<StepChoice>& previous, const StepChoice& next) const {
  switch (objective_.kind) {
    case ObjectiveKind::costa:
      return travel(previous, next) + (tool_change(previous, next) ? objective_.tool_change_penalty : 0.0);
    case ObjectiveKind::removals: return 1;
    case ObjectiveKind::tool_changes: return tool_change(previous, next) ? 1 : 0;
    case ObjectiveKind::direction_changes:
      return previous && !(table_->cells()[previous->cell].representative == table_->cells()[next.cell].representative) ? 1 : 0;
  }
  return 0;
}

std::vector<Mask> touching_parts(const BlockingTable& table) {
  const size_t n = table.part_count();
  std::vector<Mask> near(n);
  for (size_t c = 0; c < table.cell_count(); ++c)
    for (size_t p = 0; p < n; ++p)
      table.for_each_blocker(p, c, Scope::local, [&](size_t q) {
        if (q != p) near[p].insert(q), near[q].insert(p);
      });
  return near;
}

std::vector<size_t> parts_of(const Mask& mask) {
  std::vector<size_t> out;
  for (size_t p = mask.first(); p != Mask::npos; p = mask.next(p)) out.push_back(p);
  return out;
}

std::string mask_to_string(const Mask& mask, const std::vector<std::string>& names) {
  std::string out = "{";
  for (size_t p : parts_of(mask))
    if (p < names.size()) out += (out.size() > 1 ? ", " : "") + names[p];
  return out + "}";
}

}  // namespace apart
