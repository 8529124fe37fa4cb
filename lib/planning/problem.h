// What a solver sees: a disassembly planning problem built on the blocking table (or, later, a
// precedence file), never the geometry. Solvers plan removals; the assembly sequence is the
// reverse of a plan.
#pragma once

#include "blocking/blocking_table.h"
#include "planning/blocker_rows.h"
#include "planning/mask.h"

#include <array>
#include <bit>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace apart {

enum class ObjectiveKind {
  costa,              // Costa 2018: travel between consecutive parts + penalty per tool change
  removals,           // number of removals (for selective disassembly of target parts)
  tool_changes,       // number of tool changes
  direction_changes,  // number of changes of removal direction between consecutive steps
};
std::optional<ObjectiveKind> parse_objective(const std::string& name);
std::string objective_name(ObjectiveKind kind);
const char* objective_names();  // "costa, removals, tool-changes, direction-changes"

enum class ReferencePoint { centroid, bbox_centre, origin };
std::optional<ReferencePoint> parse_reference(const std::string& name);

struct Objective {
  ObjectiveKind kind = ObjectiveKind::costa;
  double tool_change_penalty = 0.5;     // cost units per tool change (Costa 2018: 0.5)
  std::array<double, 3> start{0, 0, 0};  // metres, where the end effector starts
  std::string start_tool = "Universal gripper";
  ReferencePoint reference = ReferencePoint::centroid;
};

// One removal option: a part (or, where allowed, a subassembly) leaving along one cell
// (direction) of the table. `moving` is empty for the part alone, else the subassembly's parts;
// `part` is then its first part.
struct StepChoice {
  size_t part;
  size_t cell;
  Mask moving = {};
};
inline Mask moving_mask(const StepChoice& c) { return c.moving.empty() ? Mask::single(c.part) : c.moving; }

class Problem {
 public:
  // `tools[p]` names part p's tool (empty: none); `points[p]` is its reference point in metres.
  Problem(std::shared_ptr<const BlockingTable> table, Scope scope, Mask fixed, Mask targets, Objective objective,
          std::vector<std::string> tools, std::vector<std::array<double, 3>> points);

  const BlockingTable& table() const { return *table_; }
  size_t part_count() const { return names_.size(); }
  const std::vector<std::string>& part_names() const { return names_; }
  Scope scope() const { return scope_; }
  const Objective& objective() const { return objective_; }
  const Mask& all() const { return all_; }
  const Mask& fixed() const { return fixed_; }
  // Complete disassembly: every part that is not fixed. Selective: the targets.
  const Mask& targets() const { return targets_; }
  bool selective() const { return selective_; }
  const std::vector<std::string>& tools() const { return tools_; }
  const std::vector<std::array<double, 3>>& points() const { return points_; }

  // Done when every target has been removed.
  bool done(const Mask& remaining) const { return !remaining.intersects(targets_); }
  // The first cell in which `part` leaves `remaining`, simplest direction first, if any.
  std::optional<size_t> first_free_cell(size_t part, const Mask& remaining) const;
  // The cells the searches choose from, simplest direction first (smallest |x| + |y| + |z|, then
  // table order): one per distinct blocking graph (its first), unless the direction is part of the
  // cost (then every cell).
  const std::vector<size_t>& cell_order() const { return cell_order_; }
  // Whether the choices are one per part, its first free cell (no direction objective, no
  // subassemblies, no connected states): then planning/free_parts.h keeps them up to date.
  bool one_choice_per_part() const { return !direction_matters() && !subassemblies_ && !connected_required(); }
  bool free_in(size_t part, size_t cell, const Mask& remaining) const { return !blockers_.meets(part, cell, remaining); }
  // Removal options from `remaining`: every non-fixed part with a free cell, in part order; one
  // option per part (its first free cell) unless the objective depends on the direction. With
  // subassemblies allowed, also every minimal set of two or more parts (no fixed one) that can
  // translate away together along a cell while the others stay (Wilson: the reach set of a part
  // in the cell's blocking graph), once each, along its simplest cell (along every cell it leaves
  // by when the objective depends on the direction). Minimal: no smaller such set lies within.
  std::vector<StepChoice> choices(const Mask& remaining) const;
  // The same where states need not stay connected (what a "why not" of connected states weighs).
  std::vector<StepChoice> unconnected_choices(const Mask& remaining) const;
  std::vector<StepChoice> subassembly_choices(const Mask& remaining) const;
  // Whether `moving` is one of subassembly_choices(remaining) as a set: a plan's subassembly step
  // must be one, since the solvers that prove optima search no others.
  bool is_subassembly_choice(const Mask& moving, const Mask& remaining) const;
  // A set that leaves `remaining` along `cell` (no fixed part, not all of `remaining`) as the
  // steps the solvers search, each within the set: a part alone where it is free along `cell`,
  // else a minimal subassembly of its reach set there. None if a step would leave parts floating.
  std::optional<std::vector<StepChoice>> split_into_choices(const Mask& moving, size_t cell, const Mask& remaining) const;
  void allow_subassemblies(bool allow) { subassemblies_ = allow; }
  bool subassemblies() const { return subassemblies_; }
  // Fasteners (screws, bolts, pins): parts an algorithm may first plan without, then insert where
  // they must go (Srinivasan & Gadh 2000, section 4). Other solvers treat them as parts.
  void set_fasteners(Mask fasteners) { fasteners_ = fasteners; }
  const Mask& fasteners() const { return fasteners_; }
  // What `part` drags along when it moves along the cell among `remaining` (itself included):
  // the closure under "is blocked by"; it leaves with `part` and can leave as a whole.
  Mask reach_set(size_t part, size_t cell, const Mask& remaining) const;
  // Whether the parts `moving` can leave `remaining` together along the cell.
  bool set_free_in(const Mask& moving, size_t cell, const Mask& remaining) const;

  // Connected states (optional; issue 14): `neighbours[p]` are the parts p touches or is joined
  // to. A step may not leave parts floating: the parts still there fall into groups connected
  // through neighbours, and a group without a fixed part (the base) floats; a step may not
  // increase the number of floating groups. So a bolt cannot stay behind in the air when its
  // plate goes, and without a base the product stays in one piece (groups already apart in the
  // assembly are not joined, only never split). choices() keeps to it; validate_plan checks it.
  void require_connected(std::vector<Mask> neighbours);
  void drop_connected() { neighbours_.clear(); }
  bool connected_required() const { return !neighbours_.empty(); }
  const std::vector<Mask>& neighbours() const { return neighbours_; }
  size_t floating_groups(const Mask& remaining) const;
  // Calls visit(group, floating) for each group of `remaining` connected through neighbours.
  template <class Visit>
  void for_each_group(const Mask& remaining, Visit&& visit) const;
  bool keeps_connected(const Mask& remaining, const Mask& moving) const {
    return !connected_required() || floating_groups(remaining - moving) <= floating_groups(remaining);
  }
  // Drops the choices that would leave parts floating (none where connected states are not asked).
  void drop_floating(std::vector<StepChoice>& choices, const Mask& remaining) const;

  // What a step moves and how it is handled: a part's own reference point and tool; a
  // subassembly's point is the mean of its parts' points, and it is taken with the start tool
  // (our choice: Costa 2018 removes single parts only).
  std::array<double, 3> step_point(const StepChoice& c) const;
  const std::string& step_tool(const StepChoice& c) const;
  std::string step_name(const StepChoice& c) const;
  // Removal only frees parts, so the parts that can ever leave are found by removing anything
  // removable until nothing is: the targets left then can never be removed (none: a plan exists).
  Mask never_removable() const;
  // What is left after that removal: the stuck targets and the parts (fixed ones too) they meet.
  Mask stuck_residue() const;
  // The parts that block `part` along `cell` (its own bit clear), for explanations; one by one,
  // without a set (planning/free_parts.h at 10^5 parts).
  Mask blockers_of(size_t part, size_t cell) const { return blockers_.of(part, cell); }
  template <class Visit>
  void for_each_blocker(size_t part, size_t cell, Visit&& visit) const { blockers_.for_each(part, cell, visit); }
  size_t blocker_count(size_t part, size_t cell) const { return blockers_.count(part, cell); }
  bool direction_matters() const { return objective_.kind == ObjectiveKind::direction_changes; }

  // Cost of taking `next` after `previous` (none: the first step, from the start point and tool).
  double step_cost(const std::optional<StepChoice>& previous, const StepChoice& next) const;
  double travel(const std::optional<StepChoice>& previous, const StepChoice& next) const;  // metres
  bool tool_change(const std::optional<StepChoice>& previous, const StepChoice& next) const;
  const std::string& tool_before(const std::optional<StepChoice>& previous) const;

 private:
  std::shared_ptr<const BlockingTable> table_;
  std::vector<std::string> names_;
  Scope scope_;
  Mask all_, fixed_, targets_;
  bool selective_;
  Objective objective_;
  std::vector<std::string> tools_;
  std::vector<std::array<double, 3>> points_;
  BlockerRows blockers_;  // for the scope; never the part itself
  std::vector<size_t> cell_order_;
  void keep_one_cell_per_graph();
  bool subassemblies_ = false;
  Mask fasteners_;
  std::vector<Mask> neighbours_;  // empty: states need not stay connected
};

template <class Visit>
void Problem::for_each_group(const Mask& remaining, Visit&& visit) const {
  Mask unseen = remaining;
  while (unseen) {
    Mask group = Mask::single(unseen.first()), frontier = group;
    while (frontier) {
      Mask next;
      for (size_t q = frontier.first(); q != Mask::npos; q = frontier.next(q)) next |= neighbours_[q] & unseen;
      frontier = next - group;
      group |= next;
    }
    unseen -= group;
    visit(group, !group.intersects(fixed_));
  }
}

std::string mask_to_string(const Mask& mask, const std::vector<std::string>& names);  // "{a, b}"

// Who touches whom, from the table: p and q touch where one blocks the other locally along some
// cell (an infinitesimal motion collides only at a contact), and a threaded joint blocks in
// every cell. Symmetric, no self-loops. Where the cells do not surround every contact normal (a
// user list of a few directions), some contacts can be missed.
std::vector<Mask> touching_parts(const BlockingTable& table);

inline Mask part_bit(size_t part) { return Mask::single(part); }
inline size_t first_part(const Mask& mask) { return mask.first(); }  // mask not empty
std::vector<size_t> parts_of(const Mask& mask);  // in part order

}  // namespace apart
