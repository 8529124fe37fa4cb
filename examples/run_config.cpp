// Run an experiment config into its durable store and print the table of costs.
//   run_config CONFIG.yaml
#include <apart/core/error.h>
#include <apart/experiments/runner.h>
#include <apart/experiments/store_tables.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: run_config CONFIG.yaml\n";
    return 2;
  }
  try {
    apart::RunnerOptions options;
    options.report.on_message = [](const std::string& stage, const std::string& text) { std::cerr << stage << ": " << text << "\n"; };
    apart::ExperimentRunner runner(apart::load_experiment(argv[1]), options);
    apart::RunSummary summary = runner.run();
    std::cout << summary.ran << " runs, " << summary.resumed << " resumed, store " << summary.directory << "/runs.jsonl\n";
    apart::StoreTableOptions table;
    table.store = summary.directory + "/runs.jsonl";
    std::cout << apart::metric_table(table);
    return 0;
  } catch (const apart::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
