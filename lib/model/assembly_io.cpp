#include "model/assembly_io.h"

#include "model/step_code_page.h"

#include "core/error.h"
#include "core/escape.h"
#include "core/input_file.h"
#include "core/output_file.h"
#include "model/mesh_io.h"
#include "model/strict_yaml.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <fstream>
#include <set>

namespace fs = std::filesystem;

namespace apart {
namespace {

class Reader {
 public:
  Reader(std::string path, const Reporter& report) : path_(std::move(path)), dir_(fs::path(path_).parent_path()), report_(report) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    throw_input_error(path_, at.Mark().line >= 0 ? at.Mark().line + 1 : 0, what);
  }

  void allow_keys(const YAML::Node& map, std::initializer_list<const char*> keys, const std::string& context) const {
    if (!map.IsMap()) fail(map, context + " must be a mapping");
    std::set<std::string> seen;
    for (const auto& entry : map) {
      if (!entry.first.IsScalar()) fail(entry.first, "a key in " + context + " must be a plain name");
      std::string key = entry.first.as<std::string>();
      // YAML forbids it and yaml-cpp would keep the first silently: say so instead.
      if (!seen.insert(key).second) fail(entry.first, "duplicate key '" + key + "' in " + context);
      bool known = false;
      for (const char* k : keys) known = known || key == k;
      if (!known) {
        std::string list;
        for (const char* k : keys) list += std::string(list.empty() ? "" : ", ") + k;
        fail(entry.first, "unknown key '" + key + "' in " + context + " (expected one of: " + list + ")");
      }
    }
  }

  Rational number(const YAML::Node& node) const {
    if (!node.IsScalar()) fail(node, "expected a number");
    try {
      return parse_rational(node.Scalar());
    } catch (const std::invalid_argument& e) {
      fail(node, e.what());
    }
  }

  std::string text(const YAML::Node& node) const {
    if (!node.IsScalar()) fail(node, "expected a text value");
    if (const size_t at = invalid_utf8_at(node.Scalar()); at != std::string::npos)
      fail(node, "text is not UTF-8 (byte " + std::to_string(at + 1) + " of it)");
    return node.Scalar();
  }

  bool boolean(const YAML::Node& node) const {
    if (!node.IsScalar() || (node.Scalar() != "true" && node.Scalar() != "false"))
      fail(node, "expected true or false");
    return node.Scalar() == "true";
  }

  std::vector<Rational> numbers(const YAML::Node& node, size_t count, const std::string& what) const {
    if (!node.IsSequence() || node.size() != count)
      fail(node, what + " must be a list of " + std::to_string(count) + " numbers");
    std::vector<Rational> out;
    for (const auto& v : node) out.push_back(number(v));
    return out;
  }

  Vec3 point3(const YAML::Node& node) const {
    auto v = numbers(node, 3, "a 3D point");
    return {v[0], v[1], v[2]};
  }
  Vec2 point2(const YAML::Node& node) const {
    auto v = numbers(node, 2, "a 2D point");
    return {v[0], v[1]};
  }

  TriangleMesh mesh(const YAML::Node& node) const {
    if (node.IsScalar()) {
      fs::path file = fs::path(node.Scalar());
      if (file.is_relative()) file = dir_ / file;
      if (!fs::exists(file)) fail(node, "mesh file not found: " + file.string());
      try {
        return read_mesh_file(file.string(), report_);
      } catch (const InputError& e) {
        fail(node, e.what());  // where the assembly names the file, then what is wrong in it
      }
    }
    allow_keys(node, {"vertices", "faces"}, "inline mesh");
    if (!node["vertices"] || !node["faces"]) fail(node, "inline mesh needs vertices and faces");
    TriangleMesh mesh;
    for (const auto& p : node["vertices"]) mesh.vertices.push_back(point3(p));
    for (const auto& f : node["faces"]) {
      if (!f.IsSequence() || f.size() < 3) fail(f, "a face is a list of at least 3 vertex indices");
      std::vector<uint32_t> face;
      for (const auto& i : f) {
        Rational index = number(i);
        if (index < 0 || index.get_den() != 1 || index >= Rational(mesh.vertices.size()))
          fail(i, "face index " + i.Scalar() + " out of range (" + std::to_string(mesh.vertices.size()) + " vertices)");
        face.push_back(static_cast<uint32_t>(index.get_num().get_ui()));
      }
      if (!triangulate_face(mesh.vertices, face, mesh.triangles)) {
        if (face.size() == 3) mesh.triangles.push_back({face[0], face[1], face[2]});
        else fail(f, "face is not a planar simple polygon");
      }
    }
    if (mesh.triangles.empty()) fail(node, "inline mesh has no faces: no solid");
    weld_equal_vertices(mesh);
    return mesh;
  }

  TriangleMesh box(const YAML::Node& node) const {
    if (!node.IsSequence() || node.size() != 2) fail(node, "box is [[xmin, ymin, zmin], [xmax, ymax, zmax]]");
    Vec3 lo = point3(node[0]), hi = point3(node[1]);
    if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)) fail(node, "box needs min < max in every coordinate");
    return box_mesh(lo, hi);
  }

  Polygon2 polygon(const YAML::Node& node) const {
    if (!node.IsSequence() || node.size() < 3) fail(node, "polygon is a list of at least 3 [x, y] points");
    Polygon2 polygon;
    for (const auto& p : node) polygon.vertices.push_back(point2(p));
    return polygon;
  }

  Polygon2 rectangle(const YAML::Node& node) const {
    if (!node.IsSequence() || node.size() != 2) fail(node, "rectangle is [[xmin, ymin], [xmax, ymax]]");
    Vec2 lo = point2(node[0]), hi = point2(node[1]);
    if (!(lo.x < hi.x && lo.y < hi.y)) fail(node, "rectangle needs min < max in both coordinates");
    return Polygon2{{lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}};
  }

  // One solid spec: {mesh: ...} or {box: ...} (3D); {polygon: ...} or {rectangle: ...} (2D).
  void solid(const YAML::Node& node, int dimension, Part& part) const {
    if (dimension == 3) {
      allow_keys(node, {"mesh", "box"}, "solid");
      if (node["mesh"]) part.solids.push_back(mesh(node["mesh"]));
      else if (node["box"]) part.solids.push_back(box(node["box"]));
      else fail(node, "a solid needs mesh or box");
    } else {
      allow_keys(node, {"polygon", "rectangle"}, "solid");
      if (node["polygon"]) part.polygons.push_back(polygon(node["polygon"]));
      else if (node["rectangle"]) part.polygons.push_back(rectangle(node["rectangle"]));
      else fail(node, "a 2D solid needs polygon or rectangle");
    }
  }

  Mat3 rotation(const YAML::Node& node, int dimension) const {
    allow_keys(node, {"matrix", "quaternion", "axis", "quarter_turns"}, "rotation");
    // One way to give a rotation: two would need an order nobody wrote down.
    const int forms = (node["matrix"] ? 1 : 0) + (node["quaternion"] ? 1 : 0) + (node["quarter_turns"] ? 1 : 0);
    if (forms > 1) fail(node, "a rotation is one of matrix, quaternion or quarter_turns, not several");
    if (node["axis"] && !node["quarter_turns"]) fail(node["axis"], "axis belongs to quarter_turns");
    Mat3 r = Mat3::identity();
    if (node["matrix"]) {
      const YAML::Node& m = node["matrix"];
      size_t n = static_cast<size_t>(dimension);
      if (!m.IsSequence() || m.size() != n) fail(m, "rotation matrix must have " + std::to_string(n) + " rows");
      for (size_t i = 0; i < n; ++i) {
        auto row = numbers(m[i], n, "a matrix row");
        for (size_t j = 0; j < n; ++j) r.m[i][j] = row[j];
      }
      if (!is_rotation(r)) fail(m, "matrix is not a rotation (needs R^T R = I and det R = 1, exactly)");
    } else if (node["quaternion"]) {
      if (dimension != 3) fail(node, "quaternion rotations are for 3D assemblies");
      auto q = numbers(node["quaternion"], 4, "quaternion [w, x, y, z]");
      Rational w = q[0], x = q[1], y = q[2], z = q[3];
      Rational n = w * w + x * x + y * y + z * z;
      if (n == 0) fail(node["quaternion"], "quaternion must not be zero");
      // Rotation of q/|q|, exact: every entry is a quadratic form in q divided by |q|^2.
      r.m = {{{(w * w + x * x - y * y - z * z) / n, 2 * (x * y - w * z) / n, 2 * (x * z + w * y) / n},
              {2 * (x * y + w * z) / n, (w * w - x * x + y * y - z * z) / n, 2 * (y * z - w * x) / n},
              {2 * (x * z - w * y) / n, 2 * (y * z + w * x) / n, (w * w - x * x - y * y + z * z) / n}}};
    } else if (node["quarter_turns"]) {
      Rational k = number(node["quarter_turns"]);
      if (k.get_den() != 1) fail(node["quarter_turns"], "quarter_turns must be an integer");
      std::string axis = node["axis"] ? text(node["axis"]) : "z";
      if (dimension == 2 && axis != "z") fail(node["axis"], "2D rotations turn about z");
      int a = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : -1;
      if (a < 0) fail(node["axis"], "axis must be x, y or z");
      mpz_class residue = k.get_num() % 4;  // any size of integer: only its residue matters
      if (residue < 0) residue += 4;
      const long turns = residue.get_si();
      Mat3 quarter = Mat3::identity();
      int u = (a + 1) % 3, v = (a + 2) % 3;  // u -> v -> -u
      quarter.m[u][u] = 0, quarter.m[v][v] = 0, quarter.m[v][u] = 1, quarter.m[u][v] = -1;
      for (long i = 0; i < turns; ++i) r = quarter * r;
    } else {
      fail(node, "rotation needs matrix, quaternion or quarter_turns");
    }
    return r;
  }

  Placement placement(const YAML::Node& node, int dimension) const {
    allow_keys(node, {"translation", "rotation"}, "placement");
    Placement p;
    if (node["translation"]) {
      auto t = numbers(node["translation"], static_cast<size_t>(dimension), "translation");
      p.translation = {t[0], t[1], dimension == 3 ? t[2] : Rational(0)};
    }
    if (node["rotation"]) p.rotation = rotation(node["rotation"], dimension);
    return p;
  }

  Part part(const YAML::Node& node, int dimension) const {
    allow_keys(node,
               {"name", "mesh", "box", "solids", "pieces", "polygon", "rectangle", "polygons", "placement", "tool",
                "fixed", "fastener"},
               "part");
    Part part;
    part.line = node.Mark().line + 1;
    if (!node["name"]) fail(node, "part without a name");
    part.name = text(node["name"]);
    if (part.name.empty()) fail(node["name"], "part name must not be empty");
    const char* geometry_keys_3d[] = {"mesh", "box", "solids", "pieces"};
    const char* geometry_keys_2d[] = {"polygon", "rectangle", "polygons", "pieces"};
    int given = 0;
    for (const char* k : dimension == 3 ? geometry_keys_3d : geometry_keys_2d) given += node[k] ? 1 : 0;
    for (const char* k : dimension == 3 ? geometry_keys_2d : geometry_keys_3d)
      if (node[k] && std::string(k) != "pieces")
        fail(node[k], "'" + std::string(k) + "' does not fit a " + std::to_string(dimension) + "D assembly");
    if (given != 1) fail(node, "part '" + part.name + "' needs exactly one geometry (" +
                                   (dimension == 3 ? "mesh, box, solids or pieces" : "polygon, rectangle, polygons or pieces") + ")");
    if (node["mesh"]) part.solids.push_back(mesh(node["mesh"]));
    if (node["box"]) part.solids.push_back(box(node["box"]));
    if (node["polygon"]) part.polygons.push_back(polygon(node["polygon"]));
    if (node["rectangle"]) part.polygons.push_back(rectangle(node["rectangle"]));
    for (const char* list : {"solids", "pieces", "polygons"}) {
      if (!node[list]) continue;
      if (!node[list].IsSequence() || node[list].size() == 0) fail(node[list], std::string(list) + " must be a non-empty list");
      for (const auto& s : node[list]) {
        if (std::string(list) == "polygons") part.polygons.push_back(polygon(s));
        else solid(s, dimension, part);
      }
    }
    part.convex_pieces = static_cast<bool>(node["pieces"]);
    if (node["placement"]) part.placement = placement(node["placement"], dimension);
    if (node["tool"]) part.tool = text(node["tool"]);
    if (node["fixed"]) part.fixed = boolean(node["fixed"]);
    if (node["fastener"]) part.fastener = text(node["fastener"]);
    return part;
  }

  Assembly assembly(const YAML::Node& root) const {
    allow_keys(root, {"units", "dimension", "parts", "annotations", "clearance", "repair", "directions", "targets", "description"},
               "assembly");
    Assembly a;
    a.source = path_;
    if (!root["units"]) fail(root, "the assembly must declare its units (mm, cm, m, in, ft, um)");
    a.units = text(root["units"]);
    if (!metres_per_unit(a.units)) fail(root["units"], "unknown units '" + a.units + "' (mm, cm, m, in, ft, um)");
    if (root["dimension"]) {
      Rational d = number(root["dimension"]);
      if (d != 2 && d != 3) fail(root["dimension"], "dimension must be 2 or 3");
      a.dimension = static_cast<int>(d.get_num().get_si());
    }
    shared_keys(root, a);
    if (!root["parts"] || !root["parts"].IsSequence() || root["parts"].size() == 0)
      fail(root, "the assembly needs a non-empty list 'parts'");
    std::set<std::string> names;
    a.parts.reserve(root["parts"].size());  // a Part is copied, not moved, when the vector grows
    for (const auto& p : root["parts"]) {
      a.parts.push_back(part(p, a.dimension));
      if (!names.insert(a.parts.back().name).second) fail(p["name"], "duplicate part name '" + a.parts.back().name + "'");
    }
    annotations(root, a, names);
    return a;
  }

  // An assembly file over a STEP file's geometry: its keys applied to the imported parts.
  void annotate_step(const YAML::Node& root, Assembly& a) const {
    allow_keys(root,
               {"step", "deflection", "angular", "codepage", "exclude", "joints", "drop_joints", "keep_together", "parts", "annotations", "clearance",
                "repair", "directions", "targets", "description"},
               "assembly over a STEP file");
    if (root["directions"]) a.candidate_directions.clear();  // the file's set replaces the STEP's axes and normals
    shared_keys(root, a);
    std::set<std::string> names;
    for (const Part& p : a.parts) names.insert(p.name);
    auto unknown = [&](const YAML::Node& at, const std::string& name) {
      std::string some;
      size_t listed = 0;
      for (const Part& p : a.parts)
        if (listed++ < 6) some += (some.empty() ? "" : ", ") + p.name;
      fail(at, "no part '" + name + "' in " + a.source + " (its " + std::to_string(a.parts.size()) + " parts: " + some +
                   (a.parts.size() > 6 ? ", ...; apart inspect lists them all" : "") + "; is the file for another STEP?)");
    };
    if (YAML::Node drops = root["drop_joints"]) {
      if (!drops.IsSequence()) fail(drops, "drop_joints is a list of part pairs, [screw, part], of inferred joints to leave out");
      for (const auto& pair : drops) {
        if (!pair.IsSequence() || pair.size() != 2) fail(pair, "each entry of drop_joints is a pair of part names, [screw, part]");
        for (const auto& n : pair)
          if (!names.count(text(n))) unknown(n, text(n));
        a.dropped_joints.push_back({text(pair[0]), text(pair[1]), pair.Mark().line + 1});
      }
    }
    if (YAML::Node extra = root["parts"]) {
      if (!extra.IsMap()) fail(extra, "parts over a STEP file map its part names to part keys (tool, fixed, fastener)");
      std::set<std::string> seen;
      for (const auto& kv : extra) {
        const std::string name = text(kv.first);
        if (!seen.insert(name).second) fail(kv.first, "duplicate key '" + name + "' in parts");
        auto it = std::find_if(a.parts.begin(), a.parts.end(), [&](const Part& p) { return p.name == name; });
        if (it == a.parts.end()) unknown(kv.first, name);
        if (!kv.second.IsMap()) fail(kv.second, "part '" + name + "' needs a mapping (tool, fixed, fastener)");
        allow_keys(kv.second, {"tool", "fixed", "fastener"}, "part over a STEP file");
        if (kv.second["tool"]) it->tool = text(kv.second["tool"]);
        if (kv.second["fixed"]) it->fixed = boolean(kv.second["fixed"]);
        if (kv.second["fastener"]) it->fastener = text(kv.second["fastener"]);
      }
    }
    if (YAML::Node exclude = root["exclude"]) {
      if (!exclude.IsSequence()) fail(exclude, "exclude is a list of part names");
      for (const auto& n : exclude)
        if (!names.count(text(n))) unknown(n, text(n));
    }
    annotations(root, a, names);
  }

  GeneratedGeometry generated(const YAML::Node& root) const {
    allow_keys(root, {"generate"}, "a generated assembly file");
    const YAML::Node& g = root["generate"];
    if (!g.IsMap() || !g["family"]) fail(g, "generate needs a 'family' and its parameters");
    GeneratedGeometry out;
    for (const auto& kv : g) {
      const std::string key = text(kv.first);
      if (key == "family") out.family = text(kv.second);
      else out.params[key] = text(kv.second);
    }
    return out;
  }

  StepGeometry step_geometry(const YAML::Node& root) const {
    StepGeometry g;
    g.file = (dir_ / text(root["step"])).lexically_normal().string();
    if (!fs::exists(g.file)) fail(root["step"], "STEP file not found: " + g.file);
    auto tolerance = [&](const char* key) -> std::optional<double> {
      if (!root[key]) return std::nullopt;
      const double v = to_double(number(root[key]));
      if (!(v > 0)) fail(root[key], std::string(key) + " must be positive");
      return v;
    };
    g.deflection = tolerance("deflection");
    g.angular = tolerance("angular");
    if (root["codepage"]) {
      g.codepage = text(root["codepage"]);
      if (!opencascade_code_page(*g.codepage))
        fail(root["codepage"], "unknown code page '" + *g.codepage + "' (known: " + step_code_page_names() + ")");
    }
    if (root["joints"]) {
      const std::string which = text(root["joints"]);
      if (which != "inferred" && which != "none") fail(root["joints"], "joints is inferred or none, not '" + which + "'");
      g.infer_joints = which == "inferred";
    }
    if (root["exclude"]) {
      if (!root["exclude"].IsSequence()) fail(root["exclude"], "exclude is a list of part names");
      for (const auto& n : root["exclude"]) g.exclude.push_back(text(n));
    }
    if (root["keep_together"]) {
      if (!root["keep_together"].IsSequence()) fail(root["keep_together"], "keep_together is a list of subassembly names of the STEP file");
      for (const auto& n : root["keep_together"]) g.keep_together.push_back(text(n));
    }
    return g;
  }

 private:
  // Keys an assembly file and one over a STEP file share.
  void shared_keys(const YAML::Node& root, Assembly& a) const {
    if (root["clearance"]) a.clearance = number(root["clearance"]);
    if (root["repair"]) {
      if (!root["repair"].IsSequence()) fail(root["repair"], "repair is a list of repair names (collapsed, caps, fins, pinches, holes, all)");
      for (const auto& r : root["repair"]) {
        std::string name = text(r);
        if (name != "collapsed" && name != "caps" && name != "fins" && name != "pinches" && name != "holes" && name != "all")
          fail(r, "unknown repair '" + name + "' (expected collapsed, caps, fins, pinches, holes or all)");
        a.repairs.push_back(name);
      }
    }
    if (root["directions"]) {
      if (!root["directions"].IsSequence()) fail(root["directions"], "directions is a list of vectors");
      for (const auto& d : root["directions"]) {
        auto v = numbers(d, static_cast<size_t>(a.dimension), "a direction");
        Vec3 direction{v[0], v[1], a.dimension == 3 ? v[2] : Rational(0)};
        if (is_zero(direction)) fail(d, "the zero vector is not a direction");
        a.candidate_directions.push_back(direction);
      }
    }
  }

  void annotations(const YAML::Node& root, Assembly& a, const std::set<std::string>& names) const {
    if (root["targets"]) {  // beside the annotations: both name parts the file (or its STEP) has
      if (!root["targets"].IsSequence() || root["targets"].size() == 0) fail(root["targets"], "targets is a non-empty list of part names");
      for (const auto& t : root["targets"]) {
        if (!names.count(text(t))) fail(t, "unknown target part '" + text(t) + "'");
        a.targets.push_back(text(t));
      }
    }
    if (root["annotations"]) {
      if (!root["annotations"].IsSequence()) fail(root["annotations"], "annotations must be a list");
      for (const auto& n : root["annotations"]) {
        allow_keys(n, {"threaded", "fit", "clip", "axis"}, "annotation");
        if (n.IsMap() && (!!n["threaded"] + !!n["fit"] + !!n["clip"]) > 1) fail(n, "an annotation is threaded, fit or clip, one of them");
        const std::string kind = n.IsMap() && n["fit"] ? "fit" : n.IsMap() && n["clip"] ? "clip" : "threaded";
        const YAML::Node& pair = n[kind];
        if (!pair || !pair.IsSequence() || pair.size() != 2)
          fail(n, kind == "fit"    ? "fit annotation is [part, seat] with an axis"
                  : kind == "clip" ? "clip annotation is [clip, part it holds]"
                                   : "threaded annotation is [screw, threaded part]");
        if (kind == "clip" && n["axis"]) fail(n["axis"], "a clip annotation has no axis: it comes off whichever way the rest lets it");
        Annotation an{kind, text(pair[0]), text(pair[1]), n.Mark().line + 1};
        if (n["axis"]) {
          if (a.dimension != 3) fail(n["axis"], "a " + kind + " annotation's axis needs a 3D assembly");
          an.axis = point3(n["axis"]);
          if (*an.axis == Vec3{}) fail(n["axis"], "a " + kind + " annotation's axis must not be zero");
        } else if (kind == "fit") {
          fail(n, "a fit annotation needs the axis its part slides out along (axis: [x, y, z])");
        }
        for (const auto& name : {an.first, an.second})
          if (!names.count(name)) fail(n, "annotation names unknown part '" + name + "'");
        if (an.first == an.second)
          fail(n, kind == "fit" ? "a part cannot be fitted into itself" : kind == "clip" ? "a clip cannot hold itself" : "a part cannot be threaded into itself");
        a.annotations.push_back(an);
      }
    }
  }

  std::string path_;
  fs::path dir_;
  const Reporter& report_;
};

std::string file_safe(const std::string& name) {
  std::string out;
  for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out;
}

void emit_number(YAML::Emitter& out, const Rational& value) { out << format_rational(value); }

void emit_point(YAML::Emitter& out, const Vec3& p, int dimension) {
  out << YAML::Flow << YAML::BeginSeq;
  emit_number(out, p.x);
  emit_number(out, p.y);
  if (dimension == 3) emit_number(out, p.z);
  out << YAML::EndSeq;
}

}  // namespace

Assembly load_assembly(const std::string& path, const Reporter& report) {
  return parse_assembly(read_input_file(path, "assembly file"), path, report);
}

Assembly parse_assembly(const std::string& text, const std::string& path, const Reporter& report) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw_input_error(path, e.mark.line + 1, "YAML syntax error: " + e.msg);
  }
  Assembly a = with_yaml_errors(path, [&] { return Reader(path, report).assembly(root); });
  place_geometry(a);
  return a;
}

Assembly load_mesh_folder(const std::string& dir, const Reporter& report) {
  std::error_code error;
  if (!fs::is_directory(dir, error)) throw_input_error(dir, 0, "not a folder");
  // One part per mesh file, in name order (a folder lists its files in no fixed order).
  std::vector<fs::path> meshes;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".obj" && ext != ".stl" && ext != ".ply" && ext != ".off") continue;
    // A mesh name on a folder, FIFO, device or dangling link is a mistake, not a file to skip:
    // skipping it silently planned the product without that part.
    std::error_code kind;
    if (!entry.is_regular_file(kind))
      throw_input_error(entry.path().string(), 0, "named like a mesh file but not a regular file (" +
                                                     (kind ? kind.message() : std::string(entry.is_directory(kind) ? "a folder" : "a FIFO, device, socket or dangling link")) +
                                                     "): rename or move it out of the folder");
    meshes.push_back(entry.path());
  }
  if (error) throw_input_error(dir, 0, "cannot list the folder: " + error.message());
  if (meshes.empty()) {
    std::string hint;  // a folder holding an assembly file: the user meant the file
    for (const auto& entry : fs::directory_iterator(dir, error))
      if (entry.path().extension() == ".yaml" && entry.path().filename() != kMeshFolderSidecar && hint.empty())
        hint = "; an assembly file is given by its path: " + entry.path().string();
    throw_input_error(dir, 0, "no mesh files (.obj, .stl, .ply, .off) in this folder" + hint);
  }
  std::sort(meshes.begin(), meshes.end());
  // The sidecar: the keys of an assembly file but `parts`, whose entries add to the parts made
  // from the files (by name: tool, fixed, fastener, placement).
  const fs::path sidecar = fs::path(dir) / kMeshFolderSidecar;
  const std::string where = fs::exists(sidecar) ? sidecar.string() : (fs::path(dir) / "").string();
  YAML::Node root(YAML::NodeType::Map);
  if (fs::exists(sidecar)) {
    try {
      root = YAML::Load(read_input_file(sidecar.string(), "folder's assembly sidecar"));
    } catch (const YAML::Exception& e) {
      throw_input_error(sidecar.string(), e.mark.line + 1, "YAML syntax error: " + e.msg);
    }
    if (!root.IsMap()) throw_input_error(sidecar.string(), 0, "the sidecar must be a mapping (units, annotations, parts, ...)");
  }
  return with_yaml_errors(where, [&] {
    Reader reader(where, report);
    reader.allow_keys(root, {"units", "parts", "annotations", "clearance", "repair", "directions", "description"}, "folder sidecar");
    YAML::Node extra = root["parts"];
    if (extra && !extra.IsMap()) reader.fail(extra, "parts in a folder's sidecar map file names (without extension) to part keys");
    std::set<std::string> named;
    if (extra)
      for (const auto& kv : extra)
        if (!named.insert(kv.first.as<std::string>()).second) reader.fail(kv.first, "duplicate key '" + kv.first.as<std::string>() + "' in parts");
    std::map<std::string, fs::path> by_name;
    YAML::Node parts(YAML::NodeType::Sequence);
    for (const fs::path& file : meshes) {
      const std::string name = file.stem().string();
      if (auto [it, fresh] = by_name.emplace(name, file); !fresh)
        throw_input_error(dir, 0, "two mesh files make part '" + name + "': " + it->second.filename().string() + " and " + file.filename().string());
      YAML::Node part(YAML::NodeType::Map);
      part["name"] = name;
      part["mesh"] = file.filename().string();
      if (extra && extra[name]) {
        if (!extra[name].IsMap()) reader.fail(extra[name], "part '" + name + "' in the sidecar needs a mapping (tool, fixed, fastener, placement)");
        for (const auto& kv : extra[name]) {
          const std::string key = kv.first.as<std::string>();
          if (key == "name" || key == "mesh") reader.fail(kv.first, "'" + key + "' comes from the file name");
          part[key] = kv.second;
        }
      }
      parts.push_back(part);
    }
    if (extra)
      for (const auto& kv : extra)
        if (!by_name.count(kv.first.as<std::string>()))
          reader.fail(kv.first, "no mesh file for part '" + kv.first.as<std::string>() + "' in " + dir);
    YAML::Node assembly(YAML::NodeType::Map);
    for (const auto& kv : root)
      if (kv.first.as<std::string>() != "parts") assembly[kv.first.as<std::string>()] = kv.second;
    if (!assembly["units"]) {
      assembly["units"] = "mm";
      report.message("load", dir + ": units mm (a " + std::string(kMeshFolderSidecar) + " beside the meshes may say otherwise)");
    }
    assembly["parts"] = parts;
    Assembly a = reader.assembly(assembly);
    place_geometry(a);
    return a;
  });
}

namespace {
YAML::Node load_yaml_map(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(read_input_file(path, "assembly file"));
  } catch (const YAML::Exception& e) {
    throw_input_error(path, e.mark.line + 1, "YAML syntax error: " + e.msg);
  }
  return root;
}
}  // namespace

std::optional<StepGeometry> step_geometry(const std::string& path) {
  YAML::Node root = load_yaml_map(path);
  if (!root.IsMap() || !root["step"]) return std::nullopt;
  return with_yaml_errors(path, [&] { return Reader(path, Reporter{}).step_geometry(root); });
}

std::optional<GeneratedGeometry> generated_geometry(const std::string& path) {
  YAML::Node root = load_yaml_map(path);
  if (!root.IsMap() || !root["generate"]) return std::nullopt;
  return with_yaml_errors(path, [&] { return Reader(path, Reporter{}).generated(root); });
}

void annotate_step_assembly(Assembly& assembly, const std::string& path, const Reporter& report) {
  YAML::Node root = load_yaml_map(path);
  with_yaml_errors(path, [&] {
    Reader(path, report).annotate_step(root, assembly);
    return 0;
  });
}

void save_assembly(const Assembly& a, const std::string& path) {
  fs::path target(path);
  fs::path mesh_dir_name = target.stem().string() + "-meshes";
  if (a.dimension == 3) make_output_folder((target.parent_path() / mesh_dir_name).string(), "meshes");
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "units" << YAML::Value << a.units;
  out << YAML::Key << "dimension" << YAML::Value << a.dimension;
  if (a.clearance) out << YAML::Key << "clearance" << YAML::Value << format_rational(*a.clearance);
  if (!a.repairs.empty()) out << YAML::Key << "repair" << YAML::Value << YAML::Flow << a.repairs;
  if (!a.candidate_directions.empty()) {
    out << YAML::Key << "directions" << YAML::Value << YAML::BeginSeq;
    for (const Vec3& d : a.candidate_directions) emit_point(out, d, a.dimension);
    out << YAML::EndSeq;
  }
  out << YAML::Key << "parts" << YAML::Value << YAML::BeginSeq;
  // Each part's mesh files under a stem of its own: names that map to one file-safe stem
  // ("x/y-1" and "x_y-1") get "~2", "~3", ... so that no part is saved over another (issue 34).
  std::set<std::string> stems;
  for (const Part& part : a.parts) {
    std::string stem = file_safe(part.name);
    for (int k = 2; !stems.insert(stem).second; ++k) stem = file_safe(part.name) + "~" + std::to_string(k);
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << part.name;
    const char* list = part.convex_pieces ? "pieces" : a.dimension == 3 ? "solids" : "polygons";
    out << YAML::Key << list << YAML::Value << YAML::BeginSeq;
    for (size_t k = 0; k < part.solids.size(); ++k) {
      std::string file = stem + "-" + std::to_string(k) + ".off";
      write_off(part.solids[k], (target.parent_path() / mesh_dir_name / file).string());
      out << YAML::BeginMap << YAML::Key << "mesh" << YAML::Value << (mesh_dir_name / file).string() << YAML::EndMap;
    }
    for (const Polygon2& polygon : part.polygons) {
      if (part.convex_pieces) out << YAML::BeginMap << YAML::Key << "polygon" << YAML::Value;
      out << YAML::Flow << YAML::BeginSeq;
      for (const Vec2& p : polygon.vertices) emit_point(out, {p.x, p.y, 0}, 2);
      out << YAML::EndSeq;
      if (part.convex_pieces) out << YAML::EndMap;
    }
    out << YAML::EndSeq;
    if (!(part.placement == Placement{})) {
      out << YAML::Key << "placement" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "translation" << YAML::Value;
      emit_point(out, part.placement.translation, a.dimension);
      out << YAML::Key << "rotation" << YAML::Value << YAML::BeginMap << YAML::Key << "matrix" << YAML::Value << YAML::BeginSeq;
      for (int i = 0; i < a.dimension; ++i) {
        const auto& row = part.placement.rotation.m[static_cast<size_t>(i)];
        emit_point(out, {row[0], row[1], row[2]}, a.dimension);
      }
      out << YAML::EndSeq << YAML::EndMap << YAML::EndMap;
    }
    if (!part.tool.empty()) out << YAML::Key << "tool" << YAML::Value << part.tool;
    if (part.fixed) out << YAML::Key << "fixed" << YAML::Value << true;
    if (!part.fastener.empty()) out << YAML::Key << "fastener" << YAML::Value << part.fastener;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  if (!a.targets.empty()) out << YAML::Key << "targets" << YAML::Value << YAML::Flow << a.targets;
  if (!a.annotations.empty()) {
    out << YAML::Key << "annotations" << YAML::Value << YAML::BeginSeq;
    for (const Annotation& an : a.annotations) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << an.kind << YAML::Value << YAML::Flow << YAML::BeginSeq << an.first
          << an.second << YAML::EndSeq;
      if (an.axis) {
        out << YAML::Key << "axis" << YAML::Value;
        emit_point(out, *an.axis, 3);
      }
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  write_output_file(path, std::string(out.c_str()) + "\n", "assembly file");
}

}  // namespace apart
