// apart ndbg: the non-directional blocking graph. Direction cells (or a finite direction set),
// each part's free directions, the distinct directional blocking graphs, and whether any
// subassembly can be separated by one translation.
#include "commands.h"
#include "input.h"

#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"
#include "blocking/separation.h"
#include "core/error.h"
#include "model/check_topology.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

namespace apart::cli {
namespace {

struct Options {
  InputOptions input;
  bool json = false, axes = false, cube = false, cad = false;
  std::string directions_file, engine = "auto";
};

std::vector<Vec3> read_directions(const std::string& path, int dimension) {
  std::ifstream in(path);
  if (!in) throw_input_error(path, 0, "cannot open direction file");
  std::vector<Vec3> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::vector<std::string> t;
    for (std::string w; words >> w;) t.push_back(w);
    if (t.empty()) continue;
    if (t.size() != static_cast<size_t>(dimension))
      throw_input_error(path, number, "a direction needs " + std::to_string(dimension) + " numbers");
    Vec3 d{0, 0, 0};
    try {
      for (size_t k = 0; k < t.size(); ++k) d[static_cast<int>(k)] = parse_rational(t[k]);
    } catch (const std::invalid_argument& e) {
      throw_input_error(path, number, e.what());
    }
    if (is_zero(d)) throw_input_error(path, number, "the zero vector is not a direction");
    out.push_back(d);
  }
  if (out.empty()) throw_input_error(path, 0, "no directions in file");
  return out;
}

std::string direction_text(const Vec3& d, int dimension) {
  std::string s = "(" + format_rational(d.x) + ", " + format_rational(d.y);
  if (dimension == 3) s += ", " + format_rational(d.z);
  return s + ")";
}

const char* cell_kind(int dimension, int assembly_dimension, bool continuous = true) {
  if (!continuous) return "direction";
  if (assembly_dimension == 2) return dimension == 0 ? "point" : "arc";
  return dimension == 0 ? "vertex" : dimension == 1 ? "edge" : "face";
}

int run(const Options& o) {
  Assembly assembly = load_input(o.input);
  // Blocking needs closed, manifold, outward solids: refuse others rather than answer wrongly.
  // (Self-intersections and overlaps are what `apart inspect` checks; run it first.)
  Findings defects = check_topology(assembly);
  if (!defects.empty()) {
    std::string list;
    for (const Finding& f : defects) list += "\n  " + f.describe();
    throw_input_error(o.input.path, 0,
                      std::to_string(defects.size()) + " defective solids, blocking needs sound ones (see apart inspect; "
                      "--repair, --exclude):" + list);
  }
  std::vector<Vec3> directions;
  if (o.axes) directions = axis_directions(assembly.dimension);
  if (o.cube) directions = cube_directions(assembly.dimension);
  if (!o.directions_file.empty()) directions = read_directions(o.directions_file, assembly.dimension);
  if (o.cad) {
    if (assembly.candidate_directions.empty())
      throw_input_error(o.input.path, 0, "no candidate directions: give a STEP file or an assembly file with 'directions'");
    directions = assembly.candidate_directions;
  }
  std::string engine = o.engine;
  if (engine == "auto") engine = directions.empty() ? "cones" : "meshes";
  if (engine != "cones" && engine != "meshes")
    throw_input_error(o.input.path, 0, "unknown engine '" + engine + "' (cones or meshes)");
  if (engine == "meshes" && directions.empty())
    throw_input_error(o.input.path, 0, "the mesh engine needs a finite direction set (--axes, --cube or --directions)");
  BlockingTable table = engine == "cones" ? build_cone_table(assembly, directions)
                                          : build_mesh_table(assembly, directions, MeshTableOptions{true});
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
  std::optional<std::pair<size_t, PartSet>> separation;
  for (size_t c = 0; c < table.cell_count() && !separation; ++c)
    if (auto s = separating_subassembly(table, c, everything)) separation = {c, *s};

  nlohmann::json out;
  out["file"] = assembly.source;
  out["engine"] = engine;
  out["continuous"] = table.continuous();
  for (auto [d, n] : by_dimension) out["cells"][cell_kind(d, dim)] = n;
  out["distinct_blocking_graphs"] = graphs.size();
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
    std::cout << "; " << graphs.size() << " distinct directional blocking graphs\n\n";
  }
  for (size_t p = 0; p < table.part_count(); ++p) {
    std::vector<size_t> free = table.removable(p, everything);
    std::vector<size_t> free_local = table.removable(p, everything, Scope::local);
    nlohmann::json part{{"name", table.part_names()[p]}, {"free_cells", free.size()}, {"locally_free_cells", free_local.size()}};
    for (size_t c : free)
      part["free"].push_back({{"cell", cell_kind(table.cells()[c].dimension, dim, table.continuous())},
                              {"direction", direction_text(table.cells()[c].representative, dim)}});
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
    std::string moving = to_string(separation->second, table.part_names());
    std::string along = direction_text(table.cells()[separation->first].representative, dim);
    out["separable"] = {{"moving", moving}, {"direction", along}};
    if (!o.json) std::cout << "\nseparable: " << moving << " can translate away along " << along << "\n";
  } else {
    out["separable"] = nullptr;
    if (!o.json) std::cout << "\nnot separable: no subassembly can be translated away (interlocked)\n";
  }
  if (o.json) std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace

void add_ndbg_command(CLI::App& app) {
  auto* command = app.add_subcommand("ndbg", "exact blocking: direction cells, free directions, blocking graphs");
  static Options o;
  add_input_options(*command, o.input);
  command->add_flag("--json", o.json, "print the result as JSON");
  auto* axes = command->add_flag("--axes", o.axes, "the six axis directions (four in 2D)");
  auto* cube = command->add_flag("--cube", o.cube, "the 26 directions of a cube (eight in 2D)");
  auto* file = command->add_option("--directions", o.directions_file, "a file of directions, one 'x y z' per line");
  auto* cad = command->add_flag("--cad-directions", o.cad,
                                "the model's candidate directions: plane normals, cylinder and cone axes of the STEP "
                                "B-rep (or the assembly file's 'directions')");
  axes->excludes(cube)->excludes(file)->excludes(cad);
  cube->excludes(file)->excludes(cad);
  file->excludes(cad);
  command->add_option("--engine", o.engine, "cones (continuous cells or a direction set) or meshes (direction sets)")
      ->capture_default_str();
  on_run(command, [] { return run(o); });
}

}  // namespace apart::cli
