// The Python module `apart`: the library pipeline, the blocking table and its queries, problems,
// every registered solver with its parameters, plan validation, and experiment configs run into
// a store. Options are the pipeline schema's keys (the same as a config's and the command line's
// flags), so `apart.load_problem(path, directions="cad", clearance=0.2)` accepts and refuses
// what `apart plan --cad-directions --clearance 0.2` does; a number goes in as its shortest
// decimal text (0.2 is 1/5 exactly), a fractions.Fraction as "p/q", a string as written. Meshes go
// in and out as NumPy arrays.
// InputError is apart.InputError (a ValueError) with the library's message.
#include "core/error.h"
#include "experiments/experiment_config.h"
#include "experiments/runner.h"
#include "geometry/check_assembly.h"
#include "model/assembly_io.h"
#include "pipeline/input_defaults.h"
#include "pipeline/option_schema.h"
#include "pipeline/option_spelling.h"
#include "reports/plan_document.h"
#include "core/escape.h"
#include "pipeline/pipeline.h"
#include "pipeline/plan_check.h"
#include "pipeline/plan_fallbacks.h"
#include "pipeline/assembly_problem.h"
#include "planning/plan_report.h"
#include "planning/precedence_problem.h"
#include "planning/solver.h"
#include "reports/inspect_report.h"
#include "reports/ndbg_report.h"

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <set>

namespace py = pybind11;

namespace apart::python {
namespace {

// nlohmann::json to Python objects through the json module: one representation of records,
// plans and statistics for the command line and Python alike.
py::object to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)); }

// A kwargs value as the schema's text values: a str, a bool, a number, a list/tuple of those
// (pairs for `threaded`: a list of 2-sequences).
std::vector<std::string> option_values(const py::handle& v, const OptionSpec& spec) {
  auto text = [](const py::handle& x) -> std::string {
    if (py::isinstance<py::bool_>(x)) return x.cast<bool>() ? "true" : "false";
    if (py::isinstance<py::str>(x)) return x.cast<std::string>();
    return py::str(x).cast<std::string>();
  };
  std::vector<std::string> out;
  if (py::isinstance<py::str>(v) || !py::isinstance<py::sequence>(v)) {
    std::string one = text(v);
    if (spec.arity == OptionArity::list && one.find(',') != std::string::npos) {
      for (size_t start = 0, end; start <= one.size(); start = end + 1) {
        end = one.find(',', start);
        if (end == std::string::npos) end = one.size();
        out.push_back(one.substr(start, end - start));
      }
      return out;
    }
    return {one};
  }
  for (const py::handle& item : v.cast<py::sequence>()) {
    if (spec.arity == OptionArity::pairs && py::isinstance<py::sequence>(item) && !py::isinstance<py::str>(item))
      for (const py::handle& x : item.cast<py::sequence>()) out.push_back(text(x));
    else
      out.push_back(text(item));
  }
  return out;
}

// `given` (when asked) receives each option as the schema's text values, by key: the plan's record.
PipelineOptions pipeline_options(const std::string& path, const py::kwargs& kwargs, PipelineOptions o = {},
                                 std::vector<std::pair<std::string, std::vector<std::string>>>* given = nullptr) {
  o.input.path = path;
  for (const auto& [key, value] : kwargs) {
    std::string name = key.cast<std::string>();
    if (name == "strict") continue;  // load_problem's own: no defaults fitted to the input
    const OptionSpec* spec = find_option_by_key(name);
    if (!spec) {
      std::string valid;
      for (const OptionSpec& s : pipeline_option_schema()) valid += (valid.empty() ? "" : ", ") + s.key;
      throw InputError("unknown option '" + name + "' (valid: " + valid + ")");
    }
    const std::vector<std::string> values = option_values(value, *spec);
    spec->apply(o, values, name);
    if (given) given->push_back({name, values});
  }
  return o;
}

// A bare STEP file gets the defaults the command line gives it (pipeline/input_defaults.h),
// unless strict=True or a keyword of the set is given; said through `report`.
struct FittedInput {
  std::vector<InputDefault> defaults;
  PlanProvenance how;  // what a plan made on this input records (reports/plan_document.h)
  PipelineOptions options;
};
FittedInput fit_input(const std::string& path, const py::kwargs& kwargs, const Reporter& report, bool keeps_connected = true) {
  FittedInput out;
  const bool strict = kwargs.contains("strict") && kwargs["strict"].cast<bool>();
  if (!strict)
    out.defaults = bare_step_defaults(path, [&](const std::string& key) { return kwargs.contains(key); }, true, keeps_connected);
  PipelineOptions fitted;
  apply_input_defaults(fitted, out.defaults);
  out.how.path = path;
  out.how.defaults = out.defaults;
  out.options = pipeline_options(path, kwargs, fitted, &out.how.given);
  if (!out.defaults.empty()) report.message("defaults", describe_input_defaults(out.defaults));
  return out;
}

// Library messages to a Python callable(stage, text), from whichever thread sends them.
Reporter python_reporter(const py::object& on_message) {
  Reporter r;
  if (on_message.is_none()) return r;
  auto callback = std::make_shared<py::object>(on_message);
  r.on_message = [callback](const std::string& stage, const std::string& text) {
    py::gil_scoped_acquire gil;
    (*callback)(stage, spell_options(text, OptionSpelling::python));  // options by their keyword arguments
  };
  return r;
}

std::vector<std::string> mask_names(Mask mask, const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (size_t p : parts_of(mask)) out.push_back(names[p]);
  return out;
}

size_t part_index(const std::vector<std::string>& names, const std::string& name) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  throw InputError("unknown part '" + name + "'");
}

PartSet part_set(const BlockingTable& t, const std::optional<std::vector<std::string>>& names) {
  if (!names) return all_parts(t.part_count());
  PartSet s(t.part_count());
  for (const std::string& n : *names) s.set(part_index(t.part_names(), n));
  return s;
}

Scope parse_scope(const std::string& s) {
  if (s == "global") return Scope::global;
  if (s == "local") return Scope::local;
  throw InputError("unknown scope '" + s + "' (global or local)");
}

py::tuple direction_tuple(const Vec3& d) { return py::make_tuple(to_double(d.x), to_double(d.y), to_double(d.z)); }

py::array_t<double> vertices_array(const TriangleMesh& m) {
  py::array_t<double> a({static_cast<py::ssize_t>(m.vertices.size()), py::ssize_t(3)});
  auto v = a.mutable_unchecked<2>();
  for (size_t i = 0; i < m.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) v(static_cast<py::ssize_t>(i), k) = to_double(m.vertices[i][k]);
  return a;
}

py::array_t<int64_t> triangles_array(const TriangleMesh& m) {
  py::array_t<int64_t> a({static_cast<py::ssize_t>(m.triangles.size()), py::ssize_t(3)});
  auto t = a.mutable_unchecked<2>();
  for (size_t i = 0; i < m.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) t(static_cast<py::ssize_t>(i), k) = static_cast<int64_t>(m.triangles[i][static_cast<size_t>(k)]);
  return a;
}

// A solid from NumPy arrays: each double converts exactly to a rational (no rounding).
TriangleMesh mesh_from_arrays(const py::array_t<double, py::array::c_style | py::array::forcecast>& vertices,
                              const py::array_t<int64_t, py::array::c_style | py::array::forcecast>& triangles,
                              const std::string& part) {
  if (vertices.ndim() != 2 || vertices.shape(1) != 3) throw InputError("part '" + part + "': vertices must be an N x 3 array");
  if (triangles.ndim() != 2 || triangles.shape(1) != 3) throw InputError("part '" + part + "': triangles must be an M x 3 array");
  if (triangles.shape(0) == 0) throw InputError("part '" + part + "': no triangles: no solid");
  TriangleMesh m;
  auto v = vertices.unchecked<2>();
  for (py::ssize_t i = 0; i < vertices.shape(0); ++i) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      double x = v(i, k);
      if (!std::isfinite(x)) throw InputError("part '" + part + "': vertex " + std::to_string(i) + " is not finite");
      p[k] = Rational(x);
    }
    m.vertices.push_back(p);
  }
  auto t = triangles.unchecked<2>();
  for (py::ssize_t i = 0; i < triangles.shape(0); ++i) {
    std::array<uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      int64_t index = t(i, k);
      if (index < 0 || index >= vertices.shape(0))
        throw InputError("part '" + part + "': triangle " + std::to_string(i) + " names vertex " + std::to_string(index) +
                         " of " + std::to_string(vertices.shape(0)));
      tri[static_cast<size_t>(k)] = static_cast<uint32_t>(index);
    }
    m.triangles.push_back(tri);
  }
  return m;
}

struct PyProblem {
  std::shared_ptr<const BlockingTable> table;
  std::shared_ptr<Problem> problem;
  // The geometry the table came from, for the plans' certificates (pipeline/plan_check.h);
  // none for precedence inputs.
  std::shared_ptr<const Assembly> assembly;
  bool from_mesh_engine = false;
  // How it was loaded (load_problem: the input and its options), for the plans' records.
  std::string source;
  PlanProvenance how;
};

struct PyResult {
  PyProblem on;
  SolveResult result;
  std::vector<BenchPlan> benches;  // plan(): its subassemblies planned apart (pipeline/bench_plans.h)
};

}  // namespace
}  // namespace apart::python

PYBIND11_MODULE(apart, m) {
  using namespace apart;
  using namespace apart::python;
  m.doc() = "apart: exact disassembly planning from geometry (the C++ library's pipeline, solvers and experiments)";
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(spell_options(e.what(), OptionSpelling::python).c_str());
    }
  });

  py::class_<Assembly, std::shared_ptr<Assembly>>(m, "Assembly", "parts with exact solids, placements and metadata")
      .def_readonly("source", &Assembly::source)
      .def_readonly("dimension", &Assembly::dimension)
      .def_readonly("units", &Assembly::units)
      .def_property_readonly("part_names", [](const Assembly& a) {
        std::vector<std::string> out;
        for (const Part& p : a.parts) out.push_back(p.name);
        return out;
      })
      .def_property_readonly("parts", [](const Assembly& a) {
        py::list out;
        for (const Part& p : a.parts) {
          py::dict d;
          d["name"] = p.name, d["tool"] = p.tool, d["fixed"] = p.fixed, d["fastener"] = p.fastener;
          d["solids"] = p.placed_solids.size(), d["triangles"] = p.triangle_count();
          out.append(d);
        }
        return out;
      })
      .def("meshes", [](const Assembly& a, const std::string& name) {
        py::list out;
        const Part* part = a.find(name) ? &a.parts[*a.find(name)] : nullptr;
        if (!part) throw InputError("unknown part '" + name + "'");
        for (const TriangleMesh& s : part->placed_solids) out.append(py::make_tuple(vertices_array(s), triangles_array(s)));
        return out;
      }, py::arg("part"), "the part's placed solids as (vertices N x 3 float64, triangles M x 3 int64) pairs");

  m.def("assembly_from_meshes", [](const py::list& parts, const std::string& units) {
    auto a = std::make_shared<Assembly>();
    // The same checks as an assembly file's (issue 34): known units, one name per part.
    if (!metres_per_unit(units)) throw InputError("assembly_from_meshes: unknown units '" + units + "' (mm, cm, m, in, ft, um)");
    a->units = units;
    a->source = "<python>";
    std::set<std::string> names;
    for (const py::handle& item : parts) {
      py::dict d = item.cast<py::dict>();
      Part p;
      p.name = d["name"].cast<std::string>();
      if (p.name.empty()) throw InputError("assembly_from_meshes: a part name must not be empty");
      if (invalid_utf8_at(p.name) != std::string::npos) throw InputError("assembly_from_meshes: part name is not UTF-8");
      if (!names.insert(p.name).second) throw InputError("assembly_from_meshes: duplicate part name '" + p.name + "'");
      p.solids.push_back(mesh_from_arrays(d["vertices"].cast<py::array_t<double, py::array::c_style | py::array::forcecast>>(),
                                          d["triangles"].cast<py::array_t<int64_t, py::array::c_style | py::array::forcecast>>(), p.name));
      if (d.contains("fixed")) p.fixed = d["fixed"].cast<bool>();
      if (d.contains("tool")) p.tool = d["tool"].cast<std::string>();
      a->parts.push_back(std::move(p));
    }
    place_geometry(*a);
    return a;
  }, py::arg("parts"), py::arg("units") = "mm",
     "an assembly from [{'name', 'vertices' (N x 3), 'triangles' (M x 3), 'fixed'?, 'tool'?}, ...]; doubles convert exactly");

  m.def("load", [](const std::string& path, const py::object& on_message, const py::kwargs& kwargs) {
    PipelineOptions o = pipeline_options(path, kwargs);
    Reporter report = python_reporter(on_message);
    py::gil_scoped_release release;
    return std::make_shared<Assembly>(load_input(o.input, report));
  }, py::arg("path"), py::arg("on_message") = py::none(),
     "load an assembly (YAML, STEP, generated) with the input options (exclude, repair, clearance, deflection, angular)");

  m.def("inspect", [](const Assembly& a, bool contacts) {
    nlohmann::json out;
    {
      py::gil_scoped_release release;
      CheckOptions o;
      o.contacts = contacts;
      const AssemblyCheck check = check_assembly(a, o);
      out = to_json(InspectReport{a, check});
    }
    return to_python(out);
  }, py::arg("assembly"), py::arg("contacts") = true, "what `apart inspect --json` prints: parts, contacts, fits, inferred joints, defects, overlaps and their classes");

  py::class_<BlockingTable, std::shared_ptr<BlockingTable>>(m, "BlockingTable", "for every part and direction cell, the parts that block it")
      .def_property_readonly("part_names", &BlockingTable::part_names)
      .def_property_readonly("cell_count", &BlockingTable::cell_count)
      .def_property_readonly("continuous", &BlockingTable::continuous)
      .def("cell", [](const BlockingTable& t, size_t c) {
        if (c >= t.cell_count()) throw py::index_error("no cell " + std::to_string(c));
        const DirectionCell& cell = t.cells()[c];
        const Vec3& d = cell.representative;
        return py::dict(py::arg("dimension") = cell.dimension, py::arg("direction") = direction_tuple(d),
                        py::arg("exact") = py::make_tuple(format_rational(d.x), format_rational(d.y), format_rational(d.z)));
      }, py::arg("cell"), "a cell's dimension and representative direction (floats, and exact rationals as strings)")
      .def("blockers", [](const BlockingTable& t, const std::string& part, size_t cell, const std::string& scope) {
        if (cell >= t.cell_count()) throw py::index_error("no cell " + std::to_string(cell));
        PartSet s = t.blockers(part_index(t.part_names(), part), cell, parse_scope(scope));
        std::vector<std::string> out;
        for (size_t p = s.find_first(); p != PartSet::npos; p = s.find_next(p)) out.push_back(t.part_names()[p]);
        return out;
      }, py::arg("part"), py::arg("cell"), py::arg("scope") = "global")
      .def("removable", [](const BlockingTable& t, const std::string& part, const std::optional<std::vector<std::string>>& remaining,
                           const std::string& scope) { return t.removable(part_index(t.part_names(), part), part_set(t, remaining), parse_scope(scope)); },
           py::arg("part"), py::arg("remaining") = py::none(), py::arg("scope") = "global",
           "the cells in which the part can leave the remaining parts (default: all)")
      .def("separable", [](const BlockingTable& t, const std::vector<std::string>& subset, const std::optional<std::vector<std::string>>& remaining,
                           const std::string& scope) { return t.separable(part_set(t, subset), part_set(t, remaining), parse_scope(scope)); },
           py::arg("subset"), py::arg("remaining") = py::none(), py::arg("scope") = "global");

  m.def("blocking_table", [](const Assembly& a, const py::kwargs& kwargs) {
    PipelineOptions o = pipeline_options(a.source, kwargs);
    py::gil_scoped_release release;
    return std::make_shared<BlockingTable>(build_table(a, o.table, a.source));
  }, py::arg("assembly"), "the blocking table with the table options (directions, engine, two_step)");

  m.def("ndbg", [](const Assembly& a, const py::kwargs& kwargs) {
    PipelineOptions o = pipeline_options(a.source, kwargs);
    nlohmann::json out;
    {
      py::gil_scoped_release release;
      Engine used = Engine::automatic;
      const BlockingTable table = build_table(a, o.table, a.source, {}, &used);
      out = to_json(ndbg_report(a, table, used == Engine::meshes, engine_name(used)));
    }
    return to_python(out);
  }, py::arg("assembly"), "what `apart ndbg --json` prints: cells, distinct graphs, NDBG regions, free cells, separability, the certificate");

  py::class_<PyProblem>(m, "Problem", "a planning problem on a blocking table: objective, fixed parts, targets, tools")
      .def_property_readonly("part_names", [](const PyProblem& p) { return p.problem->part_names(); })
      .def_property_readonly("table", [](const PyProblem& p) { return std::const_pointer_cast<BlockingTable>(p.table); })
      .def_property_readonly("objective", [](const PyProblem& p) { return objective_name(p.problem->objective().kind); })
      .def_property_readonly("fixed", [](const PyProblem& p) { return mask_names(p.problem->fixed(), p.problem->part_names()); })
      .def_property_readonly("targets", [](const PyProblem& p) { return mask_names(p.problem->targets(), p.problem->part_names()); })
      .def_property_readonly("never_removable", [](const PyProblem& p) { return mask_names(p.problem->never_removable(), p.problem->part_names()); });

  m.def("problem", [](const Assembly& a, const std::shared_ptr<BlockingTable>& table, const py::kwargs& kwargs) {
    // A table of another assembly would plan one with the other's blocking (issue 34).
    std::vector<std::string> names;
    for (const Part& p : a.parts) names.push_back(p.name);
    if (names != table->part_names())
      throw InputError("problem: the table is not this assembly's (its parts are " + std::to_string(table->part_count()) +
                       " others, or in another order): build it with blocking_table(assembly)");
    PipelineOptions o = pipeline_options(a.source, kwargs);
    auto problem = std::make_shared<Problem>(make_problem(a, table, o.problem));
    return PyProblem{table, problem, std::make_shared<const Assembly>(a), false};
  }, py::arg("assembly"), py::arg("table"), "a Problem with the planning options (objective, targets, fixed, tools, ...)");

  m.def("load_problem", [](const std::string& path, const py::object& on_message, const py::kwargs& kwargs) {
    Reporter report = python_reporter(on_message);
    const FittedInput fitted = fit_input(path, kwargs, report);
    const std::vector<InputDefault>& defaults = fitted.defaults;
    const PlanProvenance& how = fitted.how;
    const PipelineOptions& o = fitted.options;
    LoadedProblem loaded;
    std::optional<LoadedProblem> passing;  // the passing reading of the units (pipeline.h), quietly
    {
      py::gil_scoped_release release;
      loaded = load_problem(o, "", report);
      if (loaded.passing && loaded.assembly && !loaded.assembly->overlap_units.empty()) passing = passing_problem(loaded, o);
    }
    py::dict out;
    if (passing) {  // what `apart plan` falls back to where the units leave no plan: recorded so
      PlanProvenance read = how;
      if (!defaults.empty()) read.overlap_fallback = true;
      for (auto& [key, values] : read.given)
        if (key == "overlaps") values = {"pass"};
      auto held = std::make_shared<const Assembly>(std::move(*passing->assembly));
      out["passing"] = PyProblem{passing->table, std::make_shared<Problem>(std::move(*passing->problem)), held, true, passing->source, read};
    } else {
      out["passing"] = py::none();
    }
    std::shared_ptr<Assembly> assembly = loaded.assembly ? std::make_shared<Assembly>(std::move(*loaded.assembly)) : nullptr;
    out["assembly"] = assembly ? py::cast(assembly) : py::none();
    out["table"] = std::const_pointer_cast<BlockingTable>(loaded.table);
    out["problem"] = PyProblem{loaded.table, std::make_shared<Problem>(std::move(*loaded.problem)), assembly, loaded.engine == Engine::meshes,
                               loaded.source, how};
    out["table_seconds"] = loaded.table_seconds;
    py::list taken;
    for (const InputDefault& d : defaults) taken.append(d.key);
    out["defaults"] = taken;
    py::list units;  // parts planned as one unit (pipeline/overlap_units.h)
    if (assembly)
      for (const Assembly::OverlapUnit& u : assembly->overlap_units)
        units.append(py::dict(py::arg("name") = u.name, py::arg("parts") = u.parts, py::arg("overlap_volume") = format_rational(u.volume())));
    out["units"] = units;
    return out;
  }, py::arg("path"), py::arg("on_message") = py::none(),
     "the whole pipeline: {'assembly', 'table', 'problem', 'table_seconds', 'defaults', 'units', 'passing'}; keyword options "
     "as in an experiment config; a bare STEP file takes the defaults for one (joints, base, repair, clearance, directions, "
     "overlaps, inserts, connected states and their contact gap) unless strict=True or one of those is given (a solver that "
     "cannot keep connected states refuses the problem: connected=False loads it without); 'units': parts that interpenetrate with no joint to "
     "explain it, planned as one (overlaps='units'), each {'name', 'parts', 'overlap_volume' (exact, a string)}; 'passing': "
     "with units on the mesh engine, the Problem with each such pair read as passing through the other instead (what "
     "`apart plan` plans where the units leave no plan), else None");

  m.def("options", [] {
    py::list out;
    for (const OptionSpec& s : pipeline_option_schema())
      out.append(py::dict(py::arg("key") = s.key, py::arg("flag") = s.flag, py::arg("help") = s.help));
    return out;
  }, "the pipeline's options: config key (the keyword here), command-line flag, help");

  m.def("solvers", [] {
    py::list out;
    for (const SolverInfo& s : solver_registry()) {
      py::list params;
      for (const ParamSpec& p : s.params)
        params.append(py::dict(py::arg("name") = p.name, py::arg("help") = p.help,
                               py::arg("type") = p.type == ParamSpec::Type::boolean ? "bool" : p.type == ParamSpec::Type::integer ? "int" : "real",
                               py::arg("default") = p.default_value, py::arg("min") = p.min, py::arg("max") = p.max));
      const SolverCapabilities& c = s.capabilities;
      std::vector<std::string> minimises;
      for (ObjectiveKind k : c.minimises) minimises.push_back(objective_name(k));
      py::dict caps(py::arg("proves_optimality") = c.proves_optimality, py::arg("search_tree") = c.search_tree,
                    py::arg("trace") = c.trace, py::arg("seeded") = c.seeded, py::arg("subassemblies") = c.subassemblies,
                    py::arg("connected") = c.connected, py::arg("selective") = c.selective,
                    py::arg("minimises") = minimises);
      out.append(py::dict(py::arg("name") = s.name, py::arg("summary") = s.summary, py::arg("params") = params,
                          py::arg("capabilities") = caps));
    }
    return out;
  }, "every registered solver: name, summary, parameters (type, default, range), capabilities");

  py::class_<PyResult>(m, "Result", "a solver's plan (or none) and statistics")
      .def_property_readonly("found", [](const PyResult& r) { return r.result.plan.has_value(); })
      .def_property_readonly("cost", [](const PyResult& r) -> py::object { return r.result.plan ? py::cast(r.result.plan->cost) : py::none(); })
      .def_property_readonly("sequence", [](const PyResult& r) {
        std::vector<std::string> out;
        if (r.result.plan)
          for (const PlanStep& s : r.result.plan->steps) out.push_back(r.on.problem->step_name(s.choice()));
        return out;
      })
      .def_property_readonly("proven_optimal", [](const PyResult& r) { return r.result.stats.proven_optimal; })
      .def_property_readonly("stopped_by", [](const PyResult& r) { return stop_reason_name(r.result.stats.stopped_by); })
      .def_property_readonly("lower_bound", [](const PyResult& r) { return r.result.stats.lower_bound; },
                             "a proven lower bound on the optimum (exact, bnb), None where the solver proves none")
      .def_property_readonly("stats", [](const PyResult& r) { return to_python(stats_json(r.result.stats)); })
      .def("json", [](const PyResult& r) {
        const PlannedInput on{r.on.source, r.on.assembly.get(), r.on.problem.get(), r.on.table.get()};
        return to_python(plan_document_json(on, r.result, r.on.how, r.benches));
      }, "the plan as `apart plan --json` prints it, with how it was made (the input and its options, for apart explode)");

  m.def("solve", [](const PyProblem& p, const std::string& solver, const std::map<std::string, std::string>& params, double seconds,
                    size_t nodes, unsigned seed) {
    SolveOptions o;
    o.budget = {seconds, nodes};
    o.seed = seed;
    PyResult r{p, {}};
    r.on.how.solver = solver;
    r.on.how.given.push_back({"solver", {solver}});
    std::vector<std::string> listed;
    for (const auto& [name, value] : params) listed.push_back(name + "=" + value);
    if (!listed.empty()) r.on.how.given.push_back({"params", listed});
    try {
      const SolverInfo& info = find_solver(solver);
      if (info.capabilities.seeded) r.on.how.given.push_back({"seed", {std::to_string(seed)}});
      Params checked(info.params, params, solver);
      py::gil_scoped_release release;
      r.result = solve_and_validate(info, checked, *p.problem, o);
      // The plan re-checked by the mesh engine at its directions (a mismatch raises RuntimeError).
      if (p.assembly && r.result.plan) certify_plan(*p.assembly, *p.problem, *r.result.plan, p.from_mesh_engine);
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
    return r;
  }, py::arg("problem"), py::arg("solver") = "bnb", py::arg("params") = std::map<std::string, std::string>{},
     py::arg("seconds") = 0.0, py::arg("nodes") = 0, py::arg("seed") = 1,
     "solve with a registered solver; the plan is re-checked by the validator (an invalid plan raises RuntimeError)");

  // `apart plan FILE` from Python: the same defaults for a bare STEP file, the same default budget
  // and bounds, the same fallbacks after a proof that no plan exists (pipeline/plan_fallbacks.h),
  // the plan certified by the mesh engine; `Result.json()` records it all as the command does.
  m.def("plan", [](const std::string& path, const std::string& solver, const std::map<std::string, std::string>& params,
                   const std::optional<double>& seconds, size_t nodes, unsigned seed, const py::object& on_message, const py::kwargs& kwargs) {
    Reporter report = python_reporter(on_message);
    const auto& registry = solver_registry();  // an unknown solver is refused below
    const bool keeps_connected = std::none_of(registry.begin(), registry.end(), [&](const SolverInfo& s) {
      return s.name == solver && !s.capabilities.connected;
    });
    FittedInput in = fit_input(path, kwargs, report, keeps_connected);
    const bool bare = !in.defaults.empty();
    try {
      const SolverInfo& info = find_solver(solver);
      SolveOptions options;
      options.budget = {seconds.value_or(0.0), nodes};
      options.seed = seed;
      options.report = report;
      const bool default_budget = bare && !seconds && nodes == 0;
      if (default_budget) {
        options.budget.seconds = kBareStepSeconds;
        report.message("defaults", "a time limit of " + std::to_string(static_cast<int>(kBareStepSeconds)) +
                                       " s: then the best plan so far, with its lower bound (`seconds` 0: none)");
      }
      std::map<std::string, std::string> given_params = params;
      const std::vector<std::string> default_params = add_default_solver_params(bare, solver, given_params);
      const Params checked(info.params, given_params, solver);
      check_solve_options(info, options);
      check_connected(info, in.options.problem.connected);
      check_subassemblies(info, in.options.problem.subassemblies);
      const FallbackPermissions allowed =
          fallbacks_allowed(bare, info.capabilities.subassemblies, [&](const std::string& key) { return kwargs.contains(key); });
      FallbacksTaken taken;
      LoadedProblem loaded;
      SolveResult result;
      std::vector<BenchPlan> benches;
      {
        py::gil_scoped_release release;
        loaded = load_problem(in.options, "", report);
        auto solve = [&](const Problem& p) { return solve_and_validate(info, checked, p, options); };
        result = solve_with_fallbacks(loaded, in.options, solve, allowed, taken, report);
        certify_solution(loaded, result);
        if (result.plan) benches = plan_benches(loaded, *result.plan, solve, report, allowed.unconnected);
      }
      PlanProvenance& how = in.how;
      how.given.push_back({"solver", {solver}});
      std::vector<std::string> listed;
      for (const auto& [name, value] : params) listed.push_back(name + "=" + value);
      if (!listed.empty()) how.given.push_back({"params", listed});
      if (info.capabilities.seeded) how.given.push_back({"seed", {std::to_string(seed)}});
      if (default_budget) how.default_time_limit = kBareStepSeconds;
      how.default_params = default_params;
      how.subassembly_fallback = taken.subassemblies;
      how.overlap_fallback = taken.passing;
      how.cells_fallback = taken.cells;
      how.connected_fallback = taken.unconnected;
      how.solver = solver;
      const bool meshes = loaded.engine == Engine::meshes;
      auto assembly = loaded.assembly ? std::make_shared<const Assembly>(std::move(*loaded.assembly)) : nullptr;
      PyProblem on{loaded.table, std::make_shared<Problem>(std::move(*loaded.problem)), assembly, meshes, loaded.source, how};
      return PyResult{on, std::move(result), std::move(benches)};
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
  }, py::arg("path"), py::arg("solver") = "bnb", py::arg("params") = std::map<std::string, std::string>{},
     py::arg("seconds") = py::none(), py::arg("nodes") = 0, py::arg("seed") = 1, py::arg("on_message") = py::none(),
     "what `apart plan PATH` does: load (a bare STEP file with its defaults, as load_problem), solve, and for a bare STEP "
     "file the same default budget (seconds=None: 15 s; 0: none), bounds and fallbacks after a proof that no plan exists "
     "(subassembly steps, the passing reading, continuous cells, without connected states), the plan certified, and each "
     "subassembly a step takes out planned apart on the bench (json()['bench']); keyword options as in a config");

  m.def("validate", [](const PyProblem& p, const std::vector<std::string>& sequence) {
    // A plan given as part names in removal order, each along its first free cell.
    std::vector<StepChoice> choices;
    Mask remaining = p.problem->all();
    for (const std::string& name : sequence) {
      size_t part = part_index(p.problem->part_names(), name);
      auto cell = p.problem->first_free_cell(part, remaining);
      if (!cell) return "step " + std::to_string(choices.size() + 1) + ": " + name + " cannot leave";
      choices.push_back({part, *cell, {}});
      remaining -= part_bit(part);
    }
    return validate_plan(*p.problem, make_plan(*p.problem, choices));
  }, py::arg("problem"), py::arg("sequence"), "'' when removing the parts in this order is a valid plan, else the first problem");

  m.def("run", [](const std::string& config, bool fresh, size_t jobs, const std::string& shard, const py::object& on_message) {
    RunnerOptions o;
    o.fresh = fresh, o.jobs = jobs;
    std::tie(o.shard, o.shards) = parse_shard(shard);
    o.report = python_reporter(on_message);
    RunSummary s;
    {
      ExperimentConfig c = load_experiment(config);
      py::gil_scoped_release release;
      s = ExperimentRunner(std::move(c), o).run();
    }
    nlohmann::json records = s.records;
    return py::dict(py::arg("directory") = s.directory, py::arg("records") = to_python(records), py::arg("total") = s.total,
                    py::arg("ran") = s.ran, py::arg("resumed") = s.resumed, py::arg("elsewhere") = s.elsewhere,
                    py::arg("seconds") = s.seconds);
  }, py::arg("config"), py::arg("fresh") = false, py::arg("jobs") = 1, py::arg("shard") = "", py::arg("on_message") = py::none(),
     "run an experiment config into its durable store (OUT/NAME/runs.jsonl); the grid's records in grid order");
}
