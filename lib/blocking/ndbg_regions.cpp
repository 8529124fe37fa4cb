#include "blocking/ndbg_regions.h"

#include "core/union_find.h"

#include <map>

namespace apart {
namespace {

bool same_graph(const BlockingTable& t, size_t a, size_t b) {
  for (size_t p = 0; p < t.part_count(); ++p)
    if (t.blockers(p, a, Scope::global) != t.blockers(p, b, Scope::global)) return false;
  return true;
}

}  // namespace

std::vector<NdbgRegion> ndbg_regions(const BlockingTable& table) {
  if (table.incidences().empty() && table.cell_count() > 1) return {};
  UnionFind sets(table.cell_count());
  for (const CellIncidence& i : table.incidences())
    if (same_graph(table, i.lower, i.higher)) sets.join(i.lower, i.higher);
  std::map<size_t, size_t> region_of_root;
  std::vector<NdbgRegion> regions;
  for (size_t c = 0; c < table.cell_count(); ++c) {
    auto [it, fresh] = region_of_root.emplace(sets.find(c), regions.size());
    if (fresh) regions.push_back({table.cells()[c].dimension, c, {}});
    NdbgRegion& r = regions[it->second];
    r.cells.push_back(c);
    if (table.cells()[c].dimension > r.dimension) r.dimension = table.cells()[c].dimension, r.representative = c;
  }
  return regions;
}

}  // namespace apart
