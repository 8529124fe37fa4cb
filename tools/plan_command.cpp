// apart plan: a disassembly plan from the blocking table by a chosen solver, printed readably
// or as JSON; the search tree as DOT for the tree searches.
#include "commands.h"
#include "option_spelling_stream.h"
#include "pipeline_flags.h"
#include "terminal_report.h"

#include "core/error.h"
#include "core/input_file.h"  // system_reason
#include "pipeline/input_defaults.h"
#include "pipeline/option_schema.h"
#include "pipeline/plan_fallbacks.h"
#include "pipeline/pipeline.h"
#include "reports/plan_document.h"
#include "planning/solver.h"
#include "precedence/dot.h"

#include <algorithm>
#include <CLI/CLI.hpp>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

namespace apart::cli {
namespace {

struct Options {
  explicit Options(CLI::App& command) : flags(command, {OptionGroup::input, OptionGroup::table, OptionGroup::planning}) {}
  PipelineFlags flags;
  std::string solver = "bnb", dot, svg;
  std::vector<std::string> params;
  std::string seconds = "0", nodes = "0";
  unsigned seed = 1;
  bool json = false, trace = false, strict = false;
  CLI::Option* seed_option = nullptr;
  CLI::Option* time_limit_option = nullptr;
};

std::map<std::string, std::string> parse_params(const std::vector<std::string>& list) {
  std::map<std::string, std::string> out;
  for (const std::string& item : list) {
    auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) throw_input_error("--param", 0, "solver parameter needs 'name=value', got '" + item + "'");
    out[item.substr(0, eq)] = item.substr(eq + 1);
  }
  return out;
}

int run(const Options& o) {
  const Reporter report = terminal_reporter();
  std::vector<InputDefault> defaults;
  // An unknown solver is refused below, once the input is named.
  const bool keeps_connected = std::none_of(solver_registry().begin(), solver_registry().end(), [&](const SolverInfo& s) {
    return s.name == o.solver && !s.capabilities.connected;
  });
  const PipelineOptions pipeline = o.flags.options_with_input_defaults(o.strict, true, report, &defaults, keeps_connected);
  const std::string& path = pipeline.input.path;
  // The solver, its parameters and what it can do are checked before any geometry is loaded.
  const SolverInfo* info = nullptr;
  Params params;
  SolveOptions options;
  std::ofstream dot;
  const std::string dot_path = !o.dot.empty() ? o.dot : !o.svg.empty() ? o.svg + ".dot" : "";
  options.budget = {parse_time_budget(o.seconds, "--time-limit"), parse_node_budget(o.nodes, "--node-limit")};
  // A bare STEP input plans within a default budget: the best plan found by then, with the lower
  // bound the search proved, instead of a run without end (the 26-part endstop board ran past 240 s).
  const bool default_budget = !defaults.empty() && o.time_limit_option->count() == 0 && o.nodes == "0";
  if (default_budget) {
    options.budget.seconds = kBareStepSeconds;
    report.message("defaults", "a time limit of " + std::to_string(static_cast<int>(kBareStepSeconds)) +
                                   " s: then the best plan so far, with its lower bound (--time-limit 0: none)");
  }
  std::map<std::string, std::string> given_params = parse_params(o.params);
  const std::vector<std::string> default_params = add_default_solver_params(!defaults.empty(), o.solver, given_params);
  if (!default_params.empty()) {
    std::string flags;
    for (const std::string& p : default_params) flags += " --param " + p;
    report.message("defaults", "the branch-and-bound's bounds beyond the paper:" + flags + " (a --param of its own name sets one)");
  }
  try {
    info = &find_solver(o.solver);
    params = Params(info->params, given_params, o.solver);
    options.search_tree = dot_path.empty() ? nullptr : &dot;
    options.trace = o.trace ? &std::cout : nullptr;
    check_solve_options(*info, options);
    if (o.seed_option->count() > 0 && !info->capabilities.seeded)
      throw CLI::ValidationError("--seed", "solver '" + o.solver + "' is deterministic: a seed does not change its plan (randomised solvers: " +
                                               solvers_with(&SolverCapabilities::seeded) + ")");
    check_connected(*info, pipeline.problem.connected);
    check_subassemblies(*info, pipeline.problem.subassemblies);
  } catch (const std::invalid_argument& e) {
    throw_input_error(path, 0, e.what());
  }
  LoadedProblem loaded = load_problem(pipeline, "", report);
  const Problem& problem = *loaded.problem;  // (replaced below only by a fallback, in place)

  // Srinivasan & Gadh's wave propagation reaches targets; without any it is outside its method.
  std::string selective_note;
  if (info->capabilities.selective && !problem.selective())
    selective_note = o.solver + " plans selective disassembly (Srinivasan & Gadh 2000): name the parts to reach with --targets; "
                     "without targets every part that is not fixed is one, and it may find no plan where one exists "
                     "(complete disassembly: " + solvers_with(&SolverCapabilities::proves_optimality) + ", greedy, beam)";
  if (!selective_note.empty()) report.message("plan", selective_note);
  options.seed = o.seed;
  options.report = report;
  if (!dot_path.empty()) {
    dot.open(dot_path);
    if (!dot) throw_input_error(dot_path, 0, "cannot write the search tree");
  }
  if (o.trace) options.trace = o.json ? &std::cerr : &std::cout;  // JSON keeps stdout to itself
  // A bare STEP input plans again after a proof that no plan exists (pipeline/plan_fallbacks.h):
  // with subassembly steps, with the passing reading of unexplained overlaps, on continuous cells;
  // an option given for one takes charge of it.
  const auto given = o.flags.given_values();
  const FallbackPermissions allowed = fallbacks_allowed(!defaults.empty(), info->capabilities.subassemblies, [&](const std::string& key) {
    return std::any_of(given.begin(), given.end(), [&](const auto& g) { return g.first == key; });
  });
  FallbacksTaken taken;
  auto solve = [&](const Problem& p) { return solve_and_validate(*info, params, p, options); };
  const SolveResult result = solve_with_fallbacks(loaded, pipeline, solve, allowed, taken, report);
  certify_solution(loaded, result);  // the mesh engine at every step's direction: a mismatch is an internal error
  // A complete disassembly separates every part: each subassembly a step takes out is planned apart.
  const std::vector<BenchPlan> benches =
      result.plan ? plan_benches(loaded, *result.plan, solve, report, allowed.unconnected) : std::vector<BenchPlan>{};
  if (!dot_path.empty()) {  // the tree streams to disk while the solver runs: a full disk shows here
    errno = 0;
    dot.close();
    if (dot.fail()) throw_input_error(dot_path, 0, "cannot write the search tree: " + system_reason(errno ? errno : EIO));
  }
  PlanProvenance how;  // how the plan was made, by config key, so that it can be made again
  how.path = path;
  how.given = o.flags.given_values();
  how.given.push_back({"solver", {o.solver}});
  if (!o.params.empty()) how.given.push_back({"params", o.params});
  if (info->capabilities.seeded) how.given.push_back({"seed", {std::to_string(o.seed)}});
  how.defaults = defaults;
  if (default_budget) how.default_time_limit = kBareStepSeconds;
  how.default_params = default_params;
  how.subassembly_fallback = taken.subassemblies;
  how.overlap_fallback = taken.passing;
  how.cells_fallback = taken.cells;
  how.connected_fallback = taken.unconnected;
  how.solver = o.solver;
  how.note = selective_note;
  if (o.json) print_json_document(plan_document_json(planned_input(loaded), result, how, benches));
  else print_plan_document(std::cout, planned_input(loaded), result, how, benches);
  if (!dot_path.empty()) {
    // --svg asked for a picture: not drawn is an error (exit 2) with Graphviz's reason, the DOT kept.
    const std::string why = o.svg.empty() ? "" : render_svg(dot_path, o.svg);
    if (!why.empty()) throw_input_error(o.svg, 0, "cannot render the search tree: " + why + "; the DOT is in " + dot_path);
    if (!o.svg.empty() && o.dot.empty()) std::filesystem::remove(dot_path);
  }
  return result.plan ? 0 : 4;
}

}  // namespace

void add_plan_command(CLI::App& app) {
  auto* command = app.add_subcommand("plan", "a disassembly plan (and its reverse, the assembly sequence) by a chosen solver");
  auto o = std::make_shared<Options>(*command);
  std::string solvers;
  for (const SolverInfo& s : solver_registry()) solvers += (solvers.empty() ? "" : ", ") + s.name;
  command->add_option("--solver", o->solver, "solver: " + solvers)->capture_default_str();
  command->add_option("--param", o->params, "solver parameter name=value (repeatable; see apart solvers)");
  o->time_limit_option = command->add_option("--time-limit", o->seconds,
                                             "seconds; the best plan so far is returned, marked not proven (a bare STEP input: 15 "
                                             "unless given; 0: none)");
  command->add_option("--node-limit", o->nodes, "nodes expanded at most");
  // Which solvers an option applies to, from the registry; given to another solver, it is refused.
  auto for_solvers = [](bool SolverCapabilities::*capability) { return " [" + solvers_with(capability) + "]"; };
  o->seed_option = command->add_option("--seed", o->seed, "random seed" + for_solvers(&SolverCapabilities::seeded))
                       ->capture_default_str()
                       ->check(CLI::Validator([](std::string& text) { return seed_problem(text); }, "0..4294967295"));
  command->add_flag("--json", o->json, "print the result as JSON");
  command->add_flag("--strict", o->strict,
                    "no defaults fitted to the input (a bare STEP file otherwise gets joints inferred, the base, every repair, a "
                    "clearance from its chord error and the CAD and cube directions)");
  command->add_flag("--trace", o->trace, "print the solver's working" + for_solvers(&SolverCapabilities::trace));
  command->add_option("--dot", o->dot, "write the search tree as Graphviz DOT" + for_solvers(&SolverCapabilities::search_tree));
  command->add_option("--svg", o->svg, "render the search tree as SVG (needs Graphviz's dot)" + for_solvers(&SolverCapabilities::search_tree));
  on_run(command, [o] { return run(*o); });
}

void add_solvers_command(CLI::App& app) {
  auto* command = app.add_subcommand("solvers", "the solvers, what they can do, and their parameters");
  on_run(command, [] {
    for (const SolverInfo& s : solver_registry()) {
      const SolverCapabilities& c = s.capabilities;
      std::string can;
      auto add = [&](bool yes, const char* what) {
        if (yes) can += (can.empty() ? "" : ", ") + std::string(what);
      };
      add(c.proves_optimality, "proves optimality");
      add(c.search_tree, "draws its search tree (--dot)");
      add(c.trace, "traces (--trace)");
      add(c.seeded, "randomised (--seed)");
      add(c.subassemblies, "subassembly steps");
      add(c.connected, "connected states (--connected)");
      std::string minimises = "every objective";
      if (!c.minimises.empty()) {
        minimises.clear();
        for (ObjectiveKind k : c.minimises) minimises += (minimises.empty() ? "" : ", ") + std::string(objective_name(k));
        minimises += " (plans by its own rule otherwise)";
      }
      std::cout << s.name << ": " << s.summary << "\n  minimises " << minimises << (can.empty() ? "" : "; " + can) << "\n";
      for (const ParamSpec& p : s.params)
        std::cout << "  " << p.name << " (" << (p.type == ParamSpec::Type::boolean ? "bool" : p.type == ParamSpec::Type::integer ? "int" : "real")
                  << ", default " << p.default_value << ", range [" << p.min << ", " << p.max << "]): " << p.help << "\n";
    }
    return 0;
  });
}

}  // namespace apart::cli
