#include "planning/fastener_insertion.h"

#include <bit>

namespace apart {
namespace {

// Takes the fasteners of `set` out of `remaining`, each once it is free; false if some never is.
bool remove_fasteners(const Problem& problem, Mask set, Mask& remaining, std::vector<StepChoice>* steps) {
  while (set) {
    bool progress = false;
    for (size_t f : parts_of(set)) {
      if (auto cell = problem.first_free_cell(f, remaining)) {
        if (steps) steps->push_back({f, *cell, {}});
        remaining -= part_bit(f);
        set -= part_bit(f);
        progress = true;
      }
    }
    if (!progress) return false;
  }
  return true;
}

}  // namespace

std::optional<std::vector<StepChoice>> insert_fasteners(const Problem& problem, const std::vector<size_t>& sequence,
                                                        std::string& why) {
  std::vector<StepChoice> steps;
  Mask remaining = problem.all();
  for (size_t part : sequence) {
    if (!(remaining & part_bit(part))) continue;
    if (!problem.first_free_cell(part, remaining)) {
      std::vector<size_t> present = parts_of(problem.fasteners() & remaining);
      if (present.size() > 20) {
        why = "more than 20 fasteners hold " + problem.part_names()[part];
        return std::nullopt;
      }
      // The fewest fasteners first: subsets by size, then in numeric order of their index sets.
      std::optional<Mask> pick;
      for (int size = 1; size <= static_cast<int>(present.size()) && !pick; ++size)
        for (uint64_t sub = 1; sub < (uint64_t(1) << present.size()) && !pick; ++sub) {  // at most 20 fasteners
          if (std::popcount(sub) != size) continue;
          Mask set;
          for (size_t q : parts_of(Mask::from_word(sub))) set |= part_bit(present[q]);
          Mask after = remaining;
          if (remove_fasteners(problem, set, after, nullptr) && problem.first_free_cell(part, after)) pick = set;
        }
      if (!pick) {
        why = problem.part_names()[part] + " cannot leave after removing fasteners alone";
        return std::nullopt;
      }
      remove_fasteners(problem, *pick, remaining, &steps);
    }
    steps.push_back({part, *problem.first_free_cell(part, remaining), {}});
    remaining -= part_bit(part);
  }
  return steps;
}

}  // namespace apart
