// The free part that costs least after a step, kept as parts become free and leave, for greedy
// on one choice per part (planning/free_parts.h). Asking every free part at every step was 18 s
// of a 10^5-box grid's plan (about 2,000 free parts, 10^5 steps). The answer is the plain loop's
// (Problem::step_cost over the free parts in part order, the first of the least cost): per tool,
// removals and tool changes take the lowest free part, the costa objective the nearest ones
// (Boost.Geometry's R-tree, nearest first, until no further part can cost as little).
#pragma once

#include "planning/problem.h"

#include <memory>
#include <optional>

namespace apart {

class CheapestFree {
 public:
  // For the objectives whose cost does not depend on the direction (not direction-changes).
  explicit CheapestFree(const Problem& problem);
  ~CheapestFree();
  void add(size_t part);     // now free
  void remove(size_t part);  // gone
  // The part to take after `previous` (none: the first step), if any is free.
  std::optional<size_t> cheapest(const std::optional<StepChoice>& previous) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace apart
