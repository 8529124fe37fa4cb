#include "blocking/blocking_table.h"

#include "core/error.h"

#include <unistd.h>

#include <algorithm>
#include <iomanip>
#include <sstream>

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

void BlockingTable::remove_blocker(size_t part, size_t cell, Scope scope, size_t blocker) {
  bits_[static_cast<int>(scope)][(cell * names_.size() + part) * words_ + blocker / 64] &= ~(uint64_t(1) << (blocker % 64));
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

double BlockingTable::bytes_for(size_t parts, size_t cells) {
  const double words = static_cast<double>(std::max<size_t>(1, (parts + 63) / 64));
  return 2.0 * 8.0 * words * static_cast<double>(parts) * static_cast<double>(cells);
}

void require_table_fits(size_t parts, size_t cells, double limit_bytes, const std::string& where) {
  const double need = BlockingTable::bytes_for(parts, cells);
  if (limit_bytes <= 0 || need <= limit_bytes) return;
  auto mib = [](double bytes) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(bytes < 1024.0 * 1024 ? 4 : 0) << bytes / (1024.0 * 1024) << " MiB";
    return out.str();
  };
  throw LimitError(where + ": the blocking table would need about " + mib(need) + " (" + std::to_string(cells) + " cells x " +
                   std::to_string(parts) + " parts), over the memory limit of " + mib(limit_bytes) +
                   ": raise --memory-limit (MiB) or use a finite direction set (--axes, --cube, --directions)");
}

double default_memory_limit_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return 16.0 * 1024 * 1024 * 1024;
  return 0.75 * static_cast<double>(pages) * static_cast<double>(page);
}

namespace {
// The cell's direction is the axis's (same sense), exactly: a single translation along it.
bool along(const DirectionCell& cell, const Vec3& axis) {
  return !cell.two_step() && cross(cell.representative, axis) == Vec3{} && dot(cell.representative, axis) > 0;
}
}  // namespace

void apply_annotations(BlockingTable& table, const Assembly& assembly) {
  for (const Annotation& a : assembly.annotations) {
    if (a.kind != "threaded") continue;
    auto screw = assembly.find(a.first), held = assembly.find(a.second);
    if (!screw || !held) continue;
    for (size_t c = 0; c < table.cell_count(); ++c)
      for (Scope s : {Scope::global, Scope::local}) {
        table.add_blocker(*held, c, s, *screw);
        if (a.axis && along(table.cells()[c], *a.axis)) table.remove_blocker(*screw, c, s, *held);  // unscrewed
      }
  }
}

std::vector<const Annotation*> axes_without_cells(const BlockingTable& table, const Assembly& assembly) {
  std::vector<const Annotation*> out;
  for (const Annotation& a : assembly.annotations)
    if (a.kind == "threaded" && a.axis &&
        std::none_of(table.cells().begin(), table.cells().end(), [&](const DirectionCell& c) { return along(c, *a.axis); }))
      out.push_back(&a);
  return out;
}

}  // namespace apart
