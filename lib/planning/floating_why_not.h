// "Why not" for connected states: where each part can leave on its own but every order reaches
// a state whose every step would leave parts floating (Problem::require_connected), the deepest
// such state found and, per step that was possible there, the parts it would have left in the
// air. That names what to look at: a contact the model leaves open (a gap; `contact_gap`), a
// part resting on one that must go first, or a real product that is taken apart in the hand.
#pragma once

#include "planning/problem.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace apart {

struct FloatingStep {
  StepChoice step;
  Mask floating;  // the parts of the floating groups this step would have made (split off, or cut from the base)
};

struct FloatingDeadEnd {
  Mask remaining;                   // the deepest state every order of which ended (fewest parts left)
  std::vector<FloatingStep> steps;  // what could move there, and what it would leave floating
  size_t states = 0;                // connected states searched
  bool complete = false;            // every reachable connected state was searched
};

// Searches the connected states depth first, each once, up to `max_states`. None where a state
// with no target left is reached (then the states do not explain a failure) or no state is a
// dead end.
std::optional<FloatingDeadEnd> floating_dead_end(const Problem& problem, size_t max_states = 200000);

std::vector<std::string> floating_dead_end_lines(const Problem& problem, const FloatingDeadEnd& end);
nlohmann::json floating_dead_end_json(const Problem& problem, const FloatingDeadEnd& end);

}  // namespace apart
