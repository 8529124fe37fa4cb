// apart merge: join result stores (shards of one grid, or runs on many machines) by run key.
// apart table: a table from a store: rows x columns of one metric, in Markdown, CSV or LaTeX,
// with the optimality gap against the exact solver's records as a built-in metric.
#include "commands.h"
#include "result_store.h"

#include "core/error.h"

#include <cmath>
#include <algorithm>
#include <iomanip>
#include <optional>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

namespace apart::cli {
namespace {

struct MergeOptions {
  std::string out;
  std::vector<std::string> stores;
};

int merge(const MergeOptions& o) {
  ResultStore out(o.out, false);
  size_t added = 0, present = 0;
  for (const std::string& path : o.stores)
    for (const nlohmann::json& r : read_records(path)) {
      if (out.has(r["key"].get<std::string>())) {
        ++present;
        continue;
      }
      out.append(r);
      ++added;
    }
  std::cout << "merged " << added << " records into " << o.out << " (" << present << " already there), " << out.size() << " in all\n";
  return 0;
}

struct TableOptions {
  std::string store, rows = "dataset", cols = "solver_name", metric = "cost", format = "md";
};

std::string field(const nlohmann::json& r, const std::string& name) {
  const nlohmann::json* v = r.contains(name) ? &r[name] : (r.contains("stats") && r["stats"].contains(name) ? &r["stats"][name] : nullptr);
  if (!v || v->is_null()) return "";
  return v->is_string() ? v->get<std::string>() : v->dump();
}

std::optional<double> number(const nlohmann::json& r, const std::string& name) {
  const nlohmann::json* v = r.contains(name) ? &r[name] : (r.contains("stats") && r["stats"].contains(name) ? &r["stats"][name] : nullptr);
  if (!v || v->is_null()) return std::nullopt;
  if (v->is_boolean()) return v->get<bool>() ? 1.0 : 0.0;
  if (v->is_number()) return v->get<double>();
  return std::nullopt;
}

int table(const TableOptions& o) {
  if (o.format != "md" && o.format != "csv" && o.format != "latex")
    throw_input_error(o.store, 0, "unknown format '" + o.format + "' (md, csv or latex)");
  std::vector<nlohmann::json> records = read_records(o.store);
  if (records.empty()) throw_input_error(o.store, 0, "the store holds no records");
  // Rows and columns in the grid's order, however the store was filled (shards, resumes, merges).
  std::stable_sort(records.begin(), records.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return a.value("grid_index", size_t(0)) < b.value("grid_index", size_t(0));
  });
  // The gap: cost over the exact optimum of the same dataset and seed, minus one.
  std::map<std::pair<std::string, std::string>, double> optimum;
  for (const auto& r : records)
    if (field(r, "solver") == "exact" && field(r, "status") == "plan" && number(r, "proven_optimal").value_or(0) == 1)
      optimum[{field(r, "dataset"), field(r, "seed")}] = *number(r, "cost");
  std::vector<std::string> rows, cols;
  std::map<std::pair<std::string, std::string>, std::vector<double>> cells;
  bool known_metric = o.metric == "gap";
  for (const auto& r : records) {
    std::string row = field(r, o.rows), col = field(r, o.cols);
    if (row.empty() || col.empty()) throw_input_error(o.store, 0, "records have no field '" + (row.empty() ? o.rows : o.cols) + "'");
    if (std::find(rows.begin(), rows.end(), row) == rows.end()) rows.push_back(row);
    if (std::find(cols.begin(), cols.end(), col) == cols.end()) cols.push_back(col);
    std::optional<double> v;
    if (o.metric == "gap") {
      auto it = optimum.find({field(r, "dataset"), field(r, "seed")});
      if (it != optimum.end() && number(r, "cost")) v = it->second > 0 ? *number(r, "cost") / it->second - 1 : *number(r, "cost") - it->second;
    } else {
      known_metric = known_metric || r.contains(o.metric) || (r.contains("stats") && r["stats"].contains(o.metric));
      v = number(r, o.metric);
    }
    if (v) cells[{row, col}].push_back(*v);
  }
  if (!known_metric) throw_input_error(o.store, 0, "records have no metric '" + o.metric + "'");
  auto cell_text = [&](const std::string& row, const std::string& col) {
    auto it = cells.find({row, col});
    if (it == cells.end() || it->second.empty()) return std::string("-");
    double sum = 0;
    for (double v : it->second) sum += v;
    double mean = sum / static_cast<double>(it->second.size());
    std::ostringstream s;
    if (o.metric == "gap") s << std::fixed << std::setprecision(1) << 100 * mean << " %";
    else if (std::floor(mean) == mean && std::abs(mean) < 1e15) s << static_cast<long long>(mean);
    else s << std::setprecision(4) << mean;
    if (it->second.size() > 1) s << " (mean of " << it->second.size() << ")";
    return s.str();
  };
  std::ostringstream out;
  const std::string title = o.metric + " by " + o.rows + " and " + o.cols;
  if (o.format == "md") {
    out << "| " << o.rows << " | ";
    for (const auto& c : cols) out << c << " | ";
    out << "\n|---|";
    for (size_t i = 0; i < cols.size(); ++i) out << "---|";
    out << "\n";
    for (const auto& r : rows) {
      out << "| " << r << " | ";
      for (const auto& c : cols) out << cell_text(r, c) << " | ";
      out << "\n";
    }
  } else if (o.format == "csv") {
    out << o.rows;
    for (const auto& c : cols) out << "," << c;
    out << "\n";
    for (const auto& r : rows) {
      out << r;
      for (const auto& c : cols) out << "," << cell_text(r, c);
      out << "\n";
    }
  } else {
    auto tex = [](std::string s) {
      std::string t;
      for (char ch : s) t += (ch == '_' || ch == '%' || ch == '&' || ch == '#') ? std::string("\\") + ch : std::string(1, ch);
      return t;
    };
    out << "% " << title << "\n\\begin{tabular}{l" << std::string(cols.size(), 'r') << "}\n\\hline\n" << tex(o.rows);
    for (const auto& c : cols) out << " & " << tex(c);
    out << " \\\\\n\\hline\n";
    for (const auto& r : rows) {
      out << tex(r);
      for (const auto& c : cols) out << " & " << tex(cell_text(r, c));
      out << " \\\\\n";
    }
    out << "\\hline\n\\end{tabular}\n";
  }
  std::cout << out.str();
  return 0;
}

}  // namespace

void add_store_commands(CLI::App& app) {
  auto* m = app.add_subcommand("merge", "join result stores (runs.jsonl of shards or machines) into one, by run key");
  static MergeOptions mo;
  m->add_option("out", mo.out, "the store to write (created or extended)")->required();
  m->add_option("stores", mo.stores, "stores to read")->required()->check(CLI::ExistingFile);
  on_run(m, [] { return merge(mo); });

  auto* t = app.add_subcommand("table", "a table of one metric from a result store: rows x columns, Markdown, CSV or LaTeX");
  static TableOptions to;
  t->add_option("store", to.store, "result store (runs.jsonl)")->required()->check(CLI::ExistingFile);
  t->add_option("--rows", to.rows, "record field for the rows")->capture_default_str();
  t->add_option("--cols", to.cols, "record field for the columns")->capture_default_str();
  t->add_option("--metric", to.metric, "cost, travel_m, tool_changes, steps, nodes_expanded, branches_pruned, seconds, "
                                        "proven_optimal, ..., or gap (to the exact optimum)")->capture_default_str();
  t->add_option("--format", to.format, "md, csv or latex")->capture_default_str();
  on_run(t, [] { return table(to); });
}

}  // namespace apart::cli
