#include "planning/interchangeable.h"

#include <algorithm>
#include <map>
#include <tuple>

namespace apart {
namespace {

constexpr size_t none = static_cast<size_t>(-1);

Mask swapped(const Mask& m, size_t p, size_t q) {
  if (m.has(p) == m.has(q)) return m;
  Mask out = m;
  const size_t from = m.has(p) ? p : q, to = from == p ? q : p;
  out.erase(from);
  out.insert(to);
  return out;
}

// What decides where `p` can go: its blockers cell by cell, or its minimal blocker sets (sorted).
std::vector<Mask> blocking_family(const Problem& problem, size_t p, bool per_cell) {
  std::vector<Mask> sets;
  for (size_t c = 0; c < problem.table().cell_count(); ++c) sets.push_back(problem.blockers_of(p, c));
  if (per_cell) return sets;
  std::sort(sets.begin(), sets.end(), [](const Mask& a, const Mask& b) {
    return a.count() != b.count() ? a.count() < b.count() : a < b;
  });
  sets.erase(std::unique(sets.begin(), sets.end()), sets.end());
  std::vector<Mask> minimal;
  for (const Mask& s : sets)
    if (std::none_of(minimal.begin(), minimal.end(), [&](const Mask& m) { return m.subset_of(s); })) minimal.push_back(s);
  std::sort(minimal.begin(), minimal.end());
  return minimal;
}

bool swap_maps(const std::vector<Mask>& from, const std::vector<Mask>& to, size_t p, size_t q, bool per_cell) {
  if (from.size() != to.size()) return false;
  std::vector<Mask> mapped;
  mapped.reserve(from.size());
  for (const Mask& m : from) mapped.push_back(swapped(m, p, q));
  if (!per_cell) std::sort(mapped.begin(), mapped.end());
  return mapped == to;
}

}  // namespace

InterchangeableParts::InterchangeableParts(const Problem& problem) {
  if (problem.subassemblies()) {
    not_applicable_ = "subassembly steps are allowed";
    return;
  }
  const size_t n = problem.part_count();
  const bool per_cell = problem.direction_matters(), costa = problem.objective().kind == ObjectiveKind::costa;
  std::vector<std::vector<Mask>> family(n);
  std::vector<std::vector<size_t>> mentions(n);  // mentions[x]: the movable parts whose family holds x
  for (size_t r = 0; r < n; ++r) {
    if (problem.fixed().has(r)) continue;
    family[r] = blocking_family(problem, r, per_cell);
    Mask all;
    for (const Mask& m : family[r]) all |= m;
    for (size_t x = all.first(); x != Mask::npos; x = all.next(x)) mentions[x].push_back(r);
  }
  // Candidates share everything a swap cannot change; within a bucket, a part joins the first
  // class whose first member it can swap with (classes are closed under composition).
  using Signature = std::tuple<std::string, bool, bool, std::array<double, 3>, std::vector<size_t>, size_t>;
  std::map<Signature, std::vector<std::vector<size_t>>> buckets;
  class_of_.assign(n, none);
  for (size_t p = 0; p < n; ++p) {
    if (problem.fixed().has(p)) continue;
    std::vector<size_t> sizes;
    for (const Mask& m : family[p]) sizes.push_back(m.count());
    Signature key{problem.tools()[p], problem.targets().has(p), problem.fasteners().has(p),
                  costa ? problem.points()[p] : std::array<double, 3>{0, 0, 0}, sizes, mentions[p].size()};
    auto& classes = buckets[key];
    auto swappable = [&](size_t q) {
      if (!swap_maps(family[p], family[q], p, q, per_cell)) return false;
      if (problem.connected_required()) {  // connected states: the swap must keep who touches whom
        const auto& near = problem.neighbours();
        if (swapped(near[p], p, q) != near[q]) return false;
        for (size_t r : parts_of(near[p] | near[q]))
          if (r != p && r != q && swapped(near[r], p, q) != near[r]) return false;
      }
      for (const std::vector<size_t>* list : {&mentions[p], &mentions[q]})
        for (size_t r : *list)
          if (r != p && r != q && !swap_maps(family[r], family[r], p, q, per_cell)) return false;
      return true;
    };
    auto joined = std::find_if(classes.begin(), classes.end(), [&](const std::vector<size_t>& c) { return swappable(c.front()); });
    if (joined != classes.end()) joined->push_back(p);
    else classes.push_back({p});
  }
  for (auto& [key, classes] : buckets)
    for (auto& c : classes)
      if (c.size() > 1) classes_.push_back(std::move(c));
  std::sort(classes_.begin(), classes_.end());
  for (size_t k = 0; k < classes_.size(); ++k)
    for (size_t p : classes_[k]) class_of_[p] = k;
  if (classes_.empty() && costa)
    not_applicable_ = "costa objective: travel depends on where a part is, so parts at different places never swap";
}

size_t InterchangeableParts::parts_in_classes() const {
  size_t count = 0;
  for (const auto& c : classes_) count += c.size();
  return count;
}

bool InterchangeableParts::redundant(const StepChoice& c, const Mask& remaining) const {
  if (classes_.empty() || !c.moving.empty() || class_of_[c.part] == none) return false;
  for (size_t m : classes_[class_of_[c.part]]) {
    if (m == c.part) return false;
    if (remaining.has(m)) return true;  // a lower-numbered one of its kind is still there
  }
  return false;
}

void InterchangeableParts::keep_one_per_class(std::vector<StepChoice>& choices, const Mask& remaining) const {
  if (!classes_.empty()) std::erase_if(choices, [&](const StepChoice& c) { return redundant(c, remaining); });
}

std::string InterchangeableParts::describe(const std::vector<std::string>& names) const {
  std::string out;
  for (const auto& c : classes_) {
    Mask m;
    for (size_t p : c) m.insert(p);
    out += (out.empty() ? "" : ", ") + mask_to_string(m, names);
  }
  return out;
}

}  // namespace apart
