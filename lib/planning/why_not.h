// "Why not": when parts can never leave, what holds each of them, and what would free it. After
// every removable part is gone (removal only frees parts), a stuck part is blocked along every
// cell by the parts left; this names, per stuck part, who blocks it in how many cells, the cell
// where the fewest parts are in the way, and whether the stuck parts could leave together.
#pragma once

#include "planning/problem.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace apart {

struct StuckPart {
  size_t part = 0;
  std::vector<std::pair<size_t, size_t>> blockers;  // (part, cells in which it blocks), most cells first
  size_t fewest_cell = 0;                           // a cell where the fewest parts are in the way
  Mask fewest;                                      // those parts
};

struct WhyNot {
  std::vector<StuckPart> stuck;  // the targets that can never leave, in part order
  Mask residue;                  // what is left once everything removable is gone
  // Some of the residue's parts (two or more, none fixed) that can leave together while the
  // others stay, if there are any: subassembly steps would take them.
  std::optional<StepChoice> together;
};

WhyNot why_not(const Problem& problem);

// Lines for people: per stuck part who blocks it and where the fewest do, then what would help
// (a part to leave out or to give a joint, subassembly steps, more directions).
std::vector<std::string> why_not_lines(const Problem& problem, const WhyNot& why);
nlohmann::json why_not_json(const Problem& problem, const WhyNot& why);

}  // namespace apart
