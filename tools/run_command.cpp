// apart run: an experiment config's grid (datasets x solvers x seeds). Each finished run's record
// goes durably into the store OUT/NAME/runs.jsonl; a rerun skips the runs already there (resume
// after a kill) unless --fresh. Then runs.csv and results.md are written from the store, in grid
// order. Every plan is re-checked by the validator.
#include "commands.h"
#include "experiment_config.h"
#include "problem_input.h"
#include "result_store.h"

#include "core/error.h"
#include "core/parallel.h"
#include "planning/plan_report.h"
#include "planning/solver.h"

#include <unistd.h>

#include <CGAL/version.h>
#include <boost/version.hpp>
#include <gmp.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#ifdef APART_WITH_STEP
#include "step/step_import.h"
#endif
#include "git_revision.h"  // APART_GIT_REVISION, written at build time
#ifndef APART_GIT_REVISION
#define APART_GIT_REVISION "unknown"
#endif

namespace apart::cli {
namespace {

struct RunOptions {
  std::string path, shard;
  bool fresh = false;
  size_t jobs = 1;
};

// "K/N": this machine runs the grid's runs whose index is K-1 modulo N.
std::pair<size_t, size_t> parse_shard(const std::string& text) {
  if (text.empty()) return {0, 1};
  size_t slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      size_t k = std::stoul(text.substr(0, slash)), n = std::stoul(text.substr(slash + 1));
      if (n >= 1 && k >= 1 && k <= n) return {k - 1, n};
    }
  } catch (const std::exception&) {
  }
  throw_input_error("--shard", 0, "expected K/N with 1 <= K <= N, got '" + text + "'");
}

std::string fixed3(const nlohmann::json& v) {
  if (v.is_null()) return "";
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << v.get<double>();
  return s.str();
}
std::string seconds_text(double v) {
  if (v < 0) return "-";
  std::ostringstream s;
  s << std::setprecision(3) << v;
  return s.str();
}
std::string csv_field(const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) return v;
  std::string out = "\"";
  for (char c : v) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
std::string text_of(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

std::string host_name() {
  char name[256] = {0};
  return gethostname(name, sizeof name - 1) == 0 ? name : "unknown";
}

nlohmann::json library_versions() {
  nlohmann::json v{{"cgal", CGAL_VERSION_STR}, {"boost", BOOST_LIB_VERSION}, {"gmp", gmp_version}};
#ifdef APART_WITH_STEP
  v["opencascade"] = opencascade_version();
#endif
  return v;
}

std::string utc_now() {
  std::time_t t = std::time(nullptr);
  char out[32];
  std::strftime(out, sizeof out, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return out;
}

void write_tables(const ExperimentConfig& c, const std::vector<nlohmann::json>& records, const std::string& dir) {
  std::ofstream csv(dir + "/runs.csv"), md(dir + "/results.md");
  if (!csv || !md) throw_input_error(dir, 0, "cannot write the results");
  csv << "experiment,dataset,solver_name,solver,params,seed,objective,parts,directions,status,cost,travel_m,tool_changes,"
         "steps,nodes_expanded,branches_pruned,solutions_found,feasibility_tests,seconds_to_first,seconds_to_best,seconds,"
         "proven_optimal,stopped_by,table_seconds,sequence,key,git_revision\n";
  for (const auto& r : records) {
    const auto& st = r["stats"];
    csv << csv_field(c.name) << "," << csv_field(r["dataset"]) << "," << csv_field(r["solver_name"]) << "," << text_of(r["solver"])
        << "," << csv_field(r["params"]) << "," << r["seed"] << "," << text_of(r["objective"]) << "," << r["parts"] << ","
        << r["directions"] << "," << text_of(r["status"]) << "," << fixed3(r.value("cost", nlohmann::json())) << ","
        << fixed3(r.value("travel_m", nlohmann::json())) << "," << text_of(r.value("tool_changes", nlohmann::json())) << ","
        << text_of(r.value("steps", nlohmann::json())) << "," << st["nodes_expanded"] << "," << st["branches_pruned"] << ","
        << st["solutions_found"] << "," << st["feasibility_tests"] << "," << st["seconds_to_first"] << "," << st["seconds_to_best"]
        << "," << st["seconds"] << "," << (st["proven_optimal"].get<bool>() ? "true" : "false") << "," << text_of(st["stopped_by"])
        << "," << r["table_seconds"] << "," << csv_field(r.value("sequence", std::string())) << "," << text_of(r["key"]) << ","
        << text_of(r["git_revision"]) << "\n";
  }
  md << "# " << c.name << "\n\nFrom `apart run " << c.path << "`: " << records.size() << " runs. Costs in the objective's units"
     << " (costa: metres + penalty per tool change); times in seconds of solver time (the blocking table is built once per"
     << " dataset, its time in `runs.csv`).\n\n";
  md << "| dataset | solver | cost | travel m | tool changes | removals | nodes | pruned | solutions | feasibility tests | first s | best s | total s | proven | plan |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : records) {
    const auto& st = r["stats"];
    bool plan = r["status"] == "plan";
    std::string stopped = text_of(st["stopped_by"]);
    md << "| " << text_of(r["dataset"]) << " | " << text_of(r["solver_name"])
       << (c.seeds.size() > 1 ? " (seed " + text_of(r["seed"]) + ")" : "") << " | "
       << (plan ? fixed3(r["cost"]) : text_of(r["status"])) << " | " << (plan ? fixed3(r["travel_m"]) : "") << " | "
       << (plan ? text_of(r["tool_changes"]) : "") << " | " << (plan ? text_of(r["steps"]) : "") << " | " << st["nodes_expanded"]
       << " | " << st["branches_pruned"] << " | " << st["solutions_found"] << " | " << st["feasibility_tests"] << " | "
       << seconds_text(st["seconds_to_first"]) << " | " << seconds_text(st["seconds_to_best"]) << " | "
       << seconds_text(st["seconds"]) << " | "
       << (st["proven_optimal"].get<bool>() ? "yes" : "no" + (stopped.empty() ? "" : " (" + stopped + ")")) << " | "
       << r.value("sequence", std::string()) << " |\n";
  }
  bool any_paper = false;
  for (const DatasetConfig& d : c.datasets) any_paper = any_paper || !d.paper.empty();
  if (any_paper) {
    md << "\n## Beside the paper\n\nA figure matches (yes) when ours equals it to the precision the paper printed.\n\n"
       << "| dataset | figure | paper | ours | match |\n|---|---|---|---|---|\n";
    for (const DatasetConfig& d : c.datasets)
      for (const auto& f : d.paper) {
        const nlohmann::json* record = nullptr;
        for (const auto& r : records)
          if (r["dataset"] == d.name && r["solver_name"] == f.solver) record = &r;
        std::optional<double> ours;
        if (const nlohmann::json* v = record ? record_value(*record, f.metric) : nullptr; v && v->is_number()) ours = v->get<double>();
        // Half a unit of the printed value's last digit.
        size_t dot = f.value.find('.');
        int decimals = dot == std::string::npos ? 0 : static_cast<int>(f.value.size() - dot - 1);
        double paper = std::stod(f.value), tolerance = 0.5 * std::pow(10.0, -decimals);
        std::ostringstream ours_text;
        if (ours) ours_text << std::fixed << std::setprecision(decimals) << *ours;
        md << "| " << d.name << " | " << f.figure << " | " << f.value << " | " << (ours ? ours_text.str() : "-") << " | "
           << (ours && std::abs(*ours - paper) <= tolerance + 1e-12 ? "yes" : "no") << " |\n";
      }
  }
}

// One cell of the grid: a solver entry and a seed on a dataset.
struct GridRun {
  const SolverConfig* solver;
  unsigned seed;
  std::string key;
  size_t index;  // in the whole grid: tables sort by it, whichever shard or order ran it
};

std::string run_key(const ExperimentConfig& c, const DatasetConfig& d, const SolverConfig& s, unsigned seed) {
  std::ostringstream what;
  // The build's revision is part of the key: a rebuilt apart runs the grid again instead of
  // resuming from another revision's records (which stay in the store).
  what << d.fingerprint << "\n--\n" << s.fingerprint << "\n--\nseed " << seed << " budget " << c.seconds << " " << c.nodes
       << "\nrevision " << APART_GIT_REVISION;
  return stable_hash(what.str());
}

nlohmann::json solve_one(const ExperimentConfig& c, const DatasetConfig& d, const LoadedProblem& loaded, const GridRun& g,
                         bool progress) {
  const Problem& problem = *loaded.problem;
  const SolverConfig& s = *g.solver;
  SolveOptions options;
  options.budget = {c.seconds, c.nodes};
  options.seed = g.seed;
  options.progress = progress;
  const SolverInfo& info = find_solver(s.solver);
  Params params(info.params, s.params, s.solver);
  SolveResult result = info.make(params)->solve(problem, options);
  nlohmann::json r{{"key", g.key}, {"grid_index", g.index}, {"experiment", c.name}, {"config_hash", c.hash}, {"dataset", d.name},
                   {"group", d.group}, {"solver_name", s.name}, {"solver", s.solver}, {"params", params.describe()}, {"seed", g.seed},
                   {"objective", objective_name(problem.objective().kind)}, {"parts", problem.part_count()},
                   {"directions", loaded.table->cell_count()}, {"table_seconds", loaded.table_seconds},
                   {"stats", stats_json(result.stats)}, {"git_revision", APART_GIT_REVISION},
                   {"compiler", __VERSION__}, {"libraries", library_versions()}, {"host", host_name()},
                   {"finished_at", utc_now()}};
  if (result.plan) {
    std::string invalid = validate_plan(problem, *result.plan);
    if (!invalid.empty()) throw std::logic_error("solver " + s.name + " returned an invalid plan on " + d.name + ": " + invalid);
    r["status"] = "plan";
    r["cost"] = result.plan->cost, r["travel_m"] = result.plan->travel, r["tool_changes"] = result.plan->tool_changes;
    r["steps"] = result.plan->steps.size(), r["sequence"] = sequence_text(problem, *result.plan);
  } else {
    r["status"] = result.stats.proven_optimal ? "no plan" : "none found";
  }
  return r;
}

int run(const RunOptions& o) {
  ExperimentConfig c = load_experiment(o.path);
  const auto [shard, shards] = parse_shard(o.shard);
  const std::string dir = c.output + "/" + c.name;
  ResultStore store(dir + "/runs.jsonl", o.fresh);
  const size_t total = c.datasets.size() * c.solvers.size() * c.seeds.size();
  std::vector<std::string> order;  // keys in grid order
  size_t done = 0, skipped = 0, index = 0, elsewhere = 0;
  double busy = 0;  // seconds of finished runs, for the ETA
  std::mutex progress;
  const auto started = std::chrono::steady_clock::now();
  for (const DatasetConfig& d : c.datasets) {
    std::vector<GridRun> grid;
    for (const SolverConfig& s : c.solvers)
      for (unsigned seed : c.seeds) {
        grid.push_back({&s, seed, run_key(c, d, s, seed), order.size()});
        order.push_back(grid.back().key);
      }
    std::vector<GridRun> todo;
    for (const GridRun& g : grid) {
      if (index++ % shards != shard) ++elsewhere, ++done;  // another shard's run
      else if (store.has(g.key)) ++skipped, ++done;
      else todo.push_back(g);
    }
    if (todo.empty()) continue;
    std::cerr << "dataset " << d.name << ": loading " << d.input.path << "\n";
    LoadedProblem loaded = load_problem(d.input, d.table, resolve_planning_options(d.planning, c.path), d.threaded,
                                        c.path + ":" + std::to_string(d.line));
    parallel_for(
        todo.size(),
        [&](size_t i) {
          const GridRun& g = todo[i];
          auto start = std::chrono::steady_clock::now();
          nlohmann::json record = solve_one(c, d, loaded, g, o.jobs == 1);
          store.append(record);
          std::lock_guard lock(progress);
          busy += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          ++done;
          size_t ran = done - skipped - elsewhere;
          double eta = ran ? busy / static_cast<double>(ran) * static_cast<double>(total - done) / static_cast<double>(o.jobs) : 0;
          std::cerr << "[" << done << "/" << total << "] " << d.name << " x " << g.solver->name << " (seed " << g.seed << "): "
                    << text_of(record["status"]) << (record.contains("cost") ? " " + fixed3(record["cost"]) : "") << ", ETA "
                    << std::fixed << std::setprecision(0) << eta << " s\n" << std::defaultfloat;
        },
        o.jobs);
  }
  if (skipped) std::cerr << "resumed: " << skipped << " of " << total << " runs were already in " << store.path() << "\n";
  if (elsewhere) std::cerr << "shard " << shard + 1 << "/" << shards << ": " << elsewhere << " runs left to the other shards\n";
  std::vector<nlohmann::json> records;  // the grid's records this store holds, in grid order
  for (const std::string& key : order)
    if (store.has(key)) records.push_back(store.get(key));
  write_tables(c, records, dir);
  std::ifstream md(dir + "/results.md");
  std::cout << md.rdbuf();
  std::cerr << "wrote " << dir << "/runs.jsonl (the store), runs.csv, results.md in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() << " s\n";
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto* command = app.add_subcommand("run", "run an experiment config: datasets x solvers x seeds into a durable store; CSV and Markdown tables");
  static RunOptions o;
  command->add_option("config", o.path, "experiment config (YAML)")->required();
  command->add_flag("--fresh", o.fresh, "empty the store first instead of resuming");
  command->add_option("--jobs", o.jobs, "runs in parallel (within a dataset)")->capture_default_str()->check(CLI::Range(1, 256));
  command->add_option("--shard", o.shard, "K/N: run only every N-th run of the grid, starting at the K-th (join with apart merge)");
  on_run(command, [] { return run(o); });
}

}  // namespace apart::cli
