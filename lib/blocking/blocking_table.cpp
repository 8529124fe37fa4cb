#include "blocking/blocking_table.h"
#include "blocking/table_annotations.h"

#include "core/error.h"

#include <unistd.h>

#include <algorithm>
#include <iomanip>
#include <stdexcept>
#include <sstream>
#include <unordered_map>

namespace apart {

std::string to_string(const PartSet& set, const std::vector<std::string>& names) {
  std::string out = "{";
  for (size_t p = set.find_first(); p != PartSet::npos; p = set.find_next(p)) out += (out.size() > 1 ? ", " : "") + names[p];
  return out + "}";
}

namespace {

uint64_t hash_words(const uint64_t* words, size_t n) {
  uint64_t h = 0x9e3779b97f4a7c15ull;
  for (size_t i = 0; i < n; ++i) {
    uint64_t x = words[i] + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    h ^= x ^ (x >> 31);
  }
  return h;
}

uint64_t hash_indices(const uint32_t* rows, size_t n) {
  uint64_t h = 0x9e3779b97f4a7c15ull;
  for (size_t i = 0; i < n; ++i) h = (h ^ rows[i]) * 0x100000001b3ull, h ^= h >> 29;
  return h;
}

}  // namespace

BlockingTable::BlockingTable(std::vector<std::string> part_names, std::vector<DirectionCell> cells, bool continuous)
    : names_(std::move(part_names)), cells_(std::move(cells)), continuous_(continuous) {
  words_ = std::max<size_t>(1, (names_.size() + 63) / 64);
  graph_rows_ = 2 * names_.size();
  cell_graph_.assign(cells_.size(), 0);
  row_slots_.assign(64, UINT32_MAX);
  store_row(nullptr, 0);  // row 0: no blocker
  graphs_.assign(graph_rows_, 0);
  users_ = {static_cast<uint32_t>(cells_.size())};
  by_hash_.emplace(hash_indices(graphs_.data(), graph_rows_), 0);
}

bool BlockingTable::row_equals(uint32_t r, bool listed, const void* data, size_t size) const {
  const StoredRow& stored = rows_[r];
  if (stored.listed != listed || stored.size != size) return false;
  if (listed) return std::equal(lists_.data() + stored.at, lists_.data() + stored.at + size, static_cast<const uint32_t*>(data));
  return std::equal(dense_.data() + stored.at, dense_.data() + stored.at + size, static_cast<const uint64_t*>(data));
}

uint32_t BlockingTable::store_found(uint64_t h, bool listed, const void* data, size_t size) {
  const size_t mask = row_slots_.size() - 1;
  for (size_t at = h & mask;; at = (at + 1) & mask) {
    const uint32_t r = row_slots_[at];
    if (r == UINT32_MAX) break;
    if (row_hashes_[r] == h && row_equals(r, listed, data, size)) return r;
  }
  const auto r = static_cast<uint32_t>(rows_.size());
  if (listed) {
    const auto* b = static_cast<const uint32_t*>(data);
    rows_.push_back({lists_.size(), static_cast<uint32_t>(size), true});
    lists_.insert(lists_.end(), b, b + size);
  } else {
    const auto* w = static_cast<const uint64_t*>(data);
    rows_.push_back({dense_.size(), static_cast<uint32_t>(size), false});
    dense_.insert(dense_.end(), w, w + size);
  }
  row_hashes_.push_back(h);
  if (2 * row_hashes_.size() > row_slots_.size()) {  // grow: at most half full
    row_slots_.assign(2 * row_slots_.size(), UINT32_MAX);
  } else {
    for (size_t at = h & mask;; at = (at + 1) & mask)
      if (row_slots_[at] == UINT32_MAX) {
        row_slots_[at] = r;
        return r;
      }
  }
  const size_t grown = row_slots_.size() - 1;
  for (uint32_t k = 0; k < row_hashes_.size(); ++k)
    for (size_t at = row_hashes_[k] & grown;; at = (at + 1) & grown)
      if (row_slots_[at] == UINT32_MAX) {
        row_slots_[at] = k;
        break;
      }
  return r;
}

uint32_t BlockingTable::store_row(const uint32_t* blockers, size_t count) {
  if (count < 2 * words_) return store_found(hash_indices(blockers, count) ^ count, true, blockers, count);
  std::vector<uint64_t> words(words_, 0);
  for (size_t k = 0; k < count; ++k) words[blockers[k] / 64] |= uint64_t(1) << (blockers[k] % 64);
  return store_found(hash_words(words.data(), words_), false, words.data(), words_);
}

uint32_t BlockingTable::store_row(const uint64_t* words) {
  size_t count = 0;
  for (size_t w = 0; w < words_; ++w) count += static_cast<size_t>(__builtin_popcountll(words[w]));
  if (count >= 2 * words_) return store_found(hash_words(words, words_), false, words, words_);
  std::vector<uint32_t> blockers;
  blockers.reserve(count);
  for (size_t w = 0; w < words_; ++w)
    for (uint64_t bits = words[w]; bits; bits &= bits - 1) blockers.push_back(static_cast<uint32_t>(w * 64 + static_cast<size_t>(__builtin_ctzll(bits))));
  return store_found(hash_indices(blockers.data(), count) ^ count, true, blockers.data(), count);
}

std::vector<uint32_t> BlockingTable::row_blockers(const StoredRow& r) const {
  std::vector<uint32_t> out;
  if (r.listed) return {lists_.begin() + static_cast<std::ptrdiff_t>(r.at), lists_.begin() + static_cast<std::ptrdiff_t>(r.at + r.size)};
  for (size_t w = 0; w < words_; ++w)
    for (uint64_t bits = dense_[r.at + w]; bits; bits &= bits - 1) out.push_back(static_cast<uint32_t>(w * 64 + static_cast<size_t>(__builtin_ctzll(bits))));
  return out;
}

uint32_t BlockingTable::new_graph() {
  if (!free_.empty()) {
    const uint32_t g = free_.back();
    free_.pop_back();
    return g;
  }
  graphs_.resize(graphs_.size() + graph_rows_, 0);
  users_.push_back(0);
  return static_cast<uint32_t>(users_.size() - 1);
}

uint32_t* BlockingTable::writable(size_t cell) {
  const uint32_t g = cell_graph_[cell];
  if (users_[g] == 1) return graphs_.data() + g * graph_rows_;
  const uint32_t copy = new_graph();
  std::copy_n(graphs_.data() + g * graph_rows_, graph_rows_, graphs_.data() + copy * graph_rows_);
  --users_[g], users_[copy] = 1, cell_graph_[cell] = copy;
  return graphs_.data() + copy * graph_rows_;
}

void BlockingTable::set_cell(size_t cell, const uint64_t* rows) {
  std::vector<uint32_t> indices(graph_rows_);
  for (size_t r = 0; r < graph_rows_; ++r) indices[r] = store_row(rows + r * words_);
  set_cell_rows(cell, indices);
}

void BlockingTable::set_cell(size_t cell, const std::vector<std::vector<uint32_t>>& rows) {
  if (rows.size() != graph_rows_) throw std::invalid_argument("BlockingTable::set_cell: a list for each part and scope");
  std::vector<uint32_t> indices(graph_rows_);
  for (size_t r = 0; r < graph_rows_; ++r) {
    const std::vector<uint32_t>& list = rows[r];
    for (size_t k = 0; k < list.size(); ++k)
      if (list[k] >= names_.size() || (k > 0 && list[k] <= list[k - 1]))
        throw std::invalid_argument("BlockingTable::set_cell: blockers out of order or range");
    indices[r] = store_row(list.data(), list.size());
  }
  set_cell_rows(cell, indices);
}

void BlockingTable::set_cell_rows(size_t cell, const std::vector<uint32_t>& indices) {
  const uint64_t h = hash_indices(indices.data(), graph_rows_);
  uint32_t target = UINT32_MAX;
  for (auto [it, end] = by_hash_.equal_range(h); it != end && target == UINT32_MAX; ++it)
    if (users_[it->second] > 0 && std::equal(indices.begin(), indices.end(), graphs_.data() + it->second * graph_rows_)) target = it->second;
  const uint32_t old = cell_graph_[cell];
  if (target == old) return;
  if (target == UINT32_MAX) {
    target = new_graph();
    std::copy(indices.begin(), indices.end(), graphs_.data() + target * graph_rows_);
    by_hash_.emplace(h, target);
  }
  if (--users_[old] == 0) free_.push_back(old);
  ++users_[target], cell_graph_[cell] = target;
}

bool operator==(const BlockingTable& a, const BlockingTable& b) {
  if (a.names_ != b.names_ || a.cells_ != b.cells_ || a.continuous_ != b.continuous_ || a.incidences_ != b.incidences_) return false;
  for (size_t c = 0; c < a.cells_.size(); ++c)
    for (size_t p = 0; p < a.names_.size(); ++p)
      for (Scope s : {Scope::global, Scope::local}) {
        const BlockingTable::StoredRow& r = a.row(p, c, s);
        const void* data = r.listed ? static_cast<const void*>(a.lists_.data() + r.at) : static_cast<const void*>(a.dense_.data() + r.at);
        if (!b.row_equals(b.graph(c)[static_cast<size_t>(s) * b.names_.size() + p], r.listed, data, r.size)) return false;
      }
  return true;
}

PartSet BlockingTable::blockers(size_t part, size_t cell, Scope scope) const {
  PartSet out(names_.size());
  for_each_blocker(part, cell, scope, [&](size_t b) { out.set(b); });
  return out;
}

size_t BlockingTable::blocker_count(size_t part, size_t cell, Scope scope) const {
  const StoredRow& r = row(part, cell, scope);
  if (r.listed) return r.size;
  size_t count = 0;
  for (size_t w = 0; w < words_; ++w) count += static_cast<size_t>(__builtin_popcountll(dense_[r.at + w]));
  return count;
}

bool BlockingTable::blocks(size_t blocker, size_t part, size_t cell, Scope scope) const {
  const StoredRow& r = row(part, cell, scope);
  if (r.listed) return std::binary_search(lists_.data() + r.at, lists_.data() + r.at + r.size, static_cast<uint32_t>(blocker));
  return dense_[r.at + blocker / 64] >> (blocker % 64) & 1;
}

void BlockingTable::change_row(size_t part, size_t cell, Scope scope, size_t blocker, bool set) {
  std::vector<uint32_t> blockers = row_blockers(row(part, cell, scope));
  const auto at = std::lower_bound(blockers.begin(), blockers.end(), static_cast<uint32_t>(blocker));
  if (set) blockers.insert(at, static_cast<uint32_t>(blocker));
  else blockers.erase(at);
  const uint32_t r = store_row(blockers.data(), blockers.size());
  writable(cell)[static_cast<size_t>(scope) * names_.size() + part] = r;
}

void BlockingTable::add_blocker(size_t part, size_t cell, Scope scope, size_t blocker) {
  if (blocks(blocker, part, cell, scope)) return;  // no copy of a shared graph for nothing
  change_row(part, cell, scope, blocker, true);
}

void BlockingTable::remove_blocker(size_t part, size_t cell, Scope scope, size_t blocker) {
  if (!blocks(blocker, part, cell, scope)) return;
  change_row(part, cell, scope, blocker, false);
}

void BlockingTable::add_blocker_everywhere(size_t part, Scope scope, size_t blocker) {
  const size_t at = static_cast<size_t>(scope) * names_.size() + part;
  std::unordered_map<uint32_t, uint32_t> changed;  // each row changed once
  for (size_t g = 0; g < users_.size(); ++g) {
    if (users_[g] == 0) continue;
    uint32_t& r = graphs_[g * graph_rows_ + at];
    auto [it, added] = changed.emplace(r, 0);
    if (added) {
      std::vector<uint32_t> blockers = row_blockers(rows_[r]);
      const auto where = std::lower_bound(blockers.begin(), blockers.end(), static_cast<uint32_t>(blocker));
      if (where == blockers.end() || *where != blocker) blockers.insert(where, static_cast<uint32_t>(blocker));
      it->second = store_row(blockers.data(), blockers.size());
    }
    r = it->second;
  }
}

bool BlockingTable::blocked_by_any(size_t part, size_t cell, Scope scope, const PartSet& set) const {
  const StoredRow& r = row(part, cell, scope);
  if (r.listed) return std::any_of(lists_.data() + r.at, lists_.data() + r.at + r.size, [&](uint32_t b) { return set.test(b); });
  for (size_t w = 0; w < words_; ++w)
    for (uint64_t bits = dense_[r.at + w]; bits; bits &= bits - 1)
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

double BlockingTable::bytes() const {
  auto held = [](const auto& v) { return static_cast<double>(v.capacity() * sizeof(v[0])); };
  return held(cells_) + held(cell_graph_) + held(users_) + held(graphs_) + held(rows_) + held(dense_) + held(lists_) +
         held(row_hashes_) + held(row_slots_) + static_cast<double>(by_hash_.size()) * 32.0;
}

double BlockingTable::bytes_for(size_t parts, size_t cells, size_t graphs, size_t rows) {
  const double words = static_cast<double>(std::max<size_t>(1, (parts + 63) / 64));
  const double row_count = rows > 0 ? static_cast<double>(rows) : 2.0 * static_cast<double>(parts) * static_cast<double>(graphs);
  // a row: its words, its hash and two slots of the look-up
  return static_cast<double>(cells) * static_cast<double>(sizeof(DirectionCell) + sizeof(uint32_t)) +
         2.0 * 4.0 * static_cast<double>(parts) * static_cast<double>(graphs) + row_count * (8.0 * words + 8.0 + 8.0);
}

void require_table_fits(size_t parts, size_t cells, size_t graphs, double limit_bytes, const std::string& where, size_t rows) {
  const double need = BlockingTable::bytes_for(parts, cells, graphs, rows);
  if (limit_bytes <= 0 || need <= limit_bytes) return;
  auto mib = [](double bytes) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(bytes < 1024.0 * 1024 ? 4 : 0) << bytes / (1024.0 * 1024) << " MiB";
    return out.str();
  };
  throw LimitError(where + ": the blocking table would need about " + mib(need) + " (" + std::to_string(cells) + " cells, " +
                   std::to_string(graphs) + " distinct blocking graphs of " + std::to_string(parts) + " parts" +
                   (rows > 0 ? ", " + std::to_string(rows) + " distinct rows" : "") + "), over the memory limit of " + mib(limit_bytes) +
                   ": raise `memory_limit` (MiB) or use a finite direction set (`directions: axes`, `directions: cube`, `directions: FILE`)");
}

void require_table_fits(const BlockingTable& table, double limit_bytes, const std::string& where) {
  const double held = table.bytes();
  if (limit_bytes <= 0 || held <= limit_bytes) return;
  std::ostringstream out;
  out << where << ": the blocking table holds " << std::fixed << std::setprecision(0) << held / (1024.0 * 1024) << " MiB ("
      << table.cell_count() << " cells, " << table.graph_count() << " distinct blocking graphs of " << table.part_count() << " parts, "
      << table.row_count() << " distinct rows) before it is complete, over the memory limit of " << limit_bytes / (1024.0 * 1024)
      << " MiB: raise `memory_limit` (MiB) or use fewer directions";
  throw LimitError(out.str());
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
    if (!explains_overlap(a)) continue;
    auto first = assembly.find(a.first), second = assembly.find(a.second);
    if (!first || !second) continue;
    if (a.kind == "pass") {  // read as modelling: free of each other everywhere
      for (Scope s : {Scope::global, Scope::local})
        for (size_t c = 0; c < table.cell_count(); ++c) table.remove_blocker(*first, c, s, *second), table.remove_blocker(*second, c, s, *first);
      continue;
    }
    if (a.kind == "clip") {  // springs off: free of what it holds, which stays while it is on
      for (Scope s : {Scope::global, Scope::local}) {
        table.add_blocker_everywhere(*second, s, *first);
        for (size_t c = 0; c < table.cell_count(); ++c) table.remove_blocker(*first, c, s, *second);
      }
      continue;
    }
    const bool fit = a.kind == "fit";
    for (Scope s : {Scope::global, Scope::local}) {
      table.add_blocker_everywhere(*second, s, *first);
      if (fit) table.add_blocker_everywhere(*first, s, *second);
    }
    if (!a.axis) continue;
    for (size_t c = 0; c < table.cell_count(); ++c) {
      if (along(table.cells()[c], *a.axis))  // unscrewed, or slid out of its seat
        for (Scope s : {Scope::global, Scope::local}) table.remove_blocker(*first, c, s, *second);
      if (fit && along(table.cells()[c], Vec3{} - *a.axis))  // the seat slides off the part the same way
        for (Scope s : {Scope::global, Scope::local}) table.remove_blocker(*second, c, s, *first);
    }
  }
}

std::vector<const Annotation*> axes_without_cells(const BlockingTable& table, const Assembly& assembly) {
  std::vector<const Annotation*> out;
  for (const Annotation& a : assembly.annotations)
    if ((a.kind == "threaded" || a.kind == "fit") && a.axis &&
        std::none_of(table.cells().begin(), table.cells().end(), [&](const DirectionCell& c) { return along(c, *a.axis); }))
      out.push_back(&a);
  return out;
}

}  // namespace apart
