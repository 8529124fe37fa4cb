#include "planning/tool_change_bound.h"

#include <algorithm>
#include <map>

namespace apart {
namespace {

constexpr uint8_t kNone = 255;  // no plan of the abstraction from there

// The parts kept: the rarer tools' parts first (fewest of their tool first), then, one at a
// time, the part that blocks those kept most tightly (a blocker alone in a cell counts 1, one of
// k counts 1/k), while there is room. Deterministic: ties go to the lower part.
std::vector<size_t> choose_parts(const Problem& problem) {
  const size_t n = problem.part_count();
  std::map<std::string, size_t> count;
  for (size_t p = 0; p < n; ++p)
    if (!problem.fixed().has(p)) ++count[problem.tools()[p]];
  if (count.empty() || (count.size() == 1 && count.begin()->first == problem.objective().start_tool)) return {};
  const auto most = std::max_element(count.begin(), count.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  std::vector<size_t> seeds;
  for (size_t p = 0; p < n; ++p)
    if (!problem.fixed().has(p) && problem.tools()[p] != most->first) seeds.push_back(p);
  std::stable_sort(seeds.begin(), seeds.end(), [&](size_t a, size_t b) { return count[problem.tools()[a]] < count[problem.tools()[b]]; });
  if (seeds.size() > ToolChangeBound::max_parts) seeds.resize(ToolChangeBound::max_parts);
  std::vector<size_t> kept = seeds;
  Mask in;
  for (size_t p : kept) in.insert(p);
  while (kept.size() < ToolChangeBound::max_parts) {
    std::map<size_t, double> score;
    for (size_t p : kept)
      for (size_t cell : problem.cell_order()) {
        if (problem.blockers_of(p, cell).intersects(problem.fixed())) continue;  // never free
        const double k = static_cast<double>(problem.blocker_count(p, cell));
        problem.for_each_blocker(p, cell, [&](size_t b) {
          if (!in.has(b)) score[b] += 1.0 / k;
        });
      }
    if (score.empty()) break;
    const auto best = std::max_element(score.begin(), score.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    kept.push_back(best->first);
    in.insert(best->first);
  }
  return kept;
}

}  // namespace

ToolChangeBound::ToolChangeBound(const Problem& problem) {
  if (problem.subassemblies()) return;  // a subassembly step takes several parts with the start tool
  parts_ = choose_parts(problem);
  if (parts_.empty()) return;
  const size_t k = parts_.size();
  std::vector<size_t> tool_of(k);
  for (size_t i = 0; i < k; ++i) {
    const std::string& tool = problem.tools()[parts_[i]];
    auto it = std::find(tool_names_.begin(), tool_names_.end(), tool);
    tool_of[i] = static_cast<size_t>(it - tool_names_.begin());
    if (it == tool_names_.end()) tool_names_.push_back(tool);
  }
  const size_t tools = tool_names_.size() + 1;  // the last: any tool outside S
  // Part i of S leaves removed set r where one of its cells has all its S-blockers in r: the
  // minimal such blocker sets, as bits of S.
  std::vector<std::vector<uint32_t>> frees(k);
  uint32_t targets = 0;
  for (size_t i = 0; i < k; ++i) {
    if (problem.targets().has(parts_[i])) targets |= uint32_t(1) << i;
    for (size_t cell : problem.cell_order()) {
      const Mask blockers = problem.blockers_of(parts_[i], cell);
      if (blockers.intersects(problem.fixed())) continue;
      uint32_t bits = 0;
      for (size_t j = 0; j < k; ++j)
        if (blockers.has(parts_[j])) bits |= uint32_t(1) << j;
      frees[i].push_back(bits);
    }
    auto& f = frees[i];
    std::sort(f.begin(), f.end(), [](uint32_t a, uint32_t b) { return std::popcount(a) != std::popcount(b) ? std::popcount(a) < std::popcount(b) : a < b; });
    std::vector<uint32_t> minimal;
    for (uint32_t m : f)
      if (std::none_of(minimal.begin(), minimal.end(), [&](uint32_t s) { return (s & ~m) == 0; })) minimal.push_back(m);
    f = std::move(minimal);
  }
  // Supersets first: a removal only adds bits, so r | bit > r.
  const size_t subsets = size_t(1) << k;
  value_.assign(subsets * tools, kNone);
  std::vector<uint8_t> by_tool(tools);
  for (size_t r = subsets; r-- > 0;) {
    uint8_t* row = &value_[r * tools];
    if ((targets & ~r) == 0) {
      std::fill(row, row + tools, 0);
      continue;
    }
    uint8_t any = kNone;
    std::fill(by_tool.begin(), by_tool.end(), kNone);
    for (size_t i = 0; i < k; ++i) {
      if (r >> i & 1) continue;
      if (std::none_of(frees[i].begin(), frees[i].end(), [&](uint32_t m) { return (m & ~r) == 0; })) continue;
      const uint8_t v = value_[(r | size_t(1) << i) * tools + tool_of[i]];
      any = std::min(any, v);
      by_tool[tool_of[i]] = std::min(by_tool[tool_of[i]], v);
    }
    for (size_t t = 0; t < tools; ++t) row[t] = std::min<uint8_t>(by_tool[t], any == kNone ? kNone : static_cast<uint8_t>(any + 1));
  }
}

size_t ToolChangeBound::tool_index(const std::string& tool) const {
  return static_cast<size_t>(std::find(tool_names_.begin(), tool_names_.end(), tool) - tool_names_.begin());
}

unsigned ToolChangeBound::changes(const Mask& remaining, size_t tool) const {
  if (parts_.empty()) return 0;
  size_t removed = 0;
  for (size_t i = 0; i < parts_.size(); ++i)
    if (!remaining.has(parts_[i])) removed |= size_t(1) << i;
  const uint8_t v = value_[removed * (tool_names_.size() + 1) + tool];
  return v == kNone ? 0 : v;
}

}  // namespace apart
