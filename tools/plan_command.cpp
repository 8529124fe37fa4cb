// apart plan: a disassembly plan from the blocking table by a chosen solver, printed readably
// or as JSON; the search tree as DOT for the tree searches.
#include "commands.h"
#include "input.h"
#include "plan_options.h"
#include "problem_input.h"
#include "table_input.h"

#include "core/error.h"
#include "planning/plan_report.h"
#include "planning/solver.h"

#include "precedence/dot.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

namespace apart::cli {
namespace {

struct Options {
  InputOptions input;
  TableOptions table;
  PlanningOptions planning;
  std::string solver = "bnb", dot, svg;
  std::vector<std::string> params;
  double seconds = 0;
  size_t nodes = 0;
  unsigned seed = 1;
  bool json = false, trace = false;
};

std::map<std::string, std::string> parse_params(const std::vector<std::string>& list, const std::string& path) {
  std::map<std::string, std::string> out;
  for (const std::string& item : list) {
    auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) throw_input_error(path, 0, "solver parameter needs 'name=value', got '" + item + "'");
    out[item.substr(0, eq)] = item.substr(eq + 1);
  }
  return out;
}

int run(const Options& o) {
  std::unique_ptr<Solver> solver;
  try {
    solver = make_solver(o.solver, parse_params(o.params, o.input.path));
  } catch (const std::invalid_argument& e) {
    throw_input_error(o.input.path, 0, e.what());
  }
  ProblemOptions problem_options = resolve_planning_options(o.planning, o.input.path);
  LoadedProblem loaded = load_problem(o.input, o.table, problem_options);
  const Problem& problem = *loaded.problem;
  const auto& table = loaded.table;

  SolveOptions options;
  options.budget = {o.seconds, o.nodes};
  options.seed = o.seed;
  options.progress = true;
  std::ofstream dot;
  const std::string dot_path = !o.dot.empty() ? o.dot : !o.svg.empty() ? o.svg + ".dot" : "";
  if (!dot_path.empty()) {
    dot.open(dot_path);
    if (!dot) throw_input_error(dot_path, 0, "cannot write the search tree");
    options.search_tree = &dot;
  }
  if (o.trace) options.trace = o.json ? &std::cerr : &std::cout;  // JSON keeps stdout to itself
  SolveResult result = solver->solve(problem, options);
  if (result.plan) {
    std::string invalid = validate_plan(problem, *result.plan);
    if (!invalid.empty()) throw std::logic_error("solver " + o.solver + " returned an invalid plan: " + invalid);
  }
  if (o.json) {
    nlohmann::json out = plan_json(problem, result);
    out["file"] = loaded.source;
    out["solver"] = o.solver;
    out["objective"] = objective_name(problem.objective().kind);
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "plan for " << loaded.source << ": solver " << o.solver << ", objective "
              << objective_name(problem.objective().kind) << ", " << problem.part_count() << " parts, "
              << table->cell_count() << (table->continuous() ? " direction cells" : " directions") << "\n\n";
    print_plan(std::cout, problem, result);
  }
  if (!dot_path.empty()) {
    bool drawn = dot.tellp() > 0;
    dot.close();
    if (!drawn) std::cerr << "solver " << o.solver << " has no search tree to draw\n";
    else if (!o.svg.empty() && !render_svg(dot_path, o.svg))
      std::cerr << "cannot render " << o.svg << ": Graphviz's dot is not installed (apt-get install graphviz); the DOT is in "
                << dot_path << "\n";
    else if (!o.svg.empty() && o.dot.empty())
      std::filesystem::remove(dot_path);
  }
  return result.plan ? 0 : 4;
}

}  // namespace

void add_plan_command(CLI::App& app) {
  auto* command = app.add_subcommand("plan", "a disassembly plan (and its reverse, the assembly sequence) by a chosen solver");
  static Options o;
  add_input_options(*command, o.input);
  add_table_options(*command, o.table);
  add_planning_options(*command, o.planning);
  std::string solvers;
  for (const SolverInfo& s : solver_registry()) solvers += (solvers.empty() ? "" : ", ") + s.name;
  command->add_option("--solver", o.solver, "solver: " + solvers)->capture_default_str();
  command->add_option("--param", o.params, "solver parameter name=value (repeatable; see apart solvers)");
  command->add_option("--time-limit", o.seconds, "seconds; the best plan so far is returned, marked not proven");
  command->add_option("--node-limit", o.nodes, "nodes expanded at most");
  command->add_option("--seed", o.seed, "random seed")->capture_default_str();
  command->add_flag("--json", o.json, "print the result as JSON");
  command->add_flag("--trace", o.trace, "print the solver's working where it has one (mwp, pie: the waves and every event)");
  command->add_option("--dot", o.dot, "write the search tree as Graphviz DOT (bnb)");
  command->add_option("--svg", o.svg, "render the search tree as SVG (bnb; needs Graphviz's dot)");
  on_run(command, [] { return run(o); });
}

void add_solvers_command(CLI::App& app) {
  auto* command = app.add_subcommand("solvers", "the solvers and their parameters");
  on_run(command, [] {
    for (const SolverInfo& s : solver_registry()) {
      std::cout << s.name << ": " << s.summary << "\n";
      for (const ParamSpec& p : s.params)
        std::cout << "  " << p.name << " (" << (p.type == ParamSpec::Type::boolean ? "bool" : p.type == ParamSpec::Type::integer ? "int" : "real")
                  << ", default " << p.default_value << ", range [" << p.min << ", " << p.max << "]): " << p.help << "\n";
    }
    return 0;
  });
}

}  // namespace apart::cli
