// Which parts can leave, kept up to date as parts go: the count of each part's blockers still
// present per cell, lowered along the parts each removed one blocked. A removal costs the
// blocking entries it ends, not a pass over every part and cell (issue 37: greedy on 10^4 parts
// spent most of its time asking every part again after each step). Removal only frees parts,
// so a part once free stays free, and its first free cell only moves to a simpler one.
#pragma once

#include "planning/problem.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace apart {

class FreeParts {
 public:
  // Starts from every part of the problem present.
  explicit FreeParts(const Problem& problem);

  void remove(size_t part);
  const Mask& remaining() const { return remaining_; }
  // The parts still present, not fixed, with a free cell.
  const Mask& free() const { return free_; }
  // As Problem::first_free_cell(part, remaining()).
  std::optional<size_t> first_free_cell(size_t part) const;
  // The parts that became free since the last call (from the start, at first), in the order
  // they did: what planning/cheapest_free.h is told.
  std::vector<size_t> take_newly_free();

 private:
  const Problem& problem_;
  size_t parts_;
  Mask remaining_, free_;
  std::vector<uint32_t> count_;                      // [position in the cell order * parts + part]: blockers present
  std::vector<std::vector<uint32_t>> blocked_;       // [position * parts + blocker]: the parts it blocks there
  std::vector<uint32_t> first_;                      // per part: the first position with no blocker, or none
  std::vector<size_t> newly_free_;
  static constexpr uint32_t none = UINT32_MAX;
  void freed(size_t part, uint32_t position);
};

}  // namespace apart
