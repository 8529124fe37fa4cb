// Result stores (runs.jsonl) as tables and plots: merging stores by run key, one metric as rows x
// columns (Markdown, CSV or LaTeX), a metric against another through gnuplot. Metrics are record
// or statistics fields, or `gap` (cost over the exact solver's proven optimum on the same dataset
// and seed, minus one), `optimal` (1 at that optimum) and `found` (1 where there is a plan).
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace apart {

struct MergeSummary {
  size_t added = 0, present = 0, total = 0;  // present: already in the target
};
// Appends to `into` (created) every record of `stores` whose key it does not hold yet.
MergeSummary merge_stores(const std::string& into, const std::vector<std::string>& stores);

// The latest record of each run (a store keeps earlier revisions' records too), in grid order.
std::vector<nlohmann::json> sorted_records(const std::string& store);

struct StoreTableOptions {
  std::string store, rows = "dataset", cols = "solver_name", metric = "cost", format = "md", aggregate = "mean";
};
// The table as text; InputError for unknown metrics, fields, formats or aggregates.
std::string metric_table(const StoreTableOptions& options);

struct StorePlotOptions {
  std::string store, x = "parts", y = "seconds", by = "solver_name", out, title;
  bool log_y = false;
};
// Writes OUT.dat and OUT.gp beside `out` (.svg or .png) and renders it with gnuplot; returns a
// line saying what was written. InputError when gnuplot is missing or fails.
std::string plot_store(const StorePlotOptions& options);

}  // namespace apart
