#include "blocking/blocking_table.h"

namespace apart {

std::string to_string(const PartSet& set, const std::vector<std::string>& names) {
  std::string out = "{";
  for (size_t p = set.find_first(); p != PartSet::npos; p = set.find_next(p)) out += (out.size() > 1 ? ", " : "") + names[p];
  return out + "}";
}

BlockingTable::BlockingTable(std::vector<std::string> part_names, std::vector<DirectionCell> cells, bool continuous)
    : names_(std::move(part_names)), cells_(std::move(cells)), continuous_(continuous) {
  for (auto& table : blockers_) table.assign(cells_.size() * names_.size(), PartSet(names_.size()));
}

const PartSet& BlockingTable::blockers(size_t part, size_t cell, Scope scope) const {
  return blockers_[static_cast<int>(scope)][cell * names_.size() + part];
}

void BlockingTable::add_blocker(size_t part, size_t cell, Scope scope, size_t blocker) {
  blockers_[static_cast<int>(scope)][cell * names_.size() + part].set(blocker);
}

std::vector<size_t> BlockingTable::removable(size_t part, const PartSet& remaining, Scope scope) const {
  std::vector<size_t> free;
  for (size_t c = 0; c < cells_.size(); ++c)
    if (!blockers(part, c, scope).intersects(remaining)) free.push_back(c);
  return free;
}

std::vector<size_t> BlockingTable::separable(const PartSet& subset, const PartSet& remaining, Scope scope) const {
  PartSet rest = remaining - subset;
  std::vector<size_t> free;
  for (size_t c = 0; c < cells_.size(); ++c) {
    bool blocked = false;
    for (size_t p = subset.find_first(); p != PartSet::npos && !blocked; p = subset.find_next(p))
      blocked = blockers(p, c, scope).intersects(rest);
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
