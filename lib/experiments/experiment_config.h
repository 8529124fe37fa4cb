// An experiment config (YAML): a grid of datasets x solvers x seeds run by `apart run`.
//
//   name: costa2018                    # names the output directory under `output`
//   output: out                        # default "out"
//   budget: {seconds: 60, nodes: 0}    # per run; 0: none
//   seeds: [1]                        # or a range: 1..30
//   datasets:
//     - name: config1
//       file: datasets/...step         # assembly YAML or STEP; or files: GLOB; or
//       generate: {family: random_precedence, parts: 8, seed: 1..500}  # lists and ranges: a grid
//       (any key of the pipeline's option schema, pipeline/option_schema.h, the same values as the
//       command line's flags:)
//       exclude: [A, B]  repair: [all]  clearance: 0.2  deflection: 0.5  angular: 0.5
//       directions: cad                # continuous (cone engine), axes, cube, cad, or a direction file
//       threaded: [[screw, part], ...] # annotations added to the assembly
//       fixed: [...]  targets: [...]  tools: FILE
//       objective: costa  penalty: 0.5  start: [0, 0, 0]  start_tool: Universal gripper
//       reference: centroid  scope: global
//       paper:                         # the paper's figures, matched against our records
//         - {figure: optimum cost, value: "2.560", solver: exact, metric: cost}
//   solvers:
//     - {name: bnb, solver: bnb, params: {cache: true}}
//
// Unknown keys, missing values and bad types are errors naming the file and line.
#pragma once

#include "pipeline/options.h"

#include <map>
#include <string>
#include <vector>

namespace apart {

// A generator entry's parameter grid may make at most this many datasets; a whole config at most
// kMaxGridRuns runs (datasets x solver entries x seeds). Both are checked before anything is built.
inline constexpr long kMaxGridDatasets = 100000;
inline constexpr double kMaxGridRuns = 1e7;

struct DatasetConfig {
  std::string name;
  PipelineOptions options;  // the keys of the pipeline's option schema (pipeline/option_schema.h)
  // A figure the paper printed and the record (solver entry, metric) it compares with. The value
  // is kept as printed: a match means equal to the printed precision (half a unit of its last digit).
  struct PaperFigure {
    std::string figure, value, solver, metric;
  };
  std::vector<PaperFigure> paper;  // in file order
  int line = 0;
  std::string fingerprint;  // the entry as written (canonical YAML): part of each run's key
  std::string group;        // the entry's name before a glob or generator grid expanded it
};

struct SolverConfig {
  std::string name, solver;
  std::map<std::string, std::string> params;
  int line = 0;
  std::string fingerprint;
};

struct ExperimentConfig {
  std::string path, name, output = "out";
  std::string hash;  // of the config file's text
  double seconds = 0;
  size_t nodes = 0;
  std::vector<unsigned> seeds{1};
  std::vector<DatasetConfig> datasets;
  std::vector<SolverConfig> solvers;
};

// The files matching a shell pattern, sorted.
std::vector<std::string> glob_files(const std::string& pattern);

// Throws InputError (file:line) on anything malformed or unknown, solver names and parameters included.
ExperimentConfig load_experiment(const std::string& path);

}  // namespace apart
