#include "pipeline/option_schema.h"

#include "core/error.h"
#include "geometry/repair.h"
#include "model/step_code_page.h"

#include <cmath>
#include <filesystem>

namespace apart {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& message) { throw_input_error(where, 0, message); }

const std::string& one(const std::vector<std::string>& values, const std::string& key, const std::string& where) {
  if (values.size() != 1) fail(where, key + " takes one value");
  return values.front();
}

// A file an option names, relative to the working directory; it must exist.
std::string existing_file(const std::string& path, const std::string& what, const std::string& where) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) fail(where, what + " '" + path + "' not found");
  return path;
}

double positive(const std::string& text, const std::string& what, const std::string& where) {
  double v = parse_finite(text, what, where);
  if (v <= 0) fail(where, what + " must be positive, got " + text);
  return v;
}

std::vector<OptionSpec> make_schema() {
  using G = OptionGroup;
  using A = OptionArity;
  using V = const std::vector<std::string>&;
  using W = const std::string&;
  return {
      // Loading.
      {"keep_together", "--keep-together", "SUBASSEMBLY,...",
       "STEP: import these subassemblies (a product name: every instance; Name-N: one) as one rigid part each",
       G::input, A::list, [](PipelineOptions& o, V v, W) { o.input.keep_together = v; }},
      {"exclude", "--exclude", "PART,...", "leave these parts out (comma separated)", G::input, A::list,
       [](PipelineOptions& o, V v, W) { o.input.exclude.insert(o.input.exclude.end(), v.begin(), v.end()); }},
      {"joints", "--joints", "WHICH", "inferred: add the joints apart inspect infers from names, B-rep fits and overlaps; none (default)",
       G::input, A::value, [](PipelineOptions& o, V v, W where) {
         const std::string which = one(v, "joints", where);
         if (which != "inferred" && which != "none") fail(where, "joints is 'inferred' or 'none', not '" + which + "'");
         o.input.infer_joints = which == "inferred";
       }},
      {"repair", "--repair", "NAME,...", "repairs to apply: collapsed, caps, fins, pinches, holes, all (comma separated)", G::input, A::list,
       [](PipelineOptions& o, V v, W where) {
         try {
           parse_repairs(v);
         } catch (const std::invalid_argument& e) {
           fail(where, e.what());
         }
         o.input.repair.insert(o.input.repair.end(), v.begin(), v.end());
       }},
      {"clearance", "--clearance", "C", "shrink every solid by this distance (exact rational, assembly units) before checking",
       G::input, A::value, [](PipelineOptions& o, V v, W where) { o.input.clearance = parse_clearance(one(v, "clearance", where), where); }},
      {"overlaps", "--overlaps", "WHICH",
       "parts that interpenetrate with no joint to explain it: refuse (default), units (each group planned as one part that "
       "leaves whole; the default for a bare STEP input) or pass (each pair read as passing through the other: neither blocks "
       "the other; a bare STEP input's fallback where the units leave no plan)",
       G::input, A::value, [](PipelineOptions& o, V v, W where) {
         const std::string which = one(v, "overlaps", where);
         if (which != "units" && which != "refuse" && which != "pass")
           fail(where, "overlaps is 'units', 'pass' or 'refuse', not '" + which + "'");
         o.input.overlaps_as_units = which == "units";
         o.input.overlaps_pass = which == "pass";
       }},
      {"inserts", "--inserts", "WHICH",
       "heat-set and threaded inserts seated in a part: remove (default: planned out, heated) or stay (left in their part, "
       "what is screwed into them screwed into it; the default for a bare STEP input)",
       G::input, A::value, [](PipelineOptions& o, V v, W where) {
         const std::string which = one(v, "inserts", where);
         if (which != "stay" && which != "remove") fail(where, "inserts is 'stay' or 'remove', not '" + which + "'");
         o.input.inserts_stay = which == "stay";
       }},
      {"deflection", "--deflection", "MM", "STEP: linear tessellation tolerance, mm (default 0.5)", G::input, A::value,
       [](PipelineOptions& o, V v, W where) { o.input.deflection = positive(one(v, "deflection", where), "deflection", where); }},
      {"angular", "--angular", "RAD", "STEP: angular tessellation tolerance, radians (default 0.5)", G::input, A::value,
       [](PipelineOptions& o, V v, W where) { o.input.angular = positive(one(v, "angular", where), "angular", where); }},
      {"codepage", "--codepage", "NAME",
       "STEP: the code page of names written outside STEP's escapes: utf8 (default), gb, sjis, euc, cp1250-cp1258, iso8859-1-iso8859-8",
       G::input, A::value, [](PipelineOptions& o, V v, W where) {
         const std::string page = one(v, "codepage", where);
         if (!opencascade_code_page(page)) fail(where, "unknown code page '" + page + "' (known: " + step_code_page_names() + ")");
         o.input.codepage = page;
       }},
      {"threaded", "--threaded", "SCREW,PART",
       "a threaded annotation: the screw must be unscrewed before the part moves (repeatable)", G::input, A::pairs,
       [](PipelineOptions& o, V v, W where) {
         if (v.size() % 2) fail(where, "threaded entries are [screw, part] pairs");
         for (size_t i = 0; i < v.size(); i += 2) o.threaded.emplace_back(v[i], v[i + 1]);
       }},
      // The blocking table.
      {"directions", "--directions", "SET",
       "directions: continuous, axes, cube, cad, cad+cube, or a file of 'x y z' lines (default continuous; cad+cube for a bare STEP input)", G::table, A::value,
       [](PipelineOptions& o, V v, W where) {
         o.table.directions = parse_direction_set(one(v, "directions", where), o.table.directions_file, where);
       }},
      {"engine", "--engine", "ENGINE", "cones (continuous cells or a direction set) or meshes (direction sets); default auto",
       G::table, A::value, [](PipelineOptions& o, V v, W where) { o.table.engine = parse_engine(one(v, "engine", where), where); }},
      {"two_step", "--two-step", "",
       "also two-step moves: a finite move along one direction, then away along another (Giri 2019 rules 1 and 4; needs "
       "a direction set)",
       G::table, A::flag, [](PipelineOptions& o, V v, W where) { o.table.two_step = parse_switch(one(v, "two_step", where), "two_step", where); }},
      {"memory_limit", "--memory-limit", "MIB",
       "refuse a blocking table larger than this many MiB, with its estimate, before building it (default: 3/4 of the "
       "machine's memory)",
       G::table, A::value,
       [](PipelineOptions& o, V v, W where) { o.table.memory_limit_mib = positive(one(v, "memory_limit", where), "memory_limit", where); }},
      // The planning problem.
      {"objective", "--objective", "NAME", std::string("what to minimise: ") + objective_names() + " (default costa)",
       G::planning, A::value,
       [](PipelineOptions& o, V v, W where) {
         const std::string& name = one(v, "objective", where);
         auto kind = parse_objective(name);
         if (!kind) fail(where, "unknown objective '" + name + "' (valid: " + objective_names() + ")");
         o.problem.objective.kind = *kind;
       }},
      {"targets", "--targets", "PART,...", "selective disassembly: remove these parts (comma separated)", G::planning, A::list,
       [](PipelineOptions& o, V v, W) { o.problem.targets.insert(o.problem.targets.end(), v.begin(), v.end()); }},
      {"fixed", "--fixed", "PART,...", "parts that stay (besides those marked fixed)", G::planning, A::list,
       [](PipelineOptions& o, V v, W) { o.problem.fixed.insert(o.problem.fixed.end(), v.begin(), v.end()); }},
      {"base", "--base", "WHICH", "auto: where no part is fixed, keep the largest as the base; none (default): take every part off",
       G::planning, A::value, [](PipelineOptions& o, V v, W where) {
         const std::string which = one(v, "base", where);
         if (which != "auto" && which != "none") fail(where, "base is 'auto' or 'none', not '" + which + "' (`fixed: NAME` names one)");
         o.problem.auto_base = which == "auto";
       }},
      {"fasteners", "--fasteners", "PART,...", "fasteners: mwp and pie plan without them, then insert them", G::planning, A::list,
       [](PipelineOptions& o, V v, W) { o.problem.fasteners.insert(o.problem.fasteners.end(), v.begin(), v.end()); }},
      {"tools", "--tools", "FILE", "tools file: 'Name -> Tool' lines (Costa's PartsTools format)", G::planning, A::value,
       [](PipelineOptions& o, V v, W where) { o.problem.tools_file = existing_file(one(v, "tools", where), "tools file", where); }},
      {"penalty", "--penalty", "X", "cost of one tool change (costa objective; default 0.5)", G::planning, A::value,
       [](PipelineOptions& o, V v, W where) {
         double p = parse_finite(one(v, "penalty", where), "the tool change penalty", where);
         if (p < 0) fail(where, "the tool change penalty must not be negative");
         o.problem.objective.tool_change_penalty = p;
       }},
      {"start", "--start", "X,Y,Z", "start point of the end effector, metres (default 0,0,0)", G::planning, A::list,
       [](PipelineOptions& o, V v, W where) {
         if (v.size() != 3) fail(where, "start needs three coordinates x,y,z (metres)");
         for (int k = 0; k < 3; ++k) o.problem.objective.start[k] = parse_finite(v[k], "a start coordinate", where);
       }},
      {"start_tool", "--start-tool", "TOOL", "tool in hand at the start (default Universal gripper)", G::planning, A::value,
       [](PipelineOptions& o, V v, W where) { o.problem.objective.start_tool = one(v, "start_tool", where); }},
      {"reference", "--reference", "POINT", "part reference point: centroid, bbox-centre, origin (default centroid)",
       G::planning, A::value,
       [](PipelineOptions& o, V v, W where) {
         const std::string& name = one(v, "reference", where);
         auto reference = parse_reference(name);
         if (!reference) fail(where, "unknown reference point '" + name + "' (valid: centroid, bbox-centre, origin)");
         o.problem.objective.reference = *reference;
       }},
      {"scope", "--scope", "SCOPE", "blocking: global (translation to infinity) or local (infinitesimal); default global",
       G::planning, A::value,
       [](PipelineOptions& o, V v, W where) {
         const std::string& name = one(v, "scope", where);
         if (name != "global" && name != "local") fail(where, "unknown scope '" + name + "' (global or local)");
         o.problem.scope = name == "global" ? Scope::global : Scope::local;
       }},
      {"subassemblies", "--subassemblies", "", "steps may remove a subassembly that leaves in one piece", G::planning, A::flag,
       [](PipelineOptions& o, V v, W where) {
         o.problem.subassemblies = parse_switch(one(v, "subassemblies", where), "subassemblies", where);
       }},
      {"connected", "--connected", "",
       "keep every state connected: no step leaves parts floating apart from the base (the fixed parts) or, with none, "
       "from the rest; parts that touch (before any clearance) or are threaded together connect",
       G::planning, A::flag,
       [](PipelineOptions& o, V v, W where) { o.problem.connected = parse_switch(one(v, "connected", where), "connected", where); }},
      {"contact_gap", "--contact-gap", "MM",
       "with --connected: parts within this exact distance of each other count as in contact (where a clearance or the "
       "model leaves a gap between parts that rest on each other)",
       G::planning, A::value,
       [](PipelineOptions& o, V v, W where) {
         const std::string& text = one(v, "contact_gap", where);
         Rational gap;
         try {
           gap = parse_rational(text);
         } catch (const std::invalid_argument& e) {
           fail(where, "bad contact gap '" + text + "': " + e.what());
         }
         if (gap < 0) fail(where, "contact gap must not be negative, got " + text);
         o.input.contact_gap = gap;
       }},
  };
}

}  // namespace

const std::vector<OptionSpec>& pipeline_option_schema() {
  static const std::vector<OptionSpec> schema = make_schema();
  return schema;
}

const OptionSpec* find_option_by_key(const std::string& key) {
  for (const OptionSpec& s : pipeline_option_schema())
    if (s.key == key) return &s;
  return nullptr;
}

const std::vector<OptionShorthand>& pipeline_option_shorthands() {
  static const std::vector<OptionShorthand> all = {
      {"--axes", "directions", "axes", "the six axis directions (four in 2D)"},
      {"--cube", "directions", "cube", "the 26 directions of a cube (eight in 2D)"},
      {"--cad-directions", "directions", "cad",
       "the model's candidate directions: plane normals, cylinder and cone axes of the STEP B-rep (or the assembly file's "
       "'directions')"},
  };
  return all;
}

const char* direction_set_name(DirectionSet set) {
  switch (set) {
    case DirectionSet::continuous: return "continuous";
    case DirectionSet::axes: return "axes";
    case DirectionSet::cube: return "cube";
    case DirectionSet::cad: return "cad";
    case DirectionSet::cad_and_cube: return "cad+cube";
    case DirectionSet::file: return "file";
    case DirectionSet::given: return "given";
  }
  return "";
}

const char* engine_name(Engine engine) {
  switch (engine) {
    case Engine::automatic: return "auto";
    case Engine::cones: return "cones";
    case Engine::meshes: return "meshes";
  }
  return "";
}

Rational parse_clearance(const std::string& text, const std::string& where) {
  Rational value;
  try {
    value = parse_rational(text);
  } catch (const std::invalid_argument& e) {
    fail(where, std::string("bad clearance '") + text + "': " + e.what());
  }
  if (value < 0) fail(where, "clearance must not be negative, got " + text);
  return value;
}

DirectionSet parse_direction_set(const std::string& text, std::string& file, const std::string& where) {
  if (text == "continuous") return DirectionSet::continuous;
  if (text == "axes") return DirectionSet::axes;
  if (text == "cube") return DirectionSet::cube;
  if (text == "cad") return DirectionSet::cad;
  if (text == "cad+cube") return DirectionSet::cad_and_cube;
  file = existing_file(text, "direction file (or continuous, axes, cube, cad, cad+cube)", where);
  return DirectionSet::file;
}

Engine parse_engine(const std::string& text, const std::string& where) {
  if (text == "auto") return Engine::automatic;
  if (text == "cones") return Engine::cones;
  if (text == "meshes") return Engine::meshes;
  fail(where, "unknown engine '" + text + "' (cones or meshes)");
}

Vec3 parse_direction_text(const std::string& text, const std::string& where) {
  Vec3 d;
  try {
    d = parse_vector_text(text);
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).rfind("a vector", 0) == 0) fail(where, "a direction needs 'x,y,z', got '" + text + "'");
    fail(where, "bad direction '" + text + "': " + e.what());
  }
  if (is_zero(d)) fail(where, "the zero vector is not a direction");
  return d;
}

bool parse_switch(const std::string& text, const std::string& what, const std::string& where) {
  if (text == "true" || text == "yes" || text == "on" || text == "1") return true;
  if (text == "false" || text == "no" || text == "off" || text == "0") return false;
  fail(where, what + " must be true or false, got '" + text + "'");
}

double parse_finite(const std::string& text, const std::string& what, const std::string& where) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v)) fail(where, what + " needs a finite number, got '" + text + "'");
  return v;
}

double parse_time_budget(const std::string& text, const std::string& where) {
  double v = parse_finite(text, "the time budget (seconds)", where);
  if (v < 0) fail(where, "the time budget must not be negative, got " + text);
  return v;
}

size_t parse_node_budget(const std::string& text, const std::string& where) {
  double v = parse_finite(text, "the node budget", where);
  if (v < 0 || v != std::floor(v) || v > 1e18) fail(where, "the node budget needs a whole number of nodes >= 0, got " + text);
  return static_cast<size_t>(v);
}

}  // namespace apart
