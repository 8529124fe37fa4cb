#include "table_input.h"

#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"
#include "blocking/two_step_moves.h"
#include "core/error.h"
#include "model/check_topology.h"

#include <fstream>
#include <sstream>

namespace apart::cli {
namespace {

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

}  // namespace

Vec3 parse_direction_text(const std::string& text, const std::string& where) {
  std::string inner;
  for (char c : text)
    if (c != '(' && c != ')' && c != ' ') inner += c;
  std::istringstream in(inner);
  Vec3 d{0, 0, 0};
  std::string t;
  int k = 0;
  for (; k < 3 && std::getline(in, t, ','); ++k) {
    try {
      d[k] = parse_rational(t);
    } catch (const std::invalid_argument& e) {
      throw_input_error(where, 0, "bad direction '" + text + "': " + e.what());
    }
  }
  if (k != 3 || in.rdbuf()->in_avail() > 0) throw_input_error(where, 0, "a direction needs 'x,y,z', got '" + text + "'");
  if (is_zero(d)) throw_input_error(where, 0, "the zero vector is not a direction");
  return d;
}

void add_table_options(CLI::App& command, TableOptions& o) {
  auto* axes = command.add_flag("--axes", o.axes, "the six axis directions (four in 2D)");
  auto* cube = command.add_flag("--cube", o.cube, "the 26 directions of a cube (eight in 2D)");
  auto* file = command.add_option("--directions", o.directions_file, "a file of directions, one 'x y z' per line");
  auto* cad = command.add_flag("--cad-directions", o.cad,
                               "the model's candidate directions: plane normals, cylinder and cone axes of the STEP "
                               "B-rep (or the assembly file's 'directions')");
  axes->excludes(cube)->excludes(file)->excludes(cad);
  cube->excludes(file)->excludes(cad);
  file->excludes(cad);
  command.add_option("--engine", o.engine, "cones (continuous cells or a direction set) or meshes (direction sets)")
      ->capture_default_str();
  command.add_flag("--two-step", o.two_step, "also two-step moves: a finite move along one direction, then away along another "
                                             "(Giri 2019 rules 1 and 4; needs a direction set)");
}

BlockingTable build_table(const Assembly& assembly, const TableOptions& o, const std::string& path, std::string* engine_used) {
  // Blocking needs closed, manifold, outward solids: refuse others rather than answer wrongly.
  // (Self-intersections and overlaps are what `apart inspect` checks; run it first.)
  Findings defects = check_topology(assembly);
  if (!defects.empty()) {
    std::string list;
    for (const Finding& f : defects) list += "\n  " + f.describe();
    throw_input_error(path, 0,
                      std::to_string(defects.size()) + " defective solids, blocking needs sound ones (see apart inspect; "
                      "--repair, --exclude):" + list);
  }
  std::vector<Vec3> directions = o.directions;
  if (o.axes) directions = axis_directions(assembly.dimension);
  if (o.cube) directions = cube_directions(assembly.dimension);
  if (!o.directions_file.empty()) directions = read_directions(o.directions_file, assembly.dimension);
  if (o.cad) {
    if (assembly.candidate_directions.empty())
      throw_input_error(path, 0, "no candidate directions: give a STEP file or an assembly file with 'directions'");
    directions = assembly.candidate_directions;
  }
  std::string engine = o.engine;
  if (engine == "auto") engine = directions.empty() ? "cones" : "meshes";
  if (engine != "cones" && engine != "meshes") throw_input_error(path, 0, "unknown engine '" + engine + "' (cones or meshes)");
  if (engine == "meshes" && directions.empty())
    throw_input_error(path, 0, "the mesh engine needs a finite direction set (--axes, --cube or --directions)");
  if (engine_used) *engine_used = engine;
  if (o.two_step && (directions.empty() || assembly.dimension != 3))
    throw_input_error(path, 0, "two-step moves need a 3D assembly and a direction set (--axes, --cube, --directions, --cad-directions)");
  BlockingTable table = engine == "cones" ? build_cone_table(assembly, directions) : build_mesh_table(assembly, directions, MeshTableOptions{true});
  return o.two_step ? with_two_step_moves(table, assembly) : table;
}

}  // namespace apart::cli
