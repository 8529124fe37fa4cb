// apart ndbg: the non-directional blocking graph. Direction cells (or a finite direction set),
// each part's free directions, the distinct directional blocking graphs, and whether any
// subassembly can be separated by one translation.
#include "commands.h"
#include "pipeline_flags.h"
#include "terminal_report.h"

#include "pipeline/pipeline.h"

#include "blocking/certify.h"
#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"
#include "blocking/ndbg_regions.h"
#include "blocking/separation.h"
#include "blocking/sphere_picture.h"
#include "core/error.h"
#include "core/output_file.h"
#include "model/check_topology.h"

#include <CLI/CLI.hpp>
#include "planning/json_values.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

namespace apart::cli {
namespace {

struct Options {
  explicit Options(CLI::App& command) : flags(command, {OptionGroup::input, OptionGroup::table}) {}
  PipelineFlags flags;
  bool json = false, strict = false;
  std::string svg, part;
};

const char* cell_kind(int dimension, int assembly_dimension, bool continuous = true) {
  if (!continuous) return "direction";
  if (assembly_dimension == 2) return dimension == 0 ? "point" : "arc";
  return dimension == 0 ? "vertex" : dimension == 1 ? "edge" : "face";
}

int run(const Options& o) {
  const Reporter report = terminal_reporter();
  const PipelineOptions options = o.flags.options_with_input_defaults(o.strict, false, report);
  Assembly assembly = load_input(options.input, report);
  Engine engine_used = Engine::automatic;
  BlockingTable table = build_table(assembly, options.table, options.input.path, report, &engine_used);
  const std::string engine = engine_name(engine_used);
  const int dim = assembly.dimension;
  PartSet everything = all_parts(table.part_count());

  std::map<int, size_t> by_dimension;
  for (const DirectionCell& c : table.cells()) by_dimension[c.dimension]++;
  std::set<std::vector<PartSet>> graphs;
  for (size_t c = 0; c < table.cell_count(); ++c) {
    std::vector<PartSet> g;
    for (size_t p = 0; p < table.part_count(); ++p) g.push_back(table.blockers(p, c, Scope::global));
    graphs.insert(g);
  }
  // Every verdict below is certified first (blocking/certify.h): the separation's cell and every
  // free cell listed by the mesh engine at their directions; "no subassembly moves" at the
  // probes (the cube and CAD directions). The mesh engine cannot check itself.
  const SeparationVerdicts verdicts = certified_verdicts(assembly, table, engine_used == Engine::meshes);
  const auto& separation = verdicts.separation;
  const auto& certificate = verdicts.certificate;

  nlohmann::json out;
  out["schema"] = kNdbgSchema;
  out["file"] = assembly.source;
  out["engine"] = engine;
  out["continuous"] = table.continuous();
  for (auto [d, n] : by_dimension) out["cells"][cell_kind(d, dim)] = n;
  out["distinct_blocking_graphs"] = graphs.size();
  // Regions: connected cells with one blocking graph, what the cells' cutting does not change.
  std::vector<NdbgRegion> regions = ndbg_regions(table);
  std::map<int, size_t> regions_by_dimension;
  for (const NdbgRegion& r : regions) regions_by_dimension[r.dimension]++;
  if (!regions.empty() && o.json) {
    // Each distinct graph once (a cube grid's regions have thousands of arcs each: listed per
    // region, 216 cubes gave 2 GB of JSON), per moving part the indices of its blockers.
    nlohmann::json list = nlohmann::json::array(), graph_list = nlohmann::json::array();
    std::map<std::vector<PartSet>, size_t> graph_index;
    for (const NdbgRegion& r : regions) {
      nlohmann::json region{{"dimension", r.dimension}, {"cells", r.cells.size()}};
      put_vector(region, "direction", table.cells()[r.representative].representative, dim);
      std::vector<PartSet> g;
      for (size_t p = 0; p < table.part_count(); ++p) g.push_back(table.blockers(p, r.representative, Scope::global));
      auto [it, added] = graph_index.emplace(g, graph_list.size());
      if (added) {
        nlohmann::json blockers = nlohmann::json::array();
        for (const PartSet& b : g) {
          nlohmann::json of = nlohmann::json::array();
          for (size_t q = b.find_first(); q != PartSet::npos; q = b.find_next(q)) of.push_back(q);
          blockers.push_back(std::move(of));
        }
        graph_list.push_back(std::move(blockers));
      }
      region["graph"] = it->second;
      list.push_back(std::move(region));
    }
    out["regions"]["count"] = regions.size();
    for (auto [d, n] : regions_by_dimension) out["regions"][cell_kind(d, dim)] = n;
    out["regions"]["list"] = std::move(list);
    out["regions"]["graphs"] = std::move(graph_list);
  }
  if (!o.json) {
    std::cout << "assembly " << assembly.source << ": " << table.part_count() << " parts, engine " << engine << ", ";
    if (table.continuous()) {
      std::cout << "cells:";
      for (auto [d, n] : by_dimension) {
        std::string kind = cell_kind(d, dim);
        std::cout << " " << n << " " << (n == 1 ? kind : kind == "vertex" ? "vertices" : kind + "s");
      }
    } else {
      std::cout << table.cell_count() << " directions";
    }
    std::cout << "; " << graphs.size() << " distinct directional blocking graphs";
    if (!regions.empty()) {
      std::cout << "; " << regions.size() << " NDBG regions (";
      const char* sep = "";
      for (auto it = regions_by_dimension.rbegin(); it != regions_by_dimension.rend(); ++it, sep = ", ")
        std::cout << sep << it->second << " of dimension " << it->first;
      std::cout << ")";
    }
    std::cout << "\n\n";
  }
  for (size_t p = 0; p < table.part_count(); ++p) {
    const std::vector<size_t>& free = verdicts.free_cells[p];
    std::vector<size_t> free_local = table.removable(p, everything, Scope::local);
    nlohmann::json part{{"name", table.part_names()[p]}, {"free_cells", free.size()}, {"locally_free_cells", free_local.size()}};
    part["free"] = nlohmann::json::array();
    for (size_t c : free) {
      nlohmann::json cell{{"index", c}, {"cell", cell_kind(table.cells()[c].dimension, dim, table.continuous())}};
      put_vector(cell, "direction", table.cells()[c].representative, dim);
      part["free"].push_back(cell);
    }
    out["parts"].push_back(part);
    if (o.json) continue;
    std::cout << table.part_names()[p] << ": ";
    if (free.empty()) std::cout << "blocked in every direction";
    else std::cout << "free in " << free.size() << " of " << table.cell_count() << (table.continuous() ? " cells" : " directions");
    std::cout << " (locally free in " << free_local.size() << ")\n";
    for (size_t c : free) {
      const DirectionCell& cell = table.cells()[c];
      std::cout << "  " << cell_kind(cell.dimension, dim, table.continuous()) << " " << direction_text(cell.representative, dim)
                << (cell.dimension == 2 ? "  (a representative inside the face)" : "") << "\n";
    }
  }
  if (separation) {
    // Moving a set along d is moving the rest along -d: name the side without fixed parts.
    PartSet fixed(table.part_count());
    for (size_t p = 0; p < assembly.parts.size(); ++p)
      if (assembly.parts[p].fixed) fixed.set(p);
    PartSet set = separation->second;
    Vec3 d = table.cells()[separation->first].representative;
    if (set.intersects(fixed) && !(everything - set).intersects(fixed)) set = everything - set, d = Rational(-1) * d;
    std::string moving = to_string(set, table.part_names());
    std::string along = direction_text(d, dim);
    nlohmann::json moving_parts = nlohmann::json::array();
    for (size_t p = set.find_first(); p != PartSet::npos; p = set.find_next(p)) moving_parts.push_back(table.part_names()[p]);
    out["separable"] = {{"moving", moving_parts}};
    put_vector(out["separable"], "direction", d, dim);
    if (!o.json) std::cout << "\nseparable: " << moving << " can translate away along " << along << "\n";
  } else {
    out["separable"] = nullptr;
    if (!o.json)
      std::cout << "\nnot separable: no subassembly can be translated away in any of " << table.cell_count()
                << (table.continuous() ? " cells" : " directions") << " (interlocked)\n";
  }
  if (certificate) {
    out["certificate"] = {{"engine", "meshes"}, {"cells", certificate->cells}, {"probes", certificate->probes}};
    if (!o.json) {
      std::cout << "certified: the mesh engine gives the same blocking graphs at the " << certificate->cells << " cell"
                << (certificate->cells == 1 ? "" : "s") << " these answers rest on";
      if (certificate->probes) std::cout << " and at " << certificate->probes << " cube and CAD directions, where no subassembly moves either";
      std::cout << "\n";
    }
  }
  if (!o.svg.empty()) {
    if (o.part.empty()) throw_input_error(options.input.path, 0, "--svg draws one part's directions: give --part NAME");
    auto p = std::find(table.part_names().begin(), table.part_names().end(), o.part);
    if (p == table.part_names().end()) throw_input_error(options.input.path, 0, "unknown part '" + o.part + "'");
    std::ostringstream svg;
    write_sphere_svg(svg, table, static_cast<size_t>(p - table.part_names().begin()), everything, Scope::global,
                     o.part + " in " + assembly.source);
    write_output_file(o.svg, svg.str(), "picture");
  }
  if (o.json) std::cout << out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  return 0;
}

}  // namespace

void add_ndbg_command(CLI::App& app) {
  auto* command = app.add_subcommand("ndbg", "exact blocking: direction cells, free directions, blocking graphs");
  auto o = std::make_shared<Options>(*command);
  command->add_flag("--json", o->json, "print the result as JSON");
  command->add_flag("--strict", o->strict,
                    "no defaults fitted to the input (a bare STEP file otherwise gets joints inferred, every repair, a clearance "
                    "from its chord error and the CAD and cube directions)");
  command->add_option("--svg", o->svg, "draw one part's free directions on the Gaussian sphere (with --part)");
  command->add_option("--part", o->part, "the part drawn by --svg [--svg]")->needs("--svg");
  on_run(command, [o] { return run(*o); });
}

}  // namespace apart::cli
