// apart merge, table, plot: result stores through the library (experiments/store_tables.h).
#include "commands.h"

#include "experiments/ompl_log.h"
#include "experiments/store_tables.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace apart::cli {

void add_store_commands(CLI::App& app) {
  auto* m = app.add_subcommand("merge", "join result stores (runs.jsonl of shards or machines) into one, by run key");
  struct MergeOptions {
    std::string out;
    std::vector<std::string> stores;
  };
  auto mo = std::make_shared<MergeOptions>();
  m->add_option("out", mo->out, "the store to write (created or extended)")->required();
  m->add_option("stores", mo->stores, "stores to read")->required()->check(CLI::ExistingFile);
  on_run(m, [mo] {
    MergeSummary s = merge_stores(mo->out, mo->stores);
    std::cout << "merged " << s.added << " records into " << mo->out << " (" << s.present << " already there), " << s.total << " in all\n";
    return 0;
  });

  auto* x = app.add_subcommand("export-ompl", "a result store as OMPL benchmark logs (one per dataset), for ompl_benchmark_statistics and Planner Arena");
  auto xo = std::make_shared<std::pair<std::string, std::string>>();
  x->add_option("store", xo->first, "result store (runs.jsonl)")->required()->check(CLI::ExistingFile);
  x->add_option("dir", xo->second, "folder for the logs (created)")->required();
  on_run(x, [xo] {
    for (const std::string& path : write_ompl_logs(xo->first, xo->second)) std::cout << "wrote " << path << "\n";
    return 0;
  });

  auto* t = app.add_subcommand("table", "a table of one metric from a result store: rows x columns, Markdown, CSV or LaTeX");
  auto table = std::make_shared<StoreTableOptions>();
  StoreTableOptions& to = *table;
  t->add_option("store", to.store, "result store (runs.jsonl)")->required()->check(CLI::ExistingFile);
  t->add_option("--rows", to.rows, "record field for the rows")->capture_default_str();
  t->add_option("--cols", to.cols, "record field for the columns")->capture_default_str();
  t->add_option("--metric", to.metric, "cost, travel_m, tool_changes, steps, nodes_expanded, branches_pruned, seconds, optimal, found, "
                                        "proven_optimal, ..., or gap (to the exact optimum)")->capture_default_str();
  t->add_option("--format", to.format, "md, csv, latex or json")->capture_default_str();
  t->add_option("--aggregate", to.aggregate, "several records in a cell: mean, max or min")->capture_default_str();
  on_run(t, [table] {
    std::cout << metric_table(*table);
    return 0;
  });

  auto* p = app.add_subcommand("plot", "plot one metric against another from a result store, a line per series (gnuplot; SVG or PNG)");
  auto plot = std::make_shared<StorePlotOptions>();
  StorePlotOptions& po = *plot;
  p->add_option("store", po.store, "result store (runs.jsonl)")->required()->check(CLI::ExistingFile);
  p->add_option("--kind", po.kind, "points (y against x), box (y per series), success (runs with a plan against x), median (y against x)")
      ->capture_default_str();
  CLI::Option* x_option = p->add_option("--x", po.x, "x: a record or statistics field, e.g. parts [points, success, median]")->capture_default_str();
  CLI::Option* y_option = p->add_option("--y", po.y, "y: seconds, nodes_expanded, cost, gap, ... [points, box, median]")->capture_default_str();
  p->add_option("--by", po.by, "one series per value of this field")->capture_default_str();
  p->add_flag("--log-y", po.log_y, "logarithmic y axis");
  p->add_option("--title", po.title, "plot title");
  p->add_option("--out", po.out, "FILE.svg or FILE.png")->required();
  on_run(p, [plot, x_option, y_option] {
    if (plot->kind == "box" && x_option->count() > 0) throw CLI::ValidationError("--x", "does not apply to --kind box (a box per series)");
    if (plot->kind == "success" && y_option->count() > 0) throw CLI::ValidationError("--y", "does not apply to --kind success (the share of runs with a plan)");
    std::cout << plot_store(*plot) << "\n";
    return 0;
  });
}

}  // namespace apart::cli
