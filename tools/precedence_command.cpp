// apart precedence: the graphs between blocking and planning, from the one exact table: the part
// contact graph, a directional blocking graph with its strong components and separable
// subassemblies, the NDBG, Srinivasan's removal influence, AND/OR precedence (and the precedence
// file), Giri's interference matrix. Text, JSON, DOT, and SVG when Graphviz is installed.
#include "commands.h"
#include "pipeline_flags.h"
#include "terminal_report.h"

#include "pipeline/option_schema.h"
#include "pipeline/pipeline.h"
#include "reports/report_json.h"

#include "blocking/mesh_table.h"
#include "core/error.h"
#include "core/output_file.h"
#include "geometry/visibility.h"
#include "precedence/and_or.h"
#include "precedence/dot.h"
#include "precedence/graphs.h"
#include "pipeline/assembly_problem.h"
#include "planning/json_values.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <set>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace apart::cli {
namespace {

struct Options {
  explicit Options(CLI::App& command) : flags(command, {OptionGroup::input, OptionGroup::table}) {}
  PipelineFlags flags;
  PipelineOptions pipeline;  // filled from the flags when the command runs
  std::string graph, direction, dot, svg, save, scope = "global";
  std::vector<std::string> remaining;
  long cell = -1;
  bool json = false;
  // Options that apply to some graphs only: given with another graph, they are refused (exit 2).
  std::vector<std::pair<CLI::Option*, std::vector<std::string>>> graph_only;
};

std::string joined(const std::vector<std::string>& graphs) {
  std::string text;
  for (size_t i = 0; i < graphs.size(); ++i) text += (i == 0 ? "" : i + 1 == graphs.size() ? " and " : ", ") + graphs[i];
  return text;
}

void check_applicable(const Options& o) {
  for (const auto& [option, graphs] : o.graph_only)
    if (option->count() > 0 && std::find(graphs.begin(), graphs.end(), o.graph) == graphs.end())
      throw CLI::ValidationError(option->get_name(), "does not apply to --graph " + o.graph + ": it is for the " + joined(graphs) +
                                                         (graphs.size() == 1 ? " graph" : " graphs"));
}

std::string set_text(const PartSet& s, const std::vector<std::string>& names) { return to_string(s, names); }
nlohmann::json set_json(const PartSet& s, const std::vector<std::string>& names) {
  nlohmann::json out = nlohmann::json::array();
  for (size_t p = s.find_first(); p != PartSet::npos; p = s.find_next(p)) out.push_back(names[p]);
  return out;
}

Vec3 parse_direction(const Options& o) { return primitive(parse_direction_text(o.direction, "--direction")); }

size_t pick_cell(const BlockingTable& table, const Options& o) {
  if (o.cell >= 0) {
    if (static_cast<size_t>(o.cell) >= table.cell_count())
      throw_input_error(o.pipeline.input.path, 0, "no cell " + std::to_string(o.cell) + " (the table has " + std::to_string(table.cell_count()) + ")");
    return static_cast<size_t>(o.cell);
  }
  if (o.direction.empty()) throw_input_error(o.pipeline.input.path, 0, "--graph dbg needs --direction x,y,z or --cell N");
  Vec3 p = parse_direction(o);
  for (size_t c = 0; c < table.cell_count(); ++c)
    if (table.cells()[c].representative == p) return c;
  throw_input_error(o.pipeline.input.path, 0, "direction " + to_string(p) + " is no cell representative of this table (apart ndbg lists them; "
                                     "--directions FILE builds a table on given directions)");
}

void emit(const Options& o, const PartGraph& graph, const std::string& title) {
  if (!o.dot.empty() || !o.svg.empty()) {
    std::string path = o.dot.empty() ? o.svg + ".dot" : o.dot;
    std::ostringstream out;
    write_dot(out, graph, title);
    write_output_file(path, out.str(), "DOT file");
    if (!o.svg.empty()) {
      const std::string why = render_svg(path, o.svg);
      if (!why.empty()) throw_input_error(o.svg, 0, "cannot render SVG: " + why + (o.dot.empty() ? "" : "; the DOT is in " + path));
      if (o.dot.empty()) std::filesystem::remove(path);
    }
  }
}

int run(Options& o) {
  o.pipeline = o.flags.options();
  const Reporter report = terminal_reporter();
  const std::set<std::string> graphs = {"contact", "dbg", "ndbg", "influence", "andor", "interference", "subassemblies", "visibility"};
  if (!graphs.count(o.graph))
    throw_input_error(o.pipeline.input.path, 0, "unknown graph '" + o.graph + "' (valid: andor, contact, dbg, influence, interference, ndbg, subassemblies, visibility)");
  check_applicable(o);
  PipelineOptions scoped;  // the planning options' scope parser, for this command's --scope
  find_option_by_key("scope")->apply(scoped, {o.scope}, "--scope");
  const Scope scope = scoped.problem.scope;

  std::optional<Assembly> assembly;
  std::shared_ptr<const BlockingTable> table;
  std::vector<std::string> fixed, tools;        // what a saved precedence file keeps of the parts:
  std::vector<std::array<double, 3>> points;     // their tools and reference points (travel costs)
  if (is_precedence_file(o.pipeline.input.path)) {
    if (o.graph == "contact" || o.graph == "interference" || o.graph == "visibility")
      throw_input_error(o.pipeline.input.path, 0, "the " + o.graph + " graph needs geometry, not a precedence file");
    PrecedenceModel m = load_precedence(o.pipeline.input.path);
    table = m.table, fixed = m.fixed, tools = m.tools;
    for (const auto& point : m.points)  // a file without points reads as all zeros: none to write
      if (point != std::array<double, 3>{0, 0, 0}) points = m.points;
  } else {
    assembly = load_input(o.pipeline.input, report);
    for (const Part& p : assembly->parts) {
      if (p.fixed) fixed.push_back(p.name);
      tools.push_back(p.tool);
      points.push_back(reference_point(*assembly, p, ProblemOptions{}.objective.reference));
    }
    if (o.graph == "interference") {
      // Giri 2019's layout is over the six axis directions, x+ x- y+ y- z+ z-.
      TableOptions axes = o.pipeline.table;
      axes.directions = DirectionSet::axes;
      table = std::make_shared<const BlockingTable>(build_table(*assembly, axes, o.pipeline.input.path, report));
    } else if (o.graph != "contact" && o.graph != "visibility") {
      TableOptions options = o.pipeline.table;
      // A DBG along a given direction: a table on that direction alone, unless a set was asked for.
      if (o.graph == "dbg" && !o.direction.empty() && options.directions == DirectionSet::continuous) {
        options.directions = DirectionSet::given;
        options.given = {parse_direction(o)};
      }
      table = std::make_shared<const BlockingTable>(build_table(*assembly, options, o.pipeline.input.path, report));
    }
  }
  const std::vector<std::string>& names = table ? table->part_names() : std::vector<std::string>{};
  PartSet remaining = table ? all_parts(table->part_count()) : PartSet();
  if (table && !o.remaining.empty()) {
    remaining.reset();
    for (const std::string& n : o.remaining) {
      auto it = std::find(names.begin(), names.end(), n);
      if (it == names.end()) throw_input_error(o.pipeline.input.path, 0, "unknown part '" + n + "' in --remaining");
      remaining.set(static_cast<size_t>(it - names.begin()));
    }
  }
  nlohmann::json out{{"schema", kPrecedenceSchema}, {"file", o.pipeline.input.path}, {"graph", o.graph}};
  const int dimension = assembly ? assembly->dimension : 3;
  auto direction_of = [&](nlohmann::json& object, const std::string& name, size_t cell) {
    put_vector(object, name, table->cells()[cell].representative, dimension);
  };
  if (o.graph != "contact" && o.graph != "visibility") out["scope"] = o.scope;
  // Every list a graph has is in its document, empty or not.
  const std::map<std::string, std::vector<std::string>> lists = {
      {"dbg", {"arcs", "components", "separable"}}, {"ndbg", {"graphs"}}, {"influence", {"parts"}},
      {"andor", {"parts"}}, {"subassemblies", {"cells"}}, {"visibility", {"hidden"}}};
  if (auto it = lists.find(o.graph); it != lists.end())
    for (const std::string& name : it->second) out[name] = nlohmann::json::array();
  std::ostringstream text;

  if (o.graph == "visibility") {
    if (assembly->dimension != 3) throw_input_error(o.pipeline.input.path, 0, "visibility from axis views is for 3D assemblies");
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
  } else if (o.graph == "contact") {
    AssemblyCheck check = check_assembly(*assembly);
    if (!check.overlaps.empty()) throw_input_error(o.pipeline.input.path, 0, "parts overlap (see apart inspect): contacts are undefined");
    PartGraph g = contact_graph(*assembly, check);
    text << "part contact graph of " << o.pipeline.input.path << ": " << g.arcs.size() << " contacts\n";
    for (const auto& a : g.arcs) {
      text << "  " << g.names[a.from] << " -- " << g.names[a.to] << ": " << a.label << "\n";
    }
    out["contacts"] = nlohmann::json::array();
    for (const Contact& c : check.contacts) out["contacts"].push_back(contact_json(*assembly, c));
    emit(o, g, "part contact graph");
  } else if (o.graph == "dbg") {
    size_t c = pick_cell(*table, o);
    const Vec3& d = table->cells()[c].representative;
    PartGraph g = directional_blocking_graph(*table, c, remaining, scope);
    text << "directional blocking graph along " << direction_text(d, dimension) << " (" << o.scope << "): arc p -> q when p moving hits q\n";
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
    emit(o, g, "DBG along " + direction_text(d, dimension));
  } else if (o.graph == "ndbg") {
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
  } else if (o.graph == "influence") {
    std::vector<PartSet> contacts;
    if (assembly) {
      AssemblyCheck check = check_assembly(*assembly);
      contacts = contact_neighbours(*assembly, check);
    }
    SrinivasanAttributes a = srinivasan_attributes(*table, remaining, scope, contacts);
    text << "Srinivasan & Gadh 2000 attributes (" << o.scope << " disassemblability):\n";
    for (size_t p = remaining.find_first(); p != PartSet::npos; p = remaining.find_next(p)) {
      text << "  " << names[p] << ": " << (a.disassemblable[p] ? "disassemblable" : "not disassemblable")
           << "; mating adjacents " << set_text(a.mating_adjacents[p], names) << "; removal influence from "
           << set_text(a.removal_influence[p], names) << "\n";
      out["parts"].push_back({{"name", names[p]}, {"disassemblable", a.disassemblable[p]},
                              {"mating_adjacents", set_json(a.mating_adjacents[p], names)},
                              {"removal_influence", set_json(a.removal_influence[p], names)}});
    }
    emit(o, removal_influence_graph(*table, a, remaining), "removal influence graph (i -> j: i is freed by removing j)");
  } else if (o.graph == "andor") {
    auto families = and_or_precedence(*table, scope);
    text << "AND/OR precedence (" << o.scope << "): a part is removable once every part of one family is gone\n";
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
    if (!o.save.empty()) {
      save_precedence(o.save, *table, scope, fixed, tools, points);
      text << "wrote " << o.save << "\n";
    }
    PartGraph g;  // AND/OR as a graph: part -> each blocker of its first family
    g.names = names;
    for (size_t p = 0; p < names.size(); ++p)
      for (size_t fi = 0; fi < families[p].size(); ++fi)
        for (size_t b = families[p][fi].blockers.find_first(); b != PartSet::npos; b = families[p][fi].blockers.find_next(b))
          g.arcs.push_back({p, b, families[p].size() > 1 ? "or " + std::to_string(fi + 1) : ""});
    emit(o, g, "AND/OR precedence (p -> q: q must go first; arcs with the same 'or' label form one family)");
  } else if (o.graph == "interference") {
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
  } else if (o.graph == "subassemblies") {
    text << "separable subassemblies of " << set_text(remaining, names) << " (" << o.scope << ", minimal, by cell):\n";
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
  if (o.json) std::cout << out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  else std::cout << text.str();
  return 0;
}

}  // namespace

void add_precedence_command(CLI::App& app) {
  auto* command = app.add_subcommand("precedence", "graphs for planning: contact, dbg, ndbg, influence, andor, interference, subassemblies, visibility");
  auto options = std::make_shared<Options>(*command);
  Options& o = *options;
  command->add_option("--graph", o.graph, "contact, dbg, ndbg, influence, andor, interference, subassemblies, visibility")->required();
  const std::vector<std::string> drawn = {"contact", "dbg", "influence", "andor"};
  auto only = [&](CLI::Option* option, std::vector<std::string> graphs) {
    option->description(option->get_description() + " [" + joined(graphs) + "]");
    o.graph_only.push_back({option, std::move(graphs)});
  };
  only(command->add_option("--direction", o.direction, "the direction x,y,z (a cell representative)"), {"dbg"});
  only(command->add_option("--cell", o.cell, "the cell by index"), {"dbg"});
  only(command->add_option("--remaining", o.remaining, "the parts still present (default all; comma separated)")->delimiter(','),
       {"dbg", "influence", "subassemblies"});
  only(command->add_option("--scope", o.scope, "global or local blocking")->capture_default_str(),
       {"dbg", "ndbg", "influence", "andor", "interference", "subassemblies"});
  only(command->add_option("--dot", o.dot, "write the graph as Graphviz DOT"), drawn);
  only(command->add_option("--svg", o.svg, "render the graph as SVG (needs Graphviz's dot)"), drawn);
  only(command->add_option("--save-precedence", o.save, "write the precedence file (with the parts' tools and reference points)"),
       {"andor"});
  command->add_flag("--json", o.json, "print the result as JSON");
  on_run(command, [options] { return run(*options); });
}

}  // namespace apart::cli
