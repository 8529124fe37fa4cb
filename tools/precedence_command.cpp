// apart precedence: the graphs between blocking and planning, from the one exact table: the part
// contact graph, a directional blocking graph with its strong components and separable
// subassemblies, the NDBG, Srinivasan's removal influence, AND/OR precedence (and the precedence
// file), Giri's interference matrix. Text, JSON, DOT, and SVG when Graphviz is installed.
#include "commands.h"
#include "option_spelling_stream.h"
#include "pipeline_flags.h"
#include "terminal_report.h"

#include "pipeline/option_schema.h"
#include "pipeline/pipeline.h"
#include "reports/precedence_report.h"

#include "blocking/mesh_table.h"
#include "core/error.h"
#include "core/output_file.h"
#include "precedence/and_or.h"
#include "precedence/dot.h"
#include "precedence/graphs.h"
#include "pipeline/assembly_problem.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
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
  PrecedenceRequest request{o.graph, o.pipeline.input.path, scope, o.scope, std::nullopt, remaining};
  if (o.graph == "dbg") request.cell = pick_cell(*table, o);
  PrecedenceReport built = precedence_report(request, assembly ? &*assembly : nullptr, table.get());
  if (o.graph == "andor" && !o.save.empty()) {
    save_precedence(o.save, *table, scope, fixed, tools, points);
    built.text += "wrote " + o.save + "\n";
  }
  if (built.drawing) emit(o, *built.drawing, built.drawing_title);
  if (o.json) print_json_document(built.json);
  else std::cout << built.text;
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
