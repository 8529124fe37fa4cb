// The experiment runner (the OMPL Benchmark idea as a library class): every solver entry of a
// config on every dataset and seed, under the config's budget, each plan re-checked by the
// validator. Each finished run's record goes durably into the store OUT/NAME/runs.jsonl; a
// rerun skips the runs already there (resume after a kill) unless `fresh`. Then runs.csv and
// results.md are written from the store, in grid order.
//
//   apart::ExperimentRunner runner(apart::load_experiment("papers/costa2018/costa2018.yaml"));
//   apart::RunSummary s = runner.run();   // s.records in grid order
#pragma once

#include "core/report.h"
#include "experiments/experiment_config.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace apart {

struct RunnerOptions {
  bool fresh = false;   // empty the store first instead of resuming
  size_t jobs = 1;      // runs in parallel within a dataset; the tables are the same for any number
  size_t shard = 0;     // this machine runs the runs whose grid index is `shard` modulo `shards`
  size_t shards = 1;
  Reporter report;      // "dataset" messages, "run" progress (done of total) and a message per run
};

struct RunSummary {
  std::string directory;                 // OUT/NAME: runs.jsonl, runs.csv, results.md
  std::vector<nlohmann::json> records;   // the grid's records the store holds, in grid order
  size_t total = 0, ran = 0, resumed = 0, elsewhere = 0;  // elsewhere: other shards' runs
  double seconds = 0;
};

// "K/N" as (K-1, N); throws InputError for anything else.
std::pair<size_t, size_t> parse_shard(const std::string& text);

class ExperimentRunner {
 public:
  explicit ExperimentRunner(ExperimentConfig config, RunnerOptions options = {});
  RunSummary run();
  const ExperimentConfig& config() const { return config_; }

 private:
  ExperimentConfig config_;
  RunnerOptions options_;
};

// A run's key: a stable hash of the dataset and solver entries as written, the seed, the budget
// and the build's revision.
std::string run_key(const ExperimentConfig& config, const DatasetConfig& dataset, const SolverConfig& solver, unsigned seed);

// runs.csv and results.md (with the paper's figures beside ours) in `directory`.
void write_run_tables(const ExperimentConfig& config, const std::vector<nlohmann::json>& records, const std::string& directory);

}  // namespace apart
