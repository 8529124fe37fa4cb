// The blocking table of an assembly and a plan from two solvers on the same Problem.
//   plan_two_solvers FILE [KEY=VALUE ...]
// KEY is any option of the pipeline's schema, as in an experiment config (directions=cad,
// clearance=0.2, exclude=A,B, fixed=C, tools=FILE, objective=removals, ...). For example the
// Costa 2018 starter motor:
//   plan_two_solvers datasets/costa2018-starter-motor/StarterMotor.step deflection=0.1 repair=all \
//     clearance=0.2 directions=cad exclude=Shaft-1,Pinon-1,RubberStopper-1 fixed=DriveGearCasing-1 \
//     tools=datasets/costa2018-starter-motor/tools.txt
#include <apart/core/error.h>
#include <apart/pipeline/option_schema.h>
#include <apart/pipeline/pipeline.h>
#include <apart/planning/plan_report.h>
#include <apart/planning/solver.h>

#include <iostream>
#include <sstream>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: plan_two_solvers FILE [KEY=VALUE ...]\n";
    return 2;
  }
  try {
    apart::PipelineOptions options;
    options.input.path = argv[1];
    for (int i = 2; i < argc; ++i) {
      std::string arg = argv[i];
      size_t eq = arg.find('=');
      const apart::OptionSpec* spec = eq == std::string::npos ? nullptr : apart::find_option_by_key(arg.substr(0, eq));
      if (!spec) throw apart::InputError("'" + arg + "' is no KEY=VALUE of the pipeline's options");
      std::vector<std::string> values;
      std::istringstream items(arg.substr(eq + 1));
      for (std::string item; std::getline(items, item, ',');) values.push_back(item);
      if (spec->arity == apart::OptionArity::value || spec->arity == apart::OptionArity::flag) values = {arg.substr(eq + 1)};
      spec->apply(options, values, spec->key);
    }
    apart::LoadedProblem loaded = apart::load_problem(options);
    std::cout << loaded.problem->part_count() << " parts, " << loaded.table->cell_count() << " directions\n";
    for (const char* solver : {"bnb", "exact"}) {
      apart::SolveResult r = apart::solve_and_validate(solver, {}, *loaded.problem, {});
      if (!r.plan) {
        std::cout << solver << ": no plan\n";
        continue;
      }
      std::cout << solver << ": cost " << r.plan->cost << (r.stats.proven_optimal ? " (proven optimal)" : "") << ", "
                << apart::sequence_text(*loaded.problem, *r.plan) << "\n";
    }
    return 0;
  } catch (const apart::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
