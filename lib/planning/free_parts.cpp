#include "planning/free_parts.h"

#include <utility>

namespace apart {

FreeParts::FreeParts(const Problem& problem) : problem_(problem), parts_(problem.part_names().size()) {
  const std::vector<size_t>& order = problem.cell_order();
  remaining_ = problem.all();
  count_.assign(order.size() * parts_, 0);
  blocked_.resize(order.size() * parts_);
  first_.assign(parts_, none);
  for (size_t position = 0; position < order.size(); ++position)
    for (size_t p = 0; p < parts_; ++p) {
      count_[position * parts_ + p] = static_cast<uint32_t>(problem.blocker_count(p, order[position]));
      problem.for_each_blocker(p, order[position], [&](size_t b) { blocked_[position * parts_ + b].push_back(static_cast<uint32_t>(p)); });
    }
  for (size_t position = order.size(); position-- > 0;)
    for (size_t p = 0; p < parts_; ++p)
      if (count_[position * parts_ + p] == 0) freed(p, static_cast<uint32_t>(position));
}

void FreeParts::freed(size_t part, uint32_t position) {
  if (position < first_[part]) first_[part] = position;
  if (remaining_.has(part) && !problem_.fixed().has(part) && !free_.has(part)) free_.insert(part), newly_free_.push_back(part);
}

std::vector<size_t> FreeParts::take_newly_free() { return std::exchange(newly_free_, {}); }

void FreeParts::remove(size_t part) {
  if (!remaining_.has(part)) return;
  remaining_.erase(part);
  free_.erase(part);
  const size_t positions = problem_.cell_order().size();
  for (size_t position = 0; position < positions; ++position)
    for (uint32_t p : blocked_[position * parts_ + part])
      if (--count_[position * parts_ + p] == 0) freed(p, static_cast<uint32_t>(position));
}

std::optional<size_t> FreeParts::first_free_cell(size_t part) const {
  if (first_[part] == none) return std::nullopt;
  return problem_.cell_order()[first_[part]];
}

}  // namespace apart
