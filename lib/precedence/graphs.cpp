#include "precedence/graphs.h"

#include "blocking/reach_sets.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>

namespace apart {
namespace {

PartSet blockers_in(const BlockingTable& t, size_t p, size_t c, Scope s, const PartSet& remaining) {
  PartSet b = t.blockers(p, c, s) & remaining;
  b.reset(p);
  return b;
}

// Component index per remaining part (-1 for others), by Boost's Tarjan; components renumbered
// in order of their smallest part so the output does not depend on the algorithm's order.
std::vector<int> components_of(const BlockingTable& table, size_t cell, const PartSet& remaining, Scope scope, int& count) {
  const size_t n = table.part_count();
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
  Graph graph(n);
  for (size_t p = remaining.find_first(); p != PartSet::npos; p = remaining.find_next(p)) {
    PartSet b = blockers_in(table, p, cell, scope, remaining);
    for (size_t q = b.find_first(); q != PartSet::npos; q = b.find_next(q)) boost::add_edge(p, q, graph);
  }
  std::vector<int> raw(n);
  boost::strong_components(graph, boost::make_iterator_property_map(raw.begin(), boost::get(boost::vertex_index, graph)));
  std::map<int, int> renumber;
  std::vector<int> out(n, -1);
  for (size_t p = 0; p < n; ++p) {
    if (!remaining.test(p)) continue;
    auto [it, inserted] = renumber.try_emplace(raw[p], static_cast<int>(renumber.size()));
    out[p] = it->second;
  }
  count = static_cast<int>(renumber.size());
  return out;
}

}  // namespace

PartGraph directional_blocking_graph(const BlockingTable& table, size_t cell, const PartSet& remaining, Scope scope) {
  PartGraph g;
  g.names = table.part_names();
  for (size_t p = remaining.find_first(); p != PartSet::npos; p = remaining.find_next(p)) {
    PartSet b = blockers_in(table, p, cell, scope, remaining);
    for (size_t q = b.find_first(); q != PartSet::npos; q = b.find_next(q)) g.arcs.push_back({p, q, ""});
  }
  return g;
}

std::vector<PartSet> blocking_components(const BlockingTable& table, size_t cell, const PartSet& remaining, Scope scope) {
  int count = 0;
  std::vector<int> comp = components_of(table, cell, remaining, scope, count);
  std::vector<PartSet> out(static_cast<size_t>(count), PartSet(table.part_count()));
  for (size_t p = 0; p < comp.size(); ++p)
    if (comp[p] >= 0) out[static_cast<size_t>(comp[p])].set(p);
  return out;
}

std::vector<NdbgEntry> non_directional_blocking_graph(const BlockingTable& table, Scope scope) {
  std::vector<NdbgEntry> out;
  std::map<std::vector<PartSet>, size_t> index;
  for (size_t c = 0; c < table.cell_count(); ++c) {
    std::vector<PartSet> g;
    for (size_t p = 0; p < table.part_count(); ++p) g.push_back(table.blockers(p, c, scope));
    auto [it, inserted] = index.try_emplace(g, out.size());
    if (inserted) out.push_back({g, {}});
    out[it->second].cells.push_back(c);
  }
  return out;
}

std::vector<PartSet> separable_subassemblies(const BlockingTable& table, size_t cell, const PartSet& remaining, Scope scope) {
  // The distinct proper reach sets (blocking/reach_sets.h, the algorithm planning uses too),
  // minimal ones, smallest first (by size, then by smallest part).
  std::vector<PartSet> out;
  for (size_t p = remaining.find_first(); p != PartSet::npos; p = remaining.find_next(p)) {
    const PartSet reach =
        reach_set(single_part(table.part_count(), p), [&](size_t q) { return blockers_in(table, q, cell, scope, remaining); });
    if (reach != remaining && std::find(out.begin(), out.end(), reach) == out.end()) out.push_back(reach);
  }
  // Keep the minimal ones: a closed set containing another closed set is their union's business.
  std::vector<PartSet> minimal;
  for (size_t i : minimal_set_indices(out)) minimal.push_back(out[i]);
  std::sort(minimal.begin(), minimal.end(), [](const PartSet& a, const PartSet& b) {
    return a.count() != b.count() ? a.count() < b.count() : a.find_first() < b.find_first();
  });
  return minimal;
}

std::optional<TwoHandedSplit> two_handed_split(const BlockingTable& table, const PartSet& remaining, Scope scope) {
  for (size_t c = 0; c < table.cell_count(); ++c) {
    auto sets = separable_subassemblies(table, c, remaining, scope);
    if (!sets.empty()) return TwoHandedSplit{c, sets.front()};
  }
  return std::nullopt;
}

PartGraph contact_graph(const Assembly& assembly, const AssemblyCheck& check) {
  PartGraph g;
  g.directed = false;
  for (const Part& p : assembly.parts) g.names.push_back(p.name);
  const std::string unit = assembly.units;
  for (const Contact& c : check.contacts) {
    std::ostringstream label;
    label << to_string(c.kind);
    if (c.kind == ContactKind::face)
      label << " " << std::setprecision(4) << c.measure << " " << unit << (assembly.dimension == 3 ? "^2" : "");
    if (c.kind == ContactKind::edge) label << " " << std::setprecision(4) << c.measure << " " << unit;
    g.arcs.push_back({c.first, c.second, label.str()});
  }
  return g;
}

std::string direction_label(const Vec3& d) {
  const char* axis[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    bool alone = true;
    for (int j = 0; j < 3; ++j) alone = alone && (j == k || d[j] == 0);
    if (alone && d[k] != 0) return std::string(axis[k]) + (d[k] > 0 ? "+" : "-");
  }
  return direction_text(d);
}

InterferenceMatrix interference_matrix(const BlockingTable& table, Scope scope) {
  InterferenceMatrix m;
  m.names = table.part_names();
  for (const DirectionCell& c : table.cells()) m.directions.push_back(direction_label(c.representative));
  const size_t n = table.part_count();
  m.obstructs.assign(n, std::vector<std::vector<int>>(n, std::vector<int>(table.cell_count(), 0)));
  for (size_t p = 0; p < n; ++p)
    for (size_t c = 0; c < table.cell_count(); ++c) {
      const PartSet& b = table.blockers(p, c, scope);
      for (size_t q = b.find_first(); q != PartSet::npos; q = b.find_next(q))
        if (q != p) m.obstructs[p][q][c] = 1;
    }
  return m;
}

std::vector<PartSet> contact_neighbours(const Assembly& assembly, const AssemblyCheck& check) {
  std::vector<PartSet> out(assembly.parts.size(), PartSet(assembly.parts.size()));
  for (const Contact& c : check.contacts) out[c.first].set(c.second), out[c.second].set(c.first);
  return out;
}

std::vector<size_t> accessibility(const BlockingTable& table, size_t part, size_t other, Scope scope) {
  std::vector<size_t> cells;
  for (size_t c = 0; c < table.cell_count(); ++c)
    if (!table.blockers(part, c, scope).test(other)) cells.push_back(c);
  return cells;
}

SrinivasanAttributes srinivasan_attributes(const BlockingTable& table, const PartSet& remaining, Scope scope,
                                           const std::vector<PartSet>& contacts) {
  const size_t n = table.part_count();
  SrinivasanAttributes a;
  a.mating_adjacents.assign(n, PartSet(n));
  a.disassemblable.assign(n, false);
  a.removal_influence.assign(n, PartSet(n));
  auto free_in = [&](size_t p, const PartSet& present) { return !table.removable(p, present, scope).empty(); };
  for (size_t p = remaining.find_first(); p != PartSet::npos; p = remaining.find_next(p)) {
    PartSet ma(n);
    if (p < contacts.size()) ma |= contacts[p];
    for (size_t c = 0; c < table.cell_count(); ++c)  // in contact where they block a single translation
      if (!table.cells()[c].two_step()) ma |= table.blockers(p, c, Scope::local);
    ma.reset(p);
    a.mating_adjacents[p] = ma & remaining;
    a.disassemblable[p] = free_in(p, remaining);
  }
  for (size_t p = remaining.find_first(); p != PartSet::npos; p = remaining.find_next(p)) {
    if (a.disassemblable[p]) continue;
    const PartSet& ma = a.mating_adjacents[p];
    for (size_t j = ma.find_first(); j != PartSet::npos; j = ma.find_next(j)) {
      PartSet without = remaining;
      without.reset(j);
      if (free_in(p, without)) a.removal_influence[p].set(j);
    }
  }
  return a;
}

PartGraph removal_influence_graph(const BlockingTable& table, const SrinivasanAttributes& a, const PartSet& remaining) {
  PartGraph g;
  g.names = table.part_names();
  for (size_t p = remaining.find_first(); p != PartSet::npos; p = remaining.find_next(p))
    for (size_t j = a.removal_influence[p].find_first(); j != PartSet::npos; j = a.removal_influence[p].find_next(j))
      g.arcs.push_back({p, j, "RI"});
  return g;
}

}  // namespace apart
