#include "blocking/separation.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>

namespace apart {

std::optional<PartSet> separating_subassembly(const BlockingTable& table, size_t cell, const PartSet& remaining,
                                              Scope scope) {
  std::vector<size_t> parts;
  std::vector<int> index(table.part_count(), -1);
  for (size_t p = remaining.find_first(); p != PartSet::npos; p = remaining.find_next(p)) {
    index[p] = static_cast<int>(parts.size());
    parts.push_back(p);
  }
  if (parts.size() < 2) return std::nullopt;
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
  Graph graph(parts.size());
  for (size_t k = 0; k < parts.size(); ++k) {
    PartSet blockers = table.blockers(parts[k], cell, scope) & remaining;
    for (size_t q = blockers.find_first(); q != PartSet::npos; q = blockers.find_next(q))
      boost::add_edge(k, static_cast<size_t>(index[q]), graph);
  }
  std::vector<int> component(parts.size());
  int count = boost::strong_components(graph, boost::make_iterator_property_map(component.begin(), boost::get(boost::vertex_index, graph)));
  if (count < 2) return std::nullopt;
  // A sink component: no edge to another component.
  std::vector<bool> has_exit(static_cast<size_t>(count), false);
  for (auto [e, end] = boost::edges(graph); e != end; ++e) {
    int from = component[boost::source(*e, graph)], to = component[boost::target(*e, graph)];
    if (from != to) has_exit[static_cast<size_t>(from)] = true;
  }
  for (int c = 0; c < count; ++c) {
    if (has_exit[static_cast<size_t>(c)]) continue;
    PartSet moving(table.part_count());
    for (size_t k = 0; k < parts.size(); ++k)
      if (component[k] == c) moving.set(parts[k]);
    return moving;
  }
  return std::nullopt;
}

}  // namespace apart
