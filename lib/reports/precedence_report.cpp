#include "reports/precedence_report.h"

#include "core/error.h"
#include "geometry/check_assembly.h"
#include "geometry/visibility.h"
#include "planning/json_values.h"
#include "precedence/and_or.h"
#include "reports/report_json.h"

#include <iomanip>
#include <map>
#include <sstream>

namespace apart {
namespace {

std::string set_text(const PartSet& s, const std::vector<std::string>& names) { return to_string(s, names); }
nlohmann::json set_json(const PartSet& s, const std::vector<std::string>& names) {
  nlohmann::json out = nlohmann::json::array();
  for (size_t p = s.find_first(); p != PartSet::npos; p = s.find_next(p)) out.push_back(names[p]);
  return out;
}

}  // namespace

PrecedenceReport precedence_report(const PrecedenceRequest& q, const Assembly* assembly, const BlockingTable* table) {
  const std::vector<std::string>& names = table ? table->part_names() : std::vector<std::string>{};
  const PartSet remaining = q.remaining;
  const Scope scope = q.scope;
  PrecedenceReport report;
  nlohmann::json& out = report.json;
  out = {{"schema", kPrecedenceSchema}, {"file", q.file}, {"graph", q.graph}};
  const int dimension = assembly ? assembly->dimension : 3;
  auto direction_of = [&](nlohmann::json& object, const std::string& name, size_t cell) {
    put_vector(object, name, table->cells()[cell].representative, dimension);
  };
  if (q.graph != "contact" && q.graph != "visibility") out["scope"] = q.scope_name;
  // Every list a graph has is in its document, empty or not.
  const std::map<std::string, std::vector<std::string>> lists = {
      {"dbg", {"arcs", "components", "separable"}}, {"ndbg", {"graphs"}}, {"influence", {"parts"}},
      {"andor", {"parts"}}, {"subassemblies", {"cells"}}, {"visibility", {"hidden"}}};
  if (auto it = lists.find(q.graph); it != lists.end())
    for (const std::string& name : it->second) out[name] = nlohmann::json::array();
  std::ostringstream text;

  if (q.graph == "visibility") {
    if (assembly->dimension != 3) throw_input_error(q.file, 0, "visibility from axis views is for 3D assemblies");
    AxisVisibility v = axis_visibility(*assembly);
    text << "visibility in the six axis views (Giri 2019: a part seen in no view is non-visible):\n";
    std::string hidden;
    for (size_t p = 0; p < assembly->parts.size(); ++p) {
      std::string views;
      nlohmann::json list = nlohmann::json::array();
      for (size_t k = 0; k < kAxisViews.size(); ++k)
        if (v.visible[p][k]) views += std::string(views.empty() ? "" : " ") + kAxisViews[k], list.push_back(kAxisViews[k]);
      text << "  " << assembly->parts[p].name << ": " << (views.empty() ? "hidden" : "seen from " + views) << "\n";
      if (v.hidden(p)) hidden += (hidden.empty() ? "" : ", ") + assembly->parts[p].name, out["hidden"].push_back(assembly->parts[p].name);
      out["views"][assembly->parts[p].name] = list;
    }
    text << "hidden: {" << hidden << "}\n";
  } else if (q.graph == "contact") {
    AssemblyCheck check = check_assembly(*assembly);
    if (!check.overlaps.empty()) throw_input_error(q.file, 0, "parts overlap (see apart inspect): contacts are undefined");
    PartGraph g = contact_graph(*assembly, check);
    text << "part contact graph of " << q.file << ": " << g.arcs.size() << " contacts\n";
    for (const auto& a : g.arcs) {
      text << "  " << g.names[a.from] << " -- " << g.names[a.to] << ": " << a.label << "\n";
    }
    out["contacts"] = nlohmann::json::array();
    for (const Contact& c : check.contacts) out["contacts"].push_back(contact_json(*assembly, c));
    report.drawing = g, report.drawing_title = "part contact graph";
  } else if (q.graph == "dbg") {
    size_t c = *q.cell;
    const Vec3& d = table->cells()[c].representative;
    PartGraph g = directional_blocking_graph(*table, c, remaining, scope);
    text << "directional blocking graph along " << direction_text(d, dimension) << " (" << q.scope_name << "): arc p -> q when p moving hits q\n";
    for (const auto& a : g.arcs) {
      text << "  " << names[a.from] << " -> " << names[a.to] << "\n";
      out["arcs"].push_back({names[a.from], names[a.to]});
    }
    text << "strong components:";
    for (const PartSet& s : blocking_components(*table, c, remaining, scope)) {
      text << " " << set_text(s, names);
      out["components"].push_back(set_json(s, names));
    }
    text << "\nseparable along it:";
    auto sets = separable_subassemblies(*table, c, remaining, scope);
    if (sets.empty()) text << " none";
    for (const PartSet& s : sets) {
      text << " " << set_text(s, names);
      out["separable"].push_back(set_json(s, names));
    }
    text << "\n";
    direction_of(out, "direction", c);
    report.drawing = g, report.drawing_title = "DBG along " + direction_text(d, dimension);
  } else if (q.graph == "ndbg") {
    auto entries = non_directional_blocking_graph(*table, scope);
    text << "NDBG: " << entries.size() << " distinct directional blocking graphs over " << table->cell_count() << " cells\n";
    for (size_t i = 0; i < entries.size(); ++i) {
      size_t arcs = 0;
      for (size_t p = 0; p < names.size(); ++p) arcs += (entries[i].blockers[p] - single_part(names.size(), p)).count();
      text << "  graph " << i + 1 << ": " << arcs << " arcs, " << entries[i].cells.size() << " cells, e.g. "
           << direction_text(table->cells()[entries[i].cells.front()].representative, dimension) << "\n";
      nlohmann::json entry{{"arcs", arcs}, {"cells", entries[i].cells.size()}};
      direction_of(entry, "example", entries[i].cells.front());
      out["graphs"].push_back(entry);
    }
  } else if (q.graph == "influence") {
    std::vector<PartSet> contacts;
    if (assembly) {
      AssemblyCheck check = check_assembly(*assembly);
      contacts = contact_neighbours(*assembly, check);
    }
    SrinivasanAttributes a = srinivasan_attributes(*table, remaining, scope, contacts);
    text << "Srinivasan & Gadh 2000 attributes (" << q.scope_name << " disassemblability):\n";
    for (size_t p = remaining.find_first(); p != PartSet::npos; p = remaining.find_next(p)) {
      text << "  " << names[p] << ": " << (a.disassemblable[p] ? "disassemblable" : "not disassemblable")
           << "; mating adjacents " << set_text(a.mating_adjacents[p], names) << "; removal influence from "
           << set_text(a.removal_influence[p], names) << "\n";
      out["parts"].push_back({{"name", names[p]}, {"disassemblable", a.disassemblable[p]},
                              {"mating_adjacents", set_json(a.mating_adjacents[p], names)},
                              {"removal_influence", set_json(a.removal_influence[p], names)}});
    }
    report.drawing = removal_influence_graph(*table, a, remaining), report.drawing_title = "removal influence graph (i -> j: i is freed by removing j)";
  } else if (q.graph == "andor") {
    auto families = and_or_precedence(*table, scope);
    text << "AND/OR precedence (" << q.scope_name << "): a part is removable once every part of one family is gone\n";
    for (size_t p = 0; p < names.size(); ++p) {
      text << "  " << names[p] << ":";
      nlohmann::json list = nlohmann::json::array();
      for (const BlockerFamily& f : families[p]) {
        text << " after " << set_text(f.blockers, names) << " along " << f.cells.size() << (f.cells.size() == 1 ? " cell" : " cells")
             << " (e.g. " << direction_text(table->cells()[f.cells.front()].representative, dimension) << ");";
        nlohmann::json family{{"after", set_json(f.blockers, names)}, {"cells", f.cells.size()}};
        direction_of(family, "example", f.cells.front());
        list.push_back(family);
      }
      text << "\n";
      out["parts"].push_back({{"name", names[p]}, {"families", list}});
    }
    PartGraph g;  // AND/OR as a graph: part -> each blocker of its first family
    g.names = names;
    for (size_t p = 0; p < names.size(); ++p)
      for (size_t fi = 0; fi < families[p].size(); ++fi)
        for (size_t b = families[p][fi].blockers.find_first(); b != PartSet::npos; b = families[p][fi].blockers.find_next(b))
          g.arcs.push_back({p, b, families[p].size() > 1 ? "or " + std::to_string(fi + 1) : ""});
    report.drawing = g, report.drawing_title = "AND/OR precedence (p -> q: q must go first; arcs with the same 'or' label form one family)";
  } else if (q.graph == "interference") {
    InterferenceMatrix m = interference_matrix(*table, scope);
    text << "interference matrix (Giri 2019, Table 1): 1 where the row's part obstructs the removal along the column\n";
    for (size_t p = 0; p < m.names.size(); ++p) {
      text << m.names[p] << "\n  " << std::string(20, ' ');
      for (const std::string& d : m.directions) text << " " << std::setw(3) << d;
      text << "\n";
      nlohmann::json rows;
      for (size_t q = 0; q < m.names.size(); ++q) {
        if (q == p) continue;
        std::string name = m.names[q].substr(0, 20);
        text << "  " << name << std::string(20 - name.size(), ' ');
        for (int v : m.obstructs[p][q]) text << " " << std::setw(3) << v;
        text << "\n";
        rows[m.names[q]] = m.obstructs[p][q];
      }
      out["matrix"][m.names[p]] = rows;
    }
    out["directions"] = m.directions;
  } else if (q.graph == "subassemblies") {
    text << "separable subassemblies of " << set_text(remaining, names) << " (" << q.scope_name << ", minimal, by cell):\n";
    for (size_t c = 0; c < table->cell_count(); ++c) {
      auto sets = separable_subassemblies(*table, c, remaining, scope);
      if (sets.empty()) continue;
      text << "  along " << direction_text(table->cells()[c].representative, dimension) << ":";
      nlohmann::json list = nlohmann::json::array();
      for (const PartSet& s : sets) text << " " << set_text(s, names), list.push_back(set_json(s, names));
      text << "\n";
      nlohmann::json cell{{"separable", list}};
      direction_of(cell, "direction", c);
      out["cells"].push_back(cell);
    }
    auto split = two_handed_split(*table, remaining, scope);
    text << (split ? "two-handed: " + set_text(split->moving, names) + " leaves along " + direction_text(table->cells()[split->cell].representative, dimension)
                   : std::string("two-handed: no split by one translation (interlocked)"))
         << "\n";
    out["two_handed"] = nullptr;
    if (split) {
      out["two_handed"] = {{"moving", set_json(split->moving, names)}};
      direction_of(out["two_handed"], "direction", split->cell);
    }
  }
  report.text = text.str();
  return report;
}

}  // namespace apart
