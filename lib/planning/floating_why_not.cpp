#include "planning/floating_why_not.h"

#include "planning/json_values.h"

#include <algorithm>
#include <unordered_set>

namespace apart {
namespace {

// The floating groups of `remaining` (none with a fixed part).
std::vector<Mask> floating_groups_of(const Problem& problem, const Mask& remaining) {
  std::vector<Mask> out;
  problem.for_each_group(remaining, [&](const Mask& group, bool floats) {
    if (floats) out.push_back(group);
  });
  return out;
}

// The parts of the floating groups of `after` that were no group before (split off, or cut from
// the base).
Mask newly_floating(const Problem& problem, const Mask& before, const Mask& after) {
  const std::vector<Mask> old = floating_groups_of(problem, before);
  Mask out;
  for (const Mask& g : floating_groups_of(problem, after))
    if (std::find(old.begin(), old.end(), g) == old.end()) out |= g;
  return out;
}

}  // namespace

std::optional<FloatingDeadEnd> floating_dead_end(const Problem& problem, size_t max_states) {
  if (!problem.connected_required()) return std::nullopt;
  std::unordered_set<Mask> seen;
  std::vector<Mask> stack{problem.all()};
  seen.insert(problem.all());
  std::optional<Mask> deepest;
  while (!stack.empty() && seen.size() <= max_states) {
    const Mask here = stack.back();
    stack.pop_back();
    if (problem.done(here)) return std::nullopt;  // a plan exists: nothing to explain
    const std::vector<StepChoice> next = problem.choices(here);
    if (next.empty() && !problem.unconnected_choices(here).empty() && (!deepest || here.count() < deepest->count())) deepest = here;
    for (const StepChoice& c : next) {
      const Mask after = here - moving_mask(c);
      if (seen.insert(after).second) stack.push_back(after);
    }
  }
  if (!deepest) return std::nullopt;
  FloatingDeadEnd out;
  out.remaining = *deepest;
  out.states = seen.size();
  out.complete = stack.empty();
  for (const StepChoice& c : problem.unconnected_choices(out.remaining))
    out.steps.push_back({c, newly_floating(problem, out.remaining, out.remaining - moving_mask(c))});
  return out;
}

std::vector<std::string> floating_dead_end_lines(const Problem& problem, const FloatingDeadEnd& end) {
  const auto& names = problem.part_names();
  std::vector<std::string> lines;
  lines.push_back(std::string(end.complete ? "every order" : "every order searched (" + std::to_string(end.states) + " states)") +
                  " ends where " + std::to_string(end.remaining.count()) + " parts are left, at best: " + mask_to_string(end.remaining, names));
  for (const FloatingStep& s : end.steps)
    lines.push_back("taking " + problem.step_name(s.step) + " along " + direction_text(problem.table().cells()[s.step.cell].representative) +
                    " would leave " + mask_to_string(s.floating, names) + " floating");
  lines.push_back("would help: parts the model leaves apart by a gap count as touching within `contact_gap` (exact, assembly units); "
                  "`connected: false` plans without connected states");
  return lines;
}

nlohmann::json floating_dead_end_json(const Problem& problem, const FloatingDeadEnd& end) {
  const auto& names = problem.part_names();
  auto list = [&](const Mask& m) {
    nlohmann::json out = nlohmann::json::array();
    for (size_t q : parts_of(m)) out.push_back(names[q]);
    return out;
  };
  nlohmann::json steps = nlohmann::json::array();
  for (const FloatingStep& s : end.steps) {
    nlohmann::json step{{"moving", list(moving_mask(s.step))}, {"floating", list(s.floating)}};
    put_vector(step, "direction", problem.table().cells()[s.step.cell].representative);
    steps.push_back(step);
  }
  return {{"remaining", list(end.remaining)}, {"steps", steps}, {"states", end.states}, {"complete", end.complete}};
}

}  // namespace apart
