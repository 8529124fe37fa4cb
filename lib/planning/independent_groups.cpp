#include "planning/independent_groups.h"

#include <map>
#include <numeric>

namespace apart {

std::vector<Mask> independent_groups(const Problem& problem) {
  const size_t n = problem.part_count();
  std::vector<size_t> root(n);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](size_t p) {
    while (root[p] != p) p = root[p] = root[root[p]];
    return p;
  };
  const Mask& fixed = problem.fixed();
  for (size_t c : problem.cell_order())
    for (size_t p = 0; p < n; ++p) {
      if (fixed.has(p)) continue;
      problem.for_each_blocker(p, c, [&](size_t q) {
        if (!fixed.has(q)) root[find(p)] = find(q);
      });
    }
  std::map<size_t, Mask> by_root;
  std::vector<Mask> groups;
  std::vector<size_t> order;  // roots in order of their group's lowest part
  for (size_t p = 0; p < n; ++p) {
    if (fixed.has(p)) continue;
    auto [it, inserted] = by_root.try_emplace(find(p));
    if (inserted) order.push_back(it->first);
    it->second.insert(p);
  }
  for (size_t r : order) groups.push_back(by_root[r]);
  return groups;
}

}  // namespace apart
