// apart run: an experiment config's grid (datasets x solvers x seeds) through the library's
// ExperimentRunner; prints results.md and where the store and tables are.
#include "commands.h"
#include "option_spelling_stream.h"
#include "terminal_report.h"

#include "experiments/runner.h"

#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>
#include <memory>

namespace apart::cli {

void add_run_command(CLI::App& app) {
  auto* command = app.add_subcommand("run", "run an experiment config: datasets x solvers x seeds into a durable store; CSV and Markdown tables");
  struct Options {
    std::string path, shard, output;
    bool fresh = false;
    size_t jobs = 1;
  };
  auto o = std::make_shared<Options>();
  command->add_option("config", o->path, "experiment config (YAML)")->required();
  command->add_flag("--fresh", o->fresh, "empty the store first instead of resuming");
  command->add_option("--jobs", o->jobs, "runs in parallel (within a dataset)")->capture_default_str()->check(CLI::Range(1, 256));
  command->add_option("--output", o->output, "write the store and tables under this folder instead of the config's 'output'");
  command->add_option("--shard", o->shard, "K/N: run only every N-th run of the grid, starting at the K-th (join with apart merge)");
  on_run(command, [o] {
    spell_options_on_output(OptionSpelling::config);  // the datasets' options are a config's keys
    RunnerOptions options;
    std::tie(options.shard, options.shards) = parse_shard(o->shard);
    options.fresh = o->fresh;
    options.jobs = o->jobs;
    options.report = terminal_reporter();
    // The runner's own lines ("[3/6] dataset x solver ...", "resumed: ...") stand alone.
    auto lines = options.report.on_message;
    const bool quiet = !lines;  // --quiet: no messages at all
    if (!quiet)
      options.report.on_message = [lines](const std::string& stage, const std::string& text) {
        if (stage == "run") std::cerr << text << "\n";
        else lines(stage, text);
      };
    ExperimentConfig config = load_experiment(o->path);
    if (!o->output.empty()) config.output = o->output;
    ExperimentRunner runner(std::move(config), options);
    RunSummary summary = runner.run();
    std::ifstream md(summary.directory + "/results.md");
    std::cout << md.rdbuf();
    if (!quiet) std::cerr << "wrote " << summary.directory << "/runs.jsonl (the store), runs.csv, results.md in " << summary.seconds << " s\n";
    return 0;
  });
}

}  // namespace apart::cli
