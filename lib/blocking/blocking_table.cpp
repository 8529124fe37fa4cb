#include "blocking/blocking_table.h"

#include <algorithm>

namespace apart {

std::string to_string(const PartSet& set, const std::vector<std::string>& names) {
  std::string out = "{";
  for (size_t p = set.find_first(); p != PartSet::npos; p = set.find_next(p)) out += (out.size() > 1 ? ", " : "") + names[p];
  return out + "}";
}

BlockingTable::BlockingTable(std::vector<std::string> part_names, std::vector<DirectionCell> cells, bool continuous)
    : names_(std::move(part_names)), cells_(std::move(cells)), continuous_(continuous) {
  words_ = std::max<size_t>(1, (names_.size() + 63) / 64);
  for (auto& table : bits_) table.assign(cells_.size() * names_.size() * words_, 0);
}

PartSet BlockingTable::blockers(size_t part, size_t cell, Scope scope) const {
  const uint64_t* r = row(part, cell, scope);
  PartSet out(names_.size());
  for (size_t w = 0; w < words_; ++w)
    for (uint64_t bits = r[w]; bits; bits &= bits - 1) out.set(w * 64 + static_cast<size_t>(__builtin_ctzll(bits)));
  return out;
}

bool BlockingTable::blocks(size_t blocker, size_t part, size_t cell, Scope scope) const {
  return row(part, cell, scope)[blocker / 64] >> (blocker % 64) & 1;
}

void BlockingTable::add_blocker(size_t part, size_t cell, Scope scope, size_t blocker) {
  bits_[static_cast<int>(scope)][(cell * names_.size() + part) * words_ + blocker / 64] |= uint64_t(1) << (blocker % 64);
}

bool BlockingTable::blocked_by_any(size_t part, size_t cell, Scope scope, const PartSet& set) const {
  const uint64_t* r = row(part, cell, scope);
  for (size_t w = 0; w < words_; ++w)
    for (uint64_t bits = r[w]; bits; bits &= bits - 1)
      if (set.test(w * 64 + static_cast<size_t>(__builtin_ctzll(bits)))) return true;
  return false;
}

std::vector<size_t> BlockingTable::removable(size_t part, const PartSet& remaining, Scope scope) const {
  std::vector<size_t> free;
  for (size_t c = 0; c < cells_.size(); ++c)
    if (!blocked_by_any(part, c, scope, remaining)) free.push_back(c);
  return free;
}

std::vector<size_t> BlockingTable::separable(const PartSet& subset, const PartSet& remaining, Scope scope) const {
  PartSet rest = remaining - subset;
  std::vector<size_t> free;
  for (size_t c = 0; c < cells_.size(); ++c) {
    bool blocked = false;
    for (size_t p = subset.find_first(); p != PartSet::npos && !blocked; p = subset.find_next(p))
      blocked = blocked_by_any(p, c, scope, rest);
    if (!blocked) free.push_back(c);
  }
  return free;
}

void apply_annotations(BlockingTable& table, const Assembly& assembly) {
  for (const Annotation& a : assembly.annotations) {
    if (a.kind != "threaded") continue;
    auto screw = assembly.find(a.first), held = assembly.find(a.second);
    if (!screw || !held) continue;
    for (size_t c = 0; c < table.cell_count(); ++c)
      for (Scope s : {Scope::global, Scope::local}) table.add_blocker(*held, c, s, *screw);
  }
}

}  // namespace apart
