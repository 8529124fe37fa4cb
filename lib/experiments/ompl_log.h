// Result stores as OMPL benchmark logs, so that OMPL's own tools (ompl_benchmark_statistics, which
// turns logs into the SQLite database Planner Arena reads) load apart's experiments: one log per
// (experiment, dataset), the dataset as OMPL's "experiment", each solver entry as a "planner",
// each record as a run. OMPL's format is followed as its parser reads it (OMPL 1.5); the run
// properties are apart's: time (solver seconds), solved, cost, gap, optimal, travel, tool
// changes, removals, nodes, pruned branches, solutions, feasibility tests, time to the first
// plan, proven optimal.
#pragma once

#include <string>
#include <vector>

namespace apart {

// Writes DIR/EXPERIMENT-DATASET.log for every experiment and dataset of `store`; returns the paths.
std::vector<std::string> write_ompl_logs(const std::string& store, const std::string& dir);

}  // namespace apart
