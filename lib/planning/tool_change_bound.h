// A lower bound on the tool changes still to come, from an abstraction of the problem (a pattern
// database, as in heuristic search): a few parts S where tools alternate (the rarer tools' parts
// and what blocks them) are kept, every other part is taken as gone. A part of S leaves once, along
// some cell, the parts of S blocking it there have left (a cell a fixed part blocks is never
// free), and a step outside S may change the tool at its cost. Every plan of the problem, read on
// S, is a plan of the abstraction that pays no more changes, so the abstraction's least changes
// from a state (found for every subset of S at once, by dynamic programming) never exceed the
// problem's: admissible. It is consistent too, since a step's change costs at least what it moves
// the abstract value by: a part of S is a step of the abstraction, a part outside S a change of
// tool there, and the value from any tool is at most one change more than from another.
//
// Why (issue 37): the distinct-tools bound counts each tool once, but the toolhead's heat break
// (a wrench part) is blocked upwards by the heatsink and downwards by the heater block (gripper
// parts), which the nozzle (wrench) holds: the changes the optimum pays are forced by such
// disjunctions, never by one blocker alone.
#pragma once

#include "planning/problem.h"

#include <cstdint>
#include <string>
#include <vector>

namespace apart {

class ToolChangeBound {
 public:
  static constexpr size_t max_parts = 20;  // 2^20 subsets x tools: a few MB, a fraction of a second

  // Empty (bound 0) where every part and the start use one tool, or subassembly steps are allowed.
  explicit ToolChangeBound(const Problem& problem);

  bool empty() const { return parts_.empty(); }
  const std::vector<size_t>& parts() const { return parts_; }  // S, in the order of its bits
  // The fewest tool changes to remove the targets of S still in `remaining`, holding `tool` now.
  // Never more than any plan from there pays; "unreachable" (no plan) gives 0, left to the search.
  unsigned changes(const Mask& remaining, const std::string& tool) const { return changes(remaining, tool_index(tool)); }
  // The same with the tool as its index here (tool_index: any tool outside S is one index).
  unsigned changes(const Mask& remaining, size_t tool) const;
  size_t tool_index(const std::string& tool) const;

 private:
  std::vector<size_t> parts_;
  std::vector<std::string> tool_names_;  // the tools of S; any other tool is one more index
  std::vector<uint8_t> value_;           // [removed subset of S][tool index]: least changes, 255 none
};

}  // namespace apart
