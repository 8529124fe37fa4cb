#include "experiments/runner.h"

#include "core/error.h"
#include "core/input_file.h"
#include "core/output_file.h"
#include "core/stable_hash.h"
#include "core/parallel.h"
#include "experiments/build_info.h"
#include "experiments/csv_field.h"
#include "experiments/result_store.h"
#include "pipeline/pipeline.h"
#include "planning/json_values.h"
#include "planning/plan_report.h"
#include "planning/solver.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <optional>
#include <sstream>

namespace apart {
namespace {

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
// A record's removal order as one line: an array of step names (apart-run/1), or the
// comma-joined text of records written before it.
std::string sequence_of(const nlohmann::json& record) {
  const nlohmann::json sequence = record.value("sequence", nlohmann::json());
  if (sequence.is_string()) return sequence.get<std::string>();
  std::string out;
  if (sequence.is_array())
    for (const auto& step : sequence) out += (out.empty() ? "" : ", ") + (step.is_string() ? step.get<std::string>() : step.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  return out;
}
std::string text_of(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// One cell of the grid: a solver entry and a seed on a dataset.
struct GridRun {
  const SolverConfig* solver;
  unsigned seed;
  std::string key;
  size_t index;  // in the whole grid: tables sort by it, whichever shard or order ran it
};

nlohmann::json solve_one(const ExperimentConfig& c, const DatasetConfig& d, const LoadedProblem& loaded, const GridRun& g,
                         const Reporter& report) {
  const Problem& problem = *loaded.problem;
  const SolverConfig& s = *g.solver;
  SolveOptions options;
  options.budget = {c.seconds, c.nodes};
  options.seed = g.seed;
  options.report = report;
  const SolverInfo& info = find_solver(s.solver);
  Params params(info.params, s.params, s.solver);
  SolveResult result;
  try {
    result = solve_and_validate(info, params, problem, options);
    certify_solution(loaded, result);
  } catch (const std::logic_error& e) {
    throw std::logic_error(std::string(e.what()) + " (dataset " + d.name + ")");
  }
  nlohmann::json r{{"schema", kRunSchema}, {"key", g.key}, {"grid_index", g.index}, {"experiment", c.name}, {"config_hash", c.hash}, {"dataset", d.name},
                   {"group", d.group}, {"solver_name", s.name}, {"solver", s.solver}, {"params", params.describe()}, {"seed", g.seed},
                   {"objective", objective_name(problem.objective().kind)}, {"parts", problem.part_count()},
                   {"directions", loaded.table->cell_count()}, {"table_seconds", loaded.table_seconds},
                   {"stats", stats_json(result.stats)}, {"git_revision", build_revision()},
                   {"compiler", build_compiler()}, {"libraries", library_versions()}, {"host", host_name()},
                   {"finished_at", utc_now()}};
  if (result.plan) {
    r["status"] = "plan";
    r["cost"] = result.plan->cost, r["travel_m"] = result.plan->travel, r["tool_changes"] = result.plan->tool_changes;
    r["steps"] = result.plan->steps.size();
    r["sequence"] = nlohmann::json::array();
    for (const PlanStep& step : result.plan->steps) r["sequence"].push_back(problem.step_name(step.choice()));
  } else {
    r["status"] = result.stats.proven_optimal ? "no plan" : "none found";
  }
  return r;
}

}  // namespace

std::pair<size_t, size_t> parse_shard(const std::string& text) {
  if (text.empty()) return {0, 1};
  size_t slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      size_t used_k = 0, used_n = 0;
      size_t k = std::stoul(text.substr(0, slash), &used_k), n = std::stoul(text.substr(slash + 1), &used_n);
      if (used_k == slash && used_n == text.size() - slash - 1 && n >= 1 && k >= 1 && k <= n) return {k - 1, n};
    }
  } catch (const std::exception&) {
  }
  throw_input_error("--shard", 0, "expected K/N with 1 <= K <= N, got '" + text + "'");
}

std::string run_key(const ExperimentConfig& c, const DatasetConfig& d, const SolverConfig& s, unsigned seed) {
  std::ostringstream what;
  // The build's commit is part of the key: an apart built from another commit runs the grid again
  // instead of resuming from its records (which stay in the store). Local changes ("-dirty") are
  // not: the record keeps the full revision, and resuming stays possible while a tree is edited.
  what << d.fingerprint << "\n--\n" << s.fingerprint << "\n--\nseed " << seed << " budget " << c.seconds << " " << c.nodes
       << "\nrevision " << build_commit();
  return stable_hash(what.str());
}

void write_run_tables(const ExperimentConfig& c, const std::vector<nlohmann::json>& records, const std::string& dir) {
  std::ostringstream csv, md;
  csv << "experiment,dataset,solver_name,solver,params,seed,objective,parts,directions,status,cost,travel_m,tool_changes,"
         "steps,nodes_expanded,branches_pruned,solutions_found,feasibility_tests,seconds_to_first,seconds_to_best,seconds,"
         "proven_optimal,stopped_by,table_seconds,sequence,key,git_revision\n";
  for (const auto& r : records) {
    const auto& st = r["stats"];
    csv << csv_field(c.name) << "," << csv_field(text_of(r["dataset"])) << "," << csv_field(text_of(r["solver_name"])) << "," << text_of(r["solver"])
        << "," << csv_field(text_of(r["params"])) << "," << r["seed"] << "," << text_of(r["objective"]) << "," << r["parts"] << ","
        << r["directions"] << "," << text_of(r["status"]) << "," << fixed3(r.value("cost", nlohmann::json())) << ","
        << fixed3(r.value("travel_m", nlohmann::json())) << "," << text_of(r.value("tool_changes", nlohmann::json())) << ","
        << text_of(r.value("steps", nlohmann::json())) << "," << st["nodes_expanded"] << "," << st["branches_pruned"] << ","
        << st["solutions_found"] << "," << st["feasibility_tests"] << "," << st["seconds_to_first"] << "," << st["seconds_to_best"]
        << "," << st["seconds"] << "," << (st["proven_optimal"].get<bool>() ? "true" : "false") << "," << text_of(st["stopped_by"])
        << "," << r["table_seconds"] << "," << csv_field(sequence_of(r)) << "," << text_of(r["key"]) << ","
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
       << sequence_of(r) << " |\n";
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
  write_output_file(dir + "/runs.csv", csv.str(), "run table");
  write_output_file(dir + "/results.md", md.str(), "results page");
}

ExperimentRunner::ExperimentRunner(ExperimentConfig config, RunnerOptions options)
    : config_(std::move(config)), options_(std::move(options)) {
  if (options_.shards == 0 || options_.shard >= options_.shards) throw std::invalid_argument("ExperimentRunner: shard out of range");
  if (options_.jobs == 0) throw std::invalid_argument("ExperimentRunner: jobs must be at least 1");
}

RunSummary ExperimentRunner::run() {
  const ExperimentConfig& c = config_;
  const Reporter& report = options_.report;
  const size_t shard = options_.shard, shards = options_.shards, jobs = options_.jobs;
  RunSummary summary;
  summary.directory = c.output + "/" + c.name;
  ResultStore store(summary.directory + "/runs.jsonl", options_.fresh);
  // A solver that draws no random numbers gives the same run for every seed: it runs once per
  // dataset and settings, with the first seed (its records say which).
  auto seeds_of = [&](const SolverConfig& s) {
    return find_solver(s.solver).capabilities.seeded ? c.seeds : std::vector<unsigned>{c.seeds.front()};
  };
  size_t total = 0;
  for (const SolverConfig& s : c.solvers) total += c.datasets.size() * seeds_of(s).size();
  summary.total = total;
  std::vector<std::string> order;  // keys in grid order
  size_t done = 0, index = 0;
  double busy = 0;  // seconds of finished runs, for the ETA
  std::mutex progress;
  const auto started = std::chrono::steady_clock::now();
  for (const DatasetConfig& d : c.datasets) {
    std::vector<GridRun> grid;
    for (const SolverConfig& s : c.solvers)
      for (unsigned seed : seeds_of(s)) {
        grid.push_back({&s, seed, run_key(c, d, s, seed), order.size()});
        order.push_back(grid.back().key);
      }
    std::vector<GridRun> todo;
    for (const GridRun& g : grid) {
      if (index++ % shards != shard) ++summary.elsewhere, ++done;  // another shard's run
      else if (store.has(g.key)) ++summary.resumed, ++done;
      else todo.push_back(g);
    }
    if (todo.empty()) continue;
    report.message("dataset " + d.name, "loading " + d.options.input.path);
    LoadedProblem loaded = load_problem(d.options, c.path + ":" + std::to_string(d.line), report);
    // Solver progress only when runs do not interleave.
    const Reporter solver_report = jobs == 1 ? report : Reporter{};
    parallel_for(
        todo.size(),
        [&](size_t i) {
          const GridRun& g = todo[i];
          auto start = std::chrono::steady_clock::now();
          nlohmann::json record = solve_one(c, d, loaded, g, solver_report);
          store.append(record);
          std::lock_guard lock(progress);
          busy += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          ++done, ++summary.ran;
          double eta = busy / static_cast<double>(summary.ran) * static_cast<double>(total - done) / static_cast<double>(jobs);
          std::ostringstream line;
          line << "[" << done << "/" << total << "] " << d.name << " x " << g.solver->name << " (seed " << g.seed << "): "
               << text_of(record["status"]) << (record.contains("cost") ? " " + fixed3(record["cost"]) : "") << ", ETA "
               << std::fixed << std::setprecision(0) << eta << " s";
          report.progress("run", done, total);
          report.message("run", line.str());
        },
        jobs);
  }
  if (summary.resumed)
    report.message("run", "resumed: " + std::to_string(summary.resumed) + " of " + std::to_string(total) + " runs were already in " +
                              store.path());
  if (summary.elsewhere)
    report.message("run", "shard " + std::to_string(shard + 1) + "/" + std::to_string(shards) + ": " +
                              std::to_string(summary.elsewhere) + " runs left to the other shards");
  for (const std::string& key : order)
    if (store.has(key)) summary.records.push_back(store.get(key));
  write_run_tables(c, summary.records, summary.directory);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return summary;
}

}  // namespace apart
