#include "planning/blocker_rows.h"

#include <algorithm>

namespace apart {

BlockerRows::BlockerRows(const BlockingTable& table, Scope scope, bool listed) : parts_(table.part_count()), listed_(listed) {
  const size_t cells = table.cell_count();
  if (!listed_) {
    masks_.assign(cells * parts_, Mask());
    for (size_t c = 0; c < cells; ++c)
      for (size_t p = 0; p < parts_; ++p) {
        Mask& m = masks_[c * parts_ + p];
        table.for_each_blocker(p, c, scope, [&](size_t b) {
          if (b != p) m.insert(b);
        });
      }
    return;
  }
  begin_.reserve(cells * parts_ + 1);
  for (size_t c = 0; c < cells; ++c)
    for (size_t p = 0; p < parts_; ++p) {
      begin_.push_back(lists_.size());
      table.for_each_blocker(p, c, scope, [&](size_t b) {
        if (b != p) lists_.push_back(static_cast<uint32_t>(b));
      });
    }
  begin_.push_back(lists_.size());
}

Mask BlockerRows::within(size_t part, size_t cell, const Mask& set) const {
  if (!listed_) return masks_[cell * parts_ + part] & set;
  Mask out;
  for_each(part, cell, [&](size_t b) {
    if (set.has(b)) out.insert(b);
  });
  return out;
}

Mask BlockerRows::of(size_t part, size_t cell) const {
  if (!listed_) return masks_[cell * parts_ + part];
  Mask out;
  for_each(part, cell, [&](size_t b) { out.insert(b); });
  return out;
}

size_t BlockerRows::count(size_t part, size_t cell) const {
  if (!listed_) return masks_[cell * parts_ + part].count();
  return static_cast<size_t>(begin_[cell * parts_ + part + 1] - begin_[cell * parts_ + part]);
}

bool BlockerRows::same_cells(size_t a, size_t b) const {
  if (!listed_)
    return std::equal(masks_.begin() + static_cast<long>(a * parts_), masks_.begin() + static_cast<long>((a + 1) * parts_),
                      masks_.begin() + static_cast<long>(b * parts_));
  for (size_t p = 0; p < parts_; ++p) {
    const uint64_t ia = begin_[a * parts_ + p], na = begin_[a * parts_ + p + 1] - ia;
    const uint64_t ib = begin_[b * parts_ + p], nb = begin_[b * parts_ + p + 1] - ib;
    if (na != nb || !std::equal(lists_.begin() + static_cast<long>(ia), lists_.begin() + static_cast<long>(ia + na), lists_.begin() + static_cast<long>(ib)))
      return false;
  }
  return true;
}

size_t BlockerRows::cell_hash(size_t cell) const {
  size_t h = 0;
  auto mix = [&](size_t v) { h ^= v + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2); };
  for (size_t p = 0; p < parts_; ++p) {
    if (!listed_) {
      mix(masks_[cell * parts_ + p].hash());
      continue;
    }
    size_t row = count(p, cell);
    for_each(p, cell, [&](size_t b) { row = row * 0x100000001B3ULL ^ b; });
    mix(row);
  }
  return h;
}

}  // namespace apart
