// apart run: an experiment config's grid (datasets x solvers x seeds), one record per run in
// CSV and JSON lines, and a Markdown table; every plan is re-checked by the validator.
#include "commands.h"
#include "experiment_config.h"
#include "problem_input.h"

#include "core/error.h"
#include "planning/plan_report.h"
#include "planning/solver.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace apart::cli {
namespace {

namespace fs = std::filesystem;

struct Record {
  std::string dataset, solver_name, solver, params, objective, status, sequence;
  unsigned seed;
  size_t parts, directions;
  double table_seconds;
  std::optional<Plan> plan;
  Stats stats;
};

std::string fixed3(double v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << v;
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

nlohmann::json record_json(const std::string& experiment, const Record& r) {
  nlohmann::json j{{"experiment", experiment}, {"dataset", r.dataset}, {"solver_name", r.solver_name}, {"solver", r.solver},
                   {"params", r.params}, {"seed", r.seed}, {"objective", r.objective}, {"parts", r.parts},
                   {"directions", r.directions}, {"table_seconds", r.table_seconds}, {"status", r.status},
                   {"stats", stats_json(r.stats)}};
  if (r.plan) {
    j["cost"] = r.plan->cost, j["travel_m"] = r.plan->travel, j["tool_changes"] = r.plan->tool_changes;
    j["steps"] = r.plan->steps.size(), j["sequence"] = r.sequence;
  }
  return j;
}

void write_outputs(const ExperimentConfig& c, const std::vector<Record>& records, const std::string& dir) {
  fs::create_directories(dir);
  std::ofstream csv(dir + "/runs.csv"), jsonl(dir + "/runs.jsonl"), md(dir + "/results.md");
  if (!csv || !jsonl || !md) throw_input_error(dir, 0, "cannot write the results");
  csv << "experiment,dataset,solver_name,solver,params,seed,objective,parts,directions,status,cost,travel_m,tool_changes,"
         "steps,nodes_expanded,branches_pruned,solutions_found,feasibility_tests,seconds_to_first,seconds_to_best,seconds,"
         "proven_optimal,stopped_by,table_seconds,sequence\n";
  for (const Record& r : records) {
    csv << csv_field(c.name) << "," << csv_field(r.dataset) << "," << csv_field(r.solver_name) << "," << r.solver << ","
        << csv_field(r.params) << "," << r.seed << "," << r.objective << "," << r.parts << "," << r.directions << "," << r.status
        << "," << (r.plan ? fixed3(r.plan->cost) : "") << "," << (r.plan ? fixed3(r.plan->travel) : "") << ","
        << (r.plan ? std::to_string(r.plan->tool_changes) : "") << "," << (r.plan ? std::to_string(r.plan->steps.size()) : "")
        << "," << r.stats.nodes_expanded << "," << r.stats.branches_pruned << "," << r.stats.solutions_found << ","
        << r.stats.feasibility_tests << "," << r.stats.seconds_to_first << "," << r.stats.seconds_to_best << ","
        << r.stats.seconds << "," << (r.stats.proven_optimal ? "true" : "false") << "," << r.stats.stopped_by << ","
        << r.table_seconds << "," << csv_field(r.sequence) << "\n";
    jsonl << record_json(c.name, r).dump() << "\n";
  }
  md << "# " << c.name << "\n\nFrom `apart run " << c.path << "`: " << records.size() << " runs. Costs in the objective's units"
     << " (costa: metres + penalty per tool change); times in seconds of solver time (the blocking table is built once per"
     << " dataset, its time in `runs.csv`).\n\n";
  md << "| dataset | solver | cost | travel m | tool changes | removals | nodes | pruned | solutions | feasibility tests | first s | best s | total s | proven | plan |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Record& r : records) {
    md << "| " << r.dataset << " | " << r.solver_name << (c.seeds.size() > 1 ? " (seed " + std::to_string(r.seed) + ")" : "")
       << " | " << (r.plan ? fixed3(r.plan->cost) : r.status) << " | " << (r.plan ? fixed3(r.plan->travel) : "")
       << " | " << (r.plan ? std::to_string(r.plan->tool_changes) : "") << " | "
       << (r.plan ? std::to_string(r.plan->steps.size()) : "") << " | " << r.stats.nodes_expanded << " | "
       << r.stats.branches_pruned << " | " << r.stats.solutions_found << " | " << r.stats.feasibility_tests << " | "
       << seconds_text(r.stats.seconds_to_first)
       << " | " << seconds_text(r.stats.seconds_to_best) << " | " << seconds_text(r.stats.seconds) << " | "
       << (r.stats.proven_optimal ? "yes" : "no" + (r.stats.stopped_by.empty() ? "" : " (" + r.stats.stopped_by + ")"))
       << " | " << r.sequence << " |\n";
  }
  bool any_paper = false;
  for (const DatasetConfig& d : c.datasets) any_paper = any_paper || !d.paper.empty();
  if (any_paper) {
    md << "\n## Figures from the paper, for comparison\n\n";
    for (const DatasetConfig& d : c.datasets) {
      if (d.paper.empty()) continue;
      md << "- **" << d.name << "**:";
      for (size_t i = 0; i < d.paper.size(); ++i) md << (i ? ";" : "") << " " << d.paper[i].first << " " << d.paper[i].second;
      md << "\n";
    }
  }
}

int run(const std::string& path) {
  ExperimentConfig c = load_experiment(path);
  std::vector<Record> records;
  const size_t total = c.datasets.size() * c.solvers.size() * c.seeds.size();
  size_t done = 0;
  for (const DatasetConfig& d : c.datasets) {
    std::cerr << "dataset " << d.name << ": loading " << d.input.path << "\n";
    LoadedProblem loaded = load_problem(d.input, d.table, resolve_planning_options(d.planning, c.path), d.threaded,
                                        c.path + ":" + std::to_string(d.line));
    const Problem& problem = *loaded.problem;
    const auto& table = loaded.table;
    const double table_seconds = loaded.table_seconds;
    for (const SolverConfig& s : c.solvers)
      for (unsigned seed : c.seeds) {
        std::cerr << "[" << ++done << "/" << total << "] " << d.name << " x " << s.name << " (seed " << seed << ")\n";
        SolveOptions options;
        options.budget = {c.seconds, c.nodes};
        options.seed = seed;
        options.progress = true;
        const SolverInfo& info = find_solver(s.solver);
        SolveResult result = info.make(Params(info.params, s.params, s.solver))->solve(problem, options);
        Record r{d.name, s.name, s.solver, Params(info.params, s.params, s.solver).describe(),
                 objective_name(problem.objective().kind), "", "", seed, problem.part_count(), table->cell_count(),
                 table_seconds, result.plan, result.stats};
        if (result.plan) {
          std::string invalid = validate_plan(problem, *result.plan);
          if (!invalid.empty()) throw std::logic_error("solver " + s.name + " returned an invalid plan on " + d.name + ": " + invalid);
          r.status = "plan";
          r.sequence = sequence_text(problem, *result.plan);
        } else {
          r.status = result.stats.proven_optimal ? "no plan" : "none found";
        }
        records.push_back(std::move(r));
      }
  }
  std::string dir = c.output + "/" + c.name;
  write_outputs(c, records, dir);
  std::ifstream md(dir + "/results.md");
  std::cout << md.rdbuf();
  std::cerr << "wrote " << dir << "/runs.csv, runs.jsonl, results.md\n";
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto* command = app.add_subcommand("run", "run an experiment config: datasets x solvers x seeds, results as CSV, JSON lines, Markdown");
  static std::string path;
  command->add_option("config", path, "experiment config (YAML)")->required();
  on_run(command, [] { return run(path); });
}

}  // namespace apart::cli
