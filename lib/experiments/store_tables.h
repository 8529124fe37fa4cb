// Result stores (runs.jsonl) as tables and plots: merging stores by run key, one metric as rows x
// columns (Markdown, CSV, LaTeX or JSON: schemas/table.schema.json), a metric against another through gnuplot. Metrics are record
// or statistics fields, or `gap` (cost over the exact solver's proven optimum on the same dataset,
// minus one), `optimal` (1 at that optimum) and `found` (1 where there is a plan).
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace apart {

struct MergeSummary {
  size_t added = 0, present = 0, total = 0;  // present: already in the target
};
// Appends to `into` (created) every record of `stores` whose key it does not hold yet.
MergeSummary merge_stores(const std::string& into, const std::vector<std::string>& stores);

// The latest record of each run of each experiment's newest commit (a store keeps earlier builds'
// records too), in grid order.
std::vector<nlohmann::json> sorted_records(const std::string& store);

// A record's field (or statistics field) as text, "" when it has none.
std::string record_field(const nlohmann::json& record, const std::string& name);

// Each record's value of a metric (above), if it has one; InputError naming `store` for an unknown metric.
std::vector<std::optional<double>> metric_values(const std::vector<nlohmann::json>& records, const std::string& metric,
                                                 const std::string& store);

struct StoreTableOptions {
  std::string store, rows = "dataset", cols = "solver_name", metric = "cost", format = "md", aggregate = "mean";
};
// The table as text; InputError for unknown metrics, fields, formats or aggregates.
std::string metric_table(const StoreTableOptions& options);

// Plots of a store, in the manner of OMPL's benchmark plots and Planner Arena: `points` (y against
// x, a series per `by`), `box` (a box plot of y per series), `success` (the share of runs with a
// plan against x, per series) and `median` (the median of y against x, per series). Axis labels
// are in words for apart's fields ("solver time (s)", "parts").
struct StorePlotOptions {
  std::string store, x = "parts", y = "seconds", by = "solver_name", out, title, kind = "points";
  bool log_y = false;
};
// Writes OUT.dat and OUT.gp beside `out` (.svg or .png) and renders it with gnuplot; returns a
// line saying what was written. InputError for an unknown kind or field, or when gnuplot is
// missing or fails.
std::string plot_store(const StorePlotOptions& options);

}  // namespace apart
