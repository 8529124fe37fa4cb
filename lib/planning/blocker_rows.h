// The blockers of every part in every cell, for one scope, as the searches ask for them. Up to
// 4,096 parts each is a Mask, so a search's "is it free" is a word-wise AND; past that, as lists
// of part indices, because a Mask of a part's blockers is as long as the highest index among
// them: a 10^5-part grid's masks would be about 4 GB, its lists a few dozen indices each. Both
// answer the same questions alike (BlockerRows.ListsAndMasksAnswerAlike).
#pragma once

#include "blocking/blocking_table.h"
#include "planning/mask.h"

#include <cstdint>
#include <vector>

namespace apart {

class BlockerRows {
 public:
  static constexpr size_t mask_parts = 4096;  // above this, lists

  // The table's blockers in `scope`, never a part itself; as lists where `listed`.
  BlockerRows(const BlockingTable& table, Scope scope, bool listed);
  BlockerRows(const BlockingTable& table, Scope scope) : BlockerRows(table, scope, table.part_count() > mask_parts) {}

  bool listed() const { return listed_; }
  // Whether some part of `set` blocks `part` along the cell.
  bool meets(size_t part, size_t cell, const Mask& set) const {
    if (!listed_) return masks_[cell * parts_ + part].intersects(set);
    for (uint64_t k = begin_[cell * parts_ + part], end = begin_[cell * parts_ + part + 1]; k < end; ++k)
      if (set.has(lists_[k])) return true;
    return false;
  }
  // The blockers of `part` along the cell that lie in `set`; all of them.
  Mask within(size_t part, size_t cell, const Mask& set) const;
  Mask of(size_t part, size_t cell) const;
  size_t count(size_t part, size_t cell) const;
  template <class Visit>
  void for_each(size_t part, size_t cell, Visit&& visit) const {
    if (!listed_) {
      const Mask& m = masks_[cell * parts_ + part];
      for (size_t b = m.first(); b != Mask::npos; b = m.next(b)) visit(b);
      return;
    }
    for (uint64_t k = begin_[cell * parts_ + part], end = begin_[cell * parts_ + part + 1]; k < end; ++k) visit(static_cast<size_t>(lists_[k]));
  }
  // Whether two cells have the same blockers for every part, and a hash of a cell's.
  bool same_cells(size_t a, size_t b) const;
  size_t cell_hash(size_t cell) const;

 private:
  size_t parts_;
  bool listed_;
  std::vector<Mask> masks_;      // [cell * parts + part], where not listed
  std::vector<uint64_t> begin_;  // [cell * parts + part]: the first index of its list in lists_; one more at the end
  std::vector<uint32_t> lists_;
};

}  // namespace apart
