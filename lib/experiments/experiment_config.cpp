#include "experiments/experiment_config.h"

#include "core/error.h"
#include "core/output_file.h"
#include "core/stable_hash.h"
#include "planning/solver.h"

#include "model/strict_yaml.h"
#include "pipeline/option_schema.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <cstdio>
#include <glob.h>
#include <set>

namespace apart {
namespace {

namespace fs = std::filesystem;

// The config's own sections on top of the strict YAML reading shared with other formats.
class Reader : public StrictYaml {
 public:
  using StrictYaml::StrictYaml;
  int line(const YAML::Node& n) const { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

  DatasetConfig dataset(const YAML::Node& n) const {
    std::set<std::string> allowed = {"name", "file", "generate", "paper"};
    for (const OptionSpec& spec : pipeline_option_schema()) allowed.insert(spec.key);
    keys(n, allowed, "dataset");
    DatasetConfig d;
    d.line = line(n);
    d.fingerprint = YAML::Dump(n);
    if (!n["name"] || (!n["file"] == !n["generate"])) fail(n, "a dataset needs 'name' and either 'file' or 'generate'");
    d.name = text(n["name"], "dataset name");
    InputOptions& input = d.options.input;
    if (n["file"]) {
      input.path = file(n["file"], "dataset file");
    } else {
      const YAML::Node& g = n["generate"];
      if (!g.IsMap() || !g["family"]) fail(g, "generate needs a 'family' and its parameters");
      for (const auto& kv : g) {
        std::string k = kv.first.as<std::string>();
        if (k == "family") input.generator.family = text(kv.second, "family");
        else input.generator.params[k] = text(kv.second, "generator parameter");
      }
      input.path = path() + ":" + std::to_string(line(g));
      check_generator(input.generator, input.path);
    }
    // Every other key is a pipeline option, read by the parser the command line uses too.
    for (const OptionSpec& spec : pipeline_option_schema())
      if (const YAML::Node& v = n[spec.key]) spec.apply(d.options, option_values(v, spec), path() + ":" + std::to_string(line(v)));
    if (n["paper"])
      for (const auto& f : sequence(n["paper"], "paper (a list of figures)")) {
        keys(f, {"figure", "value", "solver", "metric"}, "paper figure");
        if (!f["figure"] || !f["value"] || !f["solver"] || !f["metric"]) fail(f, "a paper figure needs figure, value, solver and metric");
        d.paper.push_back({text(f["figure"], "figure"), text(f["value"], "value"), text(f["solver"], "solver"), text(f["metric"], "metric")});
        number(f["value"], "a paper figure's value");
      }
    return d;
  }

  // A pipeline option's values as text, in the shape its arity asks for.
  std::vector<std::string> option_values(const YAML::Node& v, const OptionSpec& spec) const {
    switch (spec.arity) {
      case OptionArity::flag:
      case OptionArity::value:
        return {text(v, spec.key)};
      case OptionArity::list:
        return list(v, spec.key);
      case OptionArity::pairs: {
        if (!v.IsSequence()) fail(v, spec.key + " must be a list of [" + spec.value_name + "] pairs");
        std::vector<std::string> out;
        for (const auto& pair : v) {
          if (!pair.IsSequence() || pair.size() != 2) fail(pair, spec.key + " entries are [" + spec.value_name + "] pairs");
          out.push_back(text(pair[0], spec.key)), out.push_back(text(pair[1], spec.key));
        }
        return out;
      }
    }
    return {};
  }

  // A generator parameter's values: a list, an integer range "a..b", or one value.
  std::vector<std::string> grid_values(const YAML::Node& n, const std::string& key) const {
    if (n.IsSequence()) {
      std::vector<std::string> out = list(n, "parameter grid");
      if (out.empty()) fail(n, "an empty parameter grid");
      return out;
    }
    std::string v = text(n, "generator parameter");
    size_t dots = v.find("..");
    if (dots == std::string::npos) return {v};
    long a = 0, b = 0;
    try {
      size_t used_a = 0, used_b = 0;
      a = std::stol(v.substr(0, dots), &used_a);
      b = std::stol(v.substr(dots + 2), &used_b);
      if (used_a != dots || used_b != v.size() - dots - 2) throw std::invalid_argument("");
    } catch (const std::exception&) {
      fail(n, "generator parameter '" + key + "': a range is 'first..last' in integers, got '" + v + "'");
    }
    if (b < a || b - a >= 100000) fail(n, "generator parameter '" + key + "': the range " + v + " is empty or too long");
    std::vector<std::string> out;
    for (long x = a; x <= b; ++x) out.push_back(std::to_string(x));
    return out;
  }

  // A solver entry; a parameter given as a list is a grid: one entry per combination, named
  // "name k=v ...".
  std::vector<SolverConfig> solvers(const YAML::Node& n) const {
    keys(n, {"name", "solver", "params"}, "solver entry");
    SolverConfig base;
    base.line = line(n);
    if (!n["solver"]) fail(n, "a solver entry needs 'solver'");
    base.solver = text(n["solver"], "solver");
    base.name = n["name"] ? text(n["name"], "solver name") : base.solver;
    std::vector<std::pair<std::string, std::vector<std::string>>> grid;
    if (n["params"]) {
      if (!n["params"].IsMap()) fail(n["params"], "params must be a mapping");
      for (const auto& kv : n["params"]) {
        std::string k = kv.first.as<std::string>();
        if (kv.second.IsSequence()) {
          grid.push_back({k, list(kv.second, "parameter grid")});
          if (grid.back().second.empty()) fail(kv.second, "an empty parameter grid");
        } else {
          base.params[k] = text(kv.second, "parameter");
        }
      }
    }
    std::vector<SolverConfig> out{base};
    for (const auto& [k, values] : grid) {
      std::vector<SolverConfig> next;
      for (const SolverConfig& s : out)
        for (const std::string& v : values) {
          SolverConfig t = s;
          t.params[k] = v;
          t.name += " " + k + "=" + v;
          next.push_back(t);
        }
      out = next;
    }
    for (SolverConfig& s : out) {
      std::ostringstream fp;
      fp << "name " << s.name << "\nsolver " << s.solver << "\n";
      for (const auto& [k, v] : s.params) fp << k << "=" << v << "\n";
      s.fingerprint = fp.str();
      try {
        make_solver(s.solver, s.params);
      } catch (const std::invalid_argument& e) {
        fail(n, e.what());
      }
    }
    return out;
  }
};

}  // namespace

std::vector<std::string> glob_files(const std::string& pattern) {
  glob_t found{};
  std::vector<std::string> out;
  if (::glob(pattern.c_str(), 0, nullptr, &found) == 0)
    for (size_t i = 0; i < found.gl_pathc; ++i) out.push_back(found.gl_pathv[i]);  // sorted by glob
  globfree(&found);
  return out;
}

static ExperimentConfig read_experiment_unguarded(const std::string& path) {
  Reader r(path, "experiment config");
  const YAML::Node& root = r.root();
  r.keys(root, {"name", "output", "budget", "seeds", "datasets", "solvers", "description"}, "experiment");
  ExperimentConfig c;
  c.path = path;
  {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    c.hash = stable_hash(text.str());
  }
  if (!root["name"]) throw_input_error(path, 0, "an experiment needs a 'name'");
  c.name = r.text(root["name"], "name");
  // The name is the store's folder under the output folder: one plain folder name, never a path
  // (issue 34: "../../../x" wrote three levels up).
  if (const std::string why = unsafe_folder_name(c.name); !why.empty())
    throw_input_error(path, r.line(root["name"]), "experiment name '" + c.name + "' " + why + " (it names the store's folder under 'output')");
  if (root["output"]) {
    c.output = r.text(root["output"], "output");
    if (c.output.empty()) throw_input_error(path, r.line(root["output"]), "'output' is empty (leave it out for out/, or name a folder)");
  }
  if (root["budget"]) {
    r.keys(root["budget"], {"seconds", "nodes"}, "budget");
    auto where = [&](const YAML::Node& n) { return path + ":" + std::to_string(r.line(n)); };
    if (const YAML::Node& s = root["budget"]["seconds"]) c.seconds = parse_time_budget(r.text(s, "budget seconds"), where(s));
    if (const YAML::Node& n = root["budget"]["nodes"]) c.nodes = parse_node_budget(r.text(n, "budget nodes"), where(n));
  }
  if (root["seeds"]) {
    c.seeds.clear();
    if (root["seeds"].IsScalar()) {  // a range "1..30"
      if (r.text(root["seeds"], "seeds").find("..") == std::string::npos) r.fail(root["seeds"], "seeds must be a list of numbers or a range a..b");
      for (const std::string& v : r.grid_values(root["seeds"], "seeds")) {
        if (const std::string why = seed_problem(v); !why.empty()) r.fail(root["seeds"], why);
        c.seeds.push_back(static_cast<unsigned>(std::stoul(v)));
      }
    } else {
      if (!root["seeds"].IsSequence() || root["seeds"].size() == 0) r.fail(root["seeds"], "seeds must be a list of numbers or a range a..b");
      for (const auto& s : root["seeds"]) {
        const std::string v = r.text(s, "seed");
        if (const std::string why = seed_problem(v); !why.empty()) r.fail(s, why);
        c.seeds.push_back(static_cast<unsigned>(std::stoul(v)));
      }
    }
  }
  if (!root["datasets"] || !root["datasets"].IsSequence() || root["datasets"].size() == 0)
    throw_input_error(path, 0, "an experiment needs a list of 'datasets'");
  if (!root["solvers"] || !root["solvers"].IsSequence() || root["solvers"].size() == 0)
    throw_input_error(path, 0, "an experiment needs a list of 'solvers'");
  std::set<std::string> names;
  for (const auto& d : root["datasets"]) {
    std::vector<DatasetConfig> entries;
    if (d.IsMap() && d["files"]) {
      // A glob: one dataset per matching file, named "NAME/FOLDER" after the file's folder.
      std::string pattern = r.text(d["files"], "files");
      std::vector<std::string> matches = glob_files(pattern);
      if (matches.empty()) r.fail(d["files"], "no file matches '" + pattern + "'");
      for (const std::string& m : matches) {
        YAML::Node one = YAML::Clone(d);
        one.remove("files");
        one["file"] = m;
        std::filesystem::path p(m);
        std::string label = p.parent_path().filename().string().empty() ? p.stem().string() : p.parent_path().filename().string();
        one["name"] = (d["name"] ? r.text(d["name"], "name") + "/" : std::string()) + label;
        entries.push_back(r.dataset(one));
        entries.back().line = r.line(d);
      }
    } else if (d.IsMap() && d["generate"] && d["generate"].IsMap() && d["name"]) {
      // Generator parameters given as lists or integer ranges ("1..500") are a grid: one dataset
      // per combination, named "NAME k=v ...", grouped under NAME for tables.
      // The grid's size first (issue 34: one multiplied out to millions of datasets and 7.3 GB
      // before a word): refused past kMaxGridDatasets, naming the product.
      double size = 1;
      std::string sizes;
      for (const auto& kv : d["generate"]) {
        if (!kv.second.IsSequence() && kv.second.IsScalar() && kv.second.as<std::string>().find("..") == std::string::npos) continue;
        const size_t n = r.grid_values(kv.second, kv.first.as<std::string>()).size();
        size *= static_cast<double>(n);
        sizes += (sizes.empty() ? "" : " x ") + std::to_string(n);
      }
      if (size > kMaxGridDatasets)
        r.fail(d, "the parameter grid makes " + sizes + " = " + std::to_string(static_cast<long long>(size)) + " datasets, more than " +
                      std::to_string(kMaxGridDatasets) + " (split it over several configs or shards)");
      std::vector<YAML::Node> combos = {YAML::Clone(d)};
      for (const auto& kv : d["generate"]) {
        std::string k = kv.first.as<std::string>();
        std::vector<std::string> values = r.grid_values(kv.second, k);
        if (!kv.second.IsSequence() && kv.second.as<std::string>().find("..") == std::string::npos) continue;
        std::vector<YAML::Node> next;
        for (const YAML::Node& c : combos)
          for (const std::string& v : values) {
            YAML::Node one = YAML::Clone(c);
            one["generate"][k] = v;
            one["name"] = one["name"].as<std::string>() + " " + k + "=" + v;
            next.push_back(one);
          }
        combos = next;
      }
      for (const YAML::Node& one : combos) {
        entries.push_back(r.dataset(one));
        entries.back().line = r.line(d);
      }
      for (DatasetConfig& e : entries) e.group = r.text(d["name"], "name");
    } else {
      entries.push_back(r.dataset(d));
    }
    for (DatasetConfig& e : entries) {
      if (e.group.empty()) e.group = d["name"] ? r.text(d["name"], "name") : e.name;
      if (!names.insert("d:" + e.name).second) r.fail(d, "two datasets named '" + e.name + "'");
      c.datasets.push_back(std::move(e));
    }
  }
  for (const auto& s : root["solvers"])
    for (SolverConfig& entry : r.solvers(s)) {
      if (!names.insert("s:" + entry.name).second) r.fail(s, "two solver entries named '" + entry.name + "'");
      c.solvers.push_back(std::move(entry));
    }
  // What a dataset asks of its problem that a solver entry cannot do is refused before any run.
  struct Asked {
    bool ProblemOptions::*asked;
    bool SolverCapabilities::*can;
    const char* what;  // "dataset 'x' <what>, which solver entry 'y' <cannot>"
    const char* cannot;
  };
  for (const Asked& a : {Asked{&ProblemOptions::connected, &SolverCapabilities::connected, "asks for connected states", "cannot keep"},
                         Asked{&ProblemOptions::subassemblies, &SolverCapabilities::subassemblies, "allows subassembly steps", "never takes"}})
    for (const auto& d : c.datasets)
      if (d.options.problem.*a.asked)
        for (const auto& s : c.solvers)
          if (!(find_solver(s.solver).capabilities.*a.can))
            throw_input_error(path, d.line, "dataset '" + d.name + "' " + a.what + ", which solver entry '" + s.name + "' " + a.cannot +
                                                " (solvers that do: " + solvers_with(a.can) + ")");
  for (const auto& d : c.datasets)
    for (const auto& f : d.paper)
      if (!names.count("s:" + f.solver))
        throw_input_error(path, d.line, "dataset '" + d.name + "': paper figure '" + f.figure + "' names no solver entry '" + f.solver + "'");
  const double runs = static_cast<double>(c.datasets.size()) * static_cast<double>(c.solvers.size()) * static_cast<double>(c.seeds.size());
  if (runs > kMaxGridRuns)
    throw_input_error(path, 0, std::to_string(c.datasets.size()) + " datasets x " + std::to_string(c.solvers.size()) + " solver entries x " +
                                   std::to_string(c.seeds.size()) + " seeds make more than " + std::to_string(static_cast<long long>(kMaxGridRuns)) +
                                   " runs (split the grid over several configs or shards)");
  return c;
}

ExperimentConfig load_experiment(const std::string& path) {
  return with_yaml_errors(path, [&] { return read_experiment_unguarded(path); });
}

}  // namespace apart
