// Reading result stores: merging them by run key, tables of one metric (Markdown, CSV, LaTeX)
// with the optimality gap against the exact solver's records as a built-in metric, and plots
// through gnuplot.
#include "experiments/store_tables.h"

#include "core/error.h"
#include "core/output_file.h"
#include "experiments/build_info.h"
#include "core/escape.h"
#include "experiments/csv_field.h"
#include "experiments/result_store.h"
#include "planning/json_values.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <unordered_set>
#include <optional>
#include <set>
#include <sstream>

namespace apart {

MergeSummary merge_stores(const std::string& into, const std::vector<std::string>& stores) {
  ResultStore out(into, false);
  size_t added = 0, present = 0;
  std::unordered_set<std::string> pending;  // keys of this merge not yet written
  std::vector<nlohmann::json> batch;
  for (const std::string& path : stores) {
    for (nlohmann::json& r : read_records(path)) {
      const std::string key = r["key"].get<std::string>();
      if (out.has(key) || pending.count(key)) {
        ++present;
        continue;
      }
      pending.insert(key);
      batch.push_back(std::move(r));
      ++added;
    }
    out.append_all(batch);  // a store at a time: one flush each, linear in the records
    batch.clear();
    pending.clear();
  }
  return {added, present, out.size()};
}

namespace {

std::string field(const nlohmann::json& r, const std::string& name) {
  const nlohmann::json* v = record_value(r, name);
  if (!v || v->is_null()) return "";
  return v->is_string() ? v->get<std::string>() : v->dump();
}

std::optional<double> number(const nlohmann::json& r, const std::string& name) {
  const nlohmann::json* v = record_value(r, name);
  if (!v || v->is_null()) return std::nullopt;
  if (v->is_boolean()) return v->get<bool>() ? 1.0 : 0.0;
  if (v->is_number()) return v->get<double>();
  return std::nullopt;
}

}  // namespace

std::string record_field(const nlohmann::json& record, const std::string& name) { return field(record, name); }

// Each record's value of `metric` (a record or statistics field, or the gap to the exact
// solver's proven optimum on the same dataset), if it has one. The optimum is the problem's, not
// the seed's: the exact solver runs once per dataset, whatever seeds the other solvers take.
std::vector<std::optional<double>> metric_values(const std::vector<nlohmann::json>& records, const std::string& metric,
                                                 const std::string& store) {
  std::map<std::pair<std::string, std::string>, double> optimum;
  for (const auto& r : records)
    if (field(r, "solver") == "exact" && field(r, "status") == "plan" && number(r, "proven_optimal").value_or(0) == 1)
      optimum[{field(r, "experiment"), field(r, "dataset")}] = *number(r, "cost");
  bool known = metric == "gap" || metric == "optimal" || metric == "found";
  std::vector<std::optional<double>> out;
  for (const auto& r : records) {
    auto it = optimum.find({field(r, "experiment"), field(r, "dataset")});
    std::optional<double> cost = number(r, "cost");
    if (metric == "gap") {
      out.push_back(it != optimum.end() && cost ? std::optional<double>(it->second > 0 ? *cost / it->second - 1 : *cost - it->second)
                                                : std::nullopt);
    } else if (metric == "optimal") {
      // 1 when the plan costs the proven optimum, 0 when it costs more or there is none; the
      // costs are sums of doubles in different orders, so equal means within 1e-9 relative.
      out.push_back(it == optimum.end() ? std::nullopt
                                        : std::optional<double>(cost && *cost <= it->second + 1e-9 * std::max(1.0, it->second)));
    } else if (metric == "found") {
      out.push_back(field(r, "status") == "plan" ? 1.0 : 0.0);
    } else {
      known = known || record_value(r, metric);
      out.push_back(number(r, metric));
    }
  }
  if (!known) throw_input_error(store, 0, "records have no metric '" + metric + "'");
  return out;
}



std::vector<nlohmann::json> sorted_records(const std::string& store) {
  std::vector<nlohmann::json> all = read_records(store);
  if (all.empty()) throw_input_error(store, 0, "the store holds no records");
  // A store keeps the records of earlier builds (another commit: the whole grid ran again). Only
  // each experiment's newest commit counts, or a grid that shrank (a solver that now runs once
  // instead of once per seed) would mix in runs of another build.
  auto commit = [](const nlohmann::json& r) { return commit_of(field(r, "git_revision")); };
  std::map<std::string, std::pair<std::string, std::string>> newest;  // experiment -> (finished_at, commit)
  for (const auto& r : all) {
    auto& n = newest[field(r, "experiment")];
    if (field(r, "finished_at") >= n.first) n = {field(r, "finished_at"), commit(r)};
  }
  std::erase_if(all, [&](const nlohmann::json& r) { return commit(r) != newest[field(r, "experiment")].second; });
  // The latest record of each run (experiment, dataset, solver entry, seed).
  std::map<std::string, size_t> latest;
  for (size_t i = 0; i < all.size(); ++i)
    latest[field(all[i], "experiment") + "\n" + field(all[i], "dataset") + "\n" + field(all[i], "solver_name") + "\n" +
           field(all[i], "seed")] = i;
  std::vector<nlohmann::json> records;
  for (size_t i = 0; i < all.size(); ++i)
    if (latest[field(all[i], "experiment") + "\n" + field(all[i], "dataset") + "\n" + field(all[i], "solver_name") + "\n" +
               field(all[i], "seed")] == i)
      records.push_back(std::move(all[i]));
  // Grid order, however the store was filled (shards, resumes, merges).
  std::stable_sort(records.begin(), records.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return a.value("grid_index", size_t(0)) < b.value("grid_index", size_t(0));
  });
  return records;
}

std::string metric_table(const StoreTableOptions& o) {
  if (o.aggregate != "mean" && o.aggregate != "max" && o.aggregate != "min")
    throw_input_error(o.store, 0, "unknown aggregate '" + o.aggregate + "' (mean, max or min)");
  if (o.format != "md" && o.format != "csv" && o.format != "latex" && o.format != "json")
    throw_input_error(o.store, 0, "unknown format '" + o.format + "' (md, csv, latex or json)");
  std::vector<nlohmann::json> records = sorted_records(o.store);
  std::vector<std::optional<double>> values = metric_values(records, o.metric, o.store);
  std::vector<std::string> rows, cols;
  std::map<std::pair<std::string, std::string>, std::vector<double>> cells;
  for (size_t i = 0; i < records.size(); ++i) {
    const auto& r = records[i];
    std::string row = field(r, o.rows), col = field(r, o.cols);
    if (row.empty() || col.empty()) throw_input_error(o.store, 0, "records have no field '" + (row.empty() ? o.rows : o.cols) + "'");
    if (std::find(rows.begin(), rows.end(), row) == rows.end()) rows.push_back(row);
    if (std::find(cols.begin(), cols.end(), col) == cols.end()) cols.push_back(col);
    if (values[i]) cells[{row, col}].push_back(*values[i]);
  }
  // A cell's values summed up: the aggregate asked for, n, mean, sample standard deviation, min, max.
  struct CellStatistics {
    double value, mean, sd, min, max;
    size_t n;
  };
  auto cell_statistics = [&](const std::string& row, const std::string& col) -> std::optional<CellStatistics> {
    auto it = cells.find({row, col});
    if (it == cells.end() || it->second.empty()) return std::nullopt;
    const std::vector<double>& v = it->second;
    double sum = 0, low = v[0], high = v[0];
    for (double x : v) sum += x, low = std::min(low, x), high = std::max(high, x);
    const double mean = sum / static_cast<double>(v.size());
    double squares = 0;
    for (double x : v) squares += (x - mean) * (x - mean);
    const double sd = v.size() > 1 ? std::sqrt(squares / static_cast<double>(v.size() - 1)) : 0;
    return CellStatistics{o.aggregate == "max" ? high : o.aggregate == "min" ? low : mean, mean, sd, low, high, v.size()};
  };
  auto cell_text = [&](const std::string& row, const std::string& col) {
    auto st = cell_statistics(row, col);
    if (!st) return std::string("-");
    std::ostringstream s;
    if (o.metric == "gap" || o.metric == "optimal" || o.metric == "found") s << std::fixed << std::setprecision(1) << 100 * st->value << " %";
    else if (std::floor(st->value) == st->value && std::abs(st->value) < 1e15) s << static_cast<long long>(st->value);
    else s << std::setprecision(4) << st->value;
    if (st->n > 1) s << " (" << o.aggregate << " of " << st->n << ")";
    return s.str();
  };
  std::ostringstream out;
  const std::string title = o.metric + " by " + o.rows + " and " + o.cols;
  if (o.format == "md") {
    out << "| " << markdown_cell(o.rows) << " | ";
    for (const auto& c : cols) out << markdown_cell(c) << " | ";
    out << "\n|---|";
    for (size_t i = 0; i < cols.size(); ++i) out << "---|";
    out << "\n";
    for (const auto& r : rows) {
      out << "| " << markdown_cell(r) << " | ";
      for (const auto& c : cols) out << markdown_cell(cell_text(r, c)) << " | ";
      out << "\n";
    }
  } else if (o.format == "csv") {
    // Data, not a picture of a table: one line per cell with one value per column (the
    // aggregate, n, mean, sample standard deviation, min, max), shares as fractions, not "%".
    auto number = [](double v) {
      std::ostringstream t;
      t << std::setprecision(12) << v;
      return t.str();
    };
    out << csv_field(o.rows) << "," << csv_field(o.cols) << ",metric,aggregate,value,n,mean,sd,min,max\n";
    for (const auto& r : rows)
      for (const auto& c : cols)
        if (auto st = cell_statistics(r, c))
          out << csv_field(r) << "," << csv_field(c) << "," << csv_field(o.metric) << "," << o.aggregate << "," << number(st->value) << ","
              << st->n << "," << number(st->mean) << "," << (st->n > 1 ? number(st->sd) : "") << "," << number(st->min) << ","
              << number(st->max) << "\n";
  } else if (o.format == "json") {
    nlohmann::json doc{{"schema", kTableSchema}, {"store", o.store},   {"metric", o.metric}, {"aggregate", o.aggregate},
                       {"rows_field", o.rows}, {"cols_field", o.cols}, {"rows", rows},       {"cols", cols},
                       {"cells", nlohmann::json::array()}};
    for (const auto& r : rows)
      for (const auto& c : cols)
        if (auto st = cell_statistics(r, c))
          doc["cells"].push_back({{"row", r}, {"col", c}, {"value", st->value}, {"n", st->n}, {"mean", st->mean},
                                  {"sd", st->n > 1 ? nlohmann::json(st->sd) : nlohmann::json(nullptr)}, {"min", st->min}, {"max", st->max}});
    out << doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  } else {
    out << "% " << latex_text(title) << "\n\\begin{tabular}{l" << std::string(cols.size(), 'r') << "}\n\\hline\n" << latex_text(o.rows);
    for (const auto& c : cols) out << " & " << latex_text(c);
    out << " \\\\\n\\hline\n";
    for (const auto& r : rows) {
      out << latex_text(r);
      for (const auto& c : cols) out << " & " << latex_text(cell_text(r, c));
      out << " \\\\\n";
    }
    out << "\\hline\n\\end{tabular}\n";
  }
  return out.str();
}

}  // namespace apart
