#include "blocking/table_merge.h"

#include <stdexcept>

namespace apart {

BlockingTable merge_table_parts(const BlockingTable& table, const std::vector<std::vector<size_t>>& groups,
                                std::vector<std::string> names) {
  const size_t old_count = table.part_count(), count = groups.size();
  if (names.size() != count) throw std::invalid_argument("merge_table_parts: a name per group");
  std::vector<size_t> group_of(old_count, count);
  for (size_t k = 0; k < count; ++k)
    for (size_t p : groups[k]) {
      if (p >= old_count || group_of[p] != count) throw std::invalid_argument("merge_table_parts: the groups are no partition");
      group_of[p] = k;
    }
  for (size_t p = 0; p < old_count; ++p)
    if (group_of[p] == count) throw std::invalid_argument("merge_table_parts: the groups are no partition");
  for (const DirectionCell& cell : table.cells())
    if (cell.two_step()) throw std::invalid_argument("merge_table_parts: a two-step cell's path is no union of its members'");
  BlockingTable out(std::move(names), table.cells(), table.continuous());
  out.set_incidences(table.incidences());
  out.set_probes(table.probes());
  const size_t words = out.row_words();
  std::vector<uint64_t> graph(2 * count * words);
  for (size_t c = 0; c < table.cell_count(); ++c) {
    std::fill(graph.begin(), graph.end(), 0);
    for (size_t k = 0; k < count; ++k)
      for (size_t scope = 0; scope < 2; ++scope)
        for (size_t member : groups[k]) {
          const PartSet blockers = table.blockers(member, c, static_cast<Scope>(scope));
          for (size_t b = blockers.find_first(); b != PartSet::npos; b = blockers.find_next(b)) {
            const size_t into = group_of[b];
            if (into != k) graph[(scope * count + k) * words + into / 64] |= uint64_t(1) << (into % 64);
          }
        }
    out.set_cell(c, graph.data());
  }
  return out;
}

}  // namespace apart
