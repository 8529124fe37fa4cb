// apart plot: a store's runs drawn through gnuplot (experiments/store_tables.h, StorePlotOptions).
#include "experiments/store_tables.h"

#include "core/error.h"
#include "core/escape.h"
#include "core/output_file.h"
#include "core/subprocess.h"

#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <map>
#include <sstream>

namespace apart {
namespace {

// Axis labels in words for the fields people plot most.
std::string words(const std::string& field) {
  static const std::map<std::string, std::string> names = {
      {"parts", "parts"},
      {"directions", "direction cells"},
      {"seconds", "solver time (s)"},
      {"seconds_to_first", "time to the first plan (s)"},
      {"seconds_to_best", "time to the best plan (s)"},
      {"table_seconds", "blocking table time (s)"},
      {"nodes_expanded", "nodes expanded"},
      {"branches_pruned", "branches pruned"},
      {"feasibility_tests", "feasibility tests"},
      {"solutions_found", "plans found"},
      {"cost", "plan cost"},
      {"travel_m", "travel (m)"},
      {"tool_changes", "tool changes"},
      {"steps", "removals"},
      {"gap", "gap to the optimum"},
      {"optimal", "optimal"},
      {"found", "plan found"},
      {"solver_name", "solver"},
      {"dataset", "dataset"},
      {"group", "problem family"}};
  auto it = names.find(field);
  return it == names.end() ? field : it->second;
}


double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

}  // namespace

std::string plot_store(const StorePlotOptions& o) {
  const std::string ext = o.out.size() > 4 ? o.out.substr(o.out.size() - 4) : "";
  if (ext != ".svg" && ext != ".png") throw_input_error(o.out, 0, "the plot file must end in .svg or .png");
  for (char c : o.out)
    if (static_cast<unsigned char>(c) < 0x20) throw_input_error(o.out, 0, "the plot file's name holds a control character (gnuplot could not be told it)");
  if (o.kind != "points" && o.kind != "box" && o.kind != "success" && o.kind != "median")
    throw_input_error(o.out, 0, "unknown plot kind '" + o.kind + "' (points, box, success or median)");
  const std::vector<nlohmann::json> records = sorted_records(o.store);
  const bool uses_x = o.kind != "box", uses_y = o.kind != "success";
  const std::vector<std::optional<double>> xs = uses_x ? metric_values(records, o.x, o.store) : std::vector<std::optional<double>>(records.size());
  const std::vector<std::optional<double>> ys = uses_y ? metric_values(records, o.y, o.store) : metric_values(records, "found", o.store);
  std::vector<std::string> series;
  std::map<std::string, std::map<double, std::vector<double>>> by_x;  // series -> x -> values
  std::map<std::string, std::vector<double>> values;                  // series -> values (box)
  for (size_t i = 0; i < records.size(); ++i) {
    const std::string s = record_field(records[i], o.by);
    if (s.empty()) throw_input_error(o.store, 0, "records have no field '" + o.by + "'");
    if (std::find(series.begin(), series.end(), s) == series.end()) series.push_back(s);
    if (!ys[i] || (o.log_y && *ys[i] <= 0)) continue;
    if (o.kind == "box") values[s].push_back(*ys[i]);
    else if (xs[i]) by_x[s][*xs[i]].push_back(*ys[i]);
  }
  const std::string stem = o.out.substr(0, o.out.size() - 4);
  const bool share = o.kind == "success" || o.y == "gap" || o.y == "optimal" || o.y == "found";
  // Every text in the script (titles, series names, file names) as a gnuplot single-quoted string
  // (core/escape.h): the titles once came out std::quoted, line breaks kept, which gnuplot ran.
  std::ostringstream dat, gp;
  dat << std::setprecision(10);
  for (const std::string& s : series) {
    dat << "# " << s << "\n";
    if (o.kind == "box") {
      for (double v : values[s]) dat << (share ? 100 * v : v) << "\n";
    } else {
      for (const auto& [x, list] : by_x[s]) {
        if (o.kind == "points") {
          for (double v : list) dat << x << " " << (share ? 100 * v : v) << "\n";
        } else {
          double sum = 0;
          for (double v : list) sum += v;
          const double y = o.kind == "median" ? median(list) : sum / static_cast<double>(list.size());
          dat << x << " " << (share ? 100 * y : y) << " " << list.size() << "\n";
        }
      }
    }
    dat << (values[s].empty() && by_x[s].empty() ? "nan nan\n" : "") << "\n\n";  // an empty block keeps the indices aligned
  }
  const std::string y_words = o.kind == "success" ? "runs with a plan (%)" : words(o.y) + (share ? " (%)" : "");
  const std::string title = !o.title.empty() ? o.title
                            : o.kind == "box"     ? y_words + " by " + words(o.by)
                            : o.kind == "success" ? "share of runs with a plan against " + words(o.x) + ", by " + words(o.by)
                            : o.kind == "median"  ? "median " + y_words + " against " + words(o.x) + ", by " + words(o.by)
                                                  : y_words + " against " + words(o.x) + ", by " + words(o.by);
  gp << "set terminal " << (ext == ".svg" ? "svg size 900,540 dynamic font 'sans,13'" : "pngcairo size 1350,810 font 'sans,13'") << "\n"
     << "set termoption noenhanced\n"  // names have underscores
     << "set output " << gnuplot_string(o.out) << "\n"
     << "set title " << gnuplot_string(title) << "\n"
     << "set ylabel " << gnuplot_string(y_words) << "\nset grid ytics\n"
     << (o.log_y ? "set logscale y\nset format y \"%g\"\n" : "");
  if (o.kind == "box") {
    gp << "set style boxplot outliers pointtype 7\nset style data boxplot\nset boxwidth 0.5\nset xtics (";
    for (size_t i = 0; i < series.size(); ++i) gp << (i ? ", " : "") << gnuplot_string(series[i]) << " " << i + 1;
    gp << ") rotate by -30\nset xrange [0.4:" << series.size() + 0.6 << "]\nset xlabel " << gnuplot_string(words(o.by)) << "\nunset key\nplot ";
    for (size_t i = 0; i < series.size(); ++i)
      gp << (i ? ", " : "") << gnuplot_string(stem + ".dat") << " index " << i << " using (" << i + 1 << "):1 lc " << i + 1;
  } else {
    gp << "set xlabel " << gnuplot_string(words(o.x)) << "\nset key outside right\n" << (o.kind == "success" ? "set yrange [0:105]\n" : "")
       << "plot ";
    const std::string style = o.kind == "points" ? "with points pointsize 1.2" : "with linespoints pointsize 1.2 linewidth 2";
    for (size_t i = 0; i < series.size(); ++i)
      gp << (i ? ", " : "") << gnuplot_string(stem + ".dat") << " index " << i << " using 1:2 " << style << " title " << gnuplot_string(series[i]);
  }
  gp << "\n";
  write_output_file(stem + ".dat", dat.str(), "plot data");  // gnuplot reads both next
  write_output_file(stem + ".gp", gp.str(), "plot script");
  if (!program_on_path("gnuplot"))
    throw_input_error(o.out, 0, "gnuplot is not installed (apt-get install gnuplot-nox); the data and script are in " + stem +
                                    ".dat and " + stem + ".gp");
  const ProgramRun run = run_program({"gnuplot", path_argument(stem + ".gp")}, "", stem + ".log");  // no shell
  if (!run.started || run.exit_code != 0) throw_input_error(stem + ".gp", 0, "gnuplot failed (its messages are in " + stem + ".log)");
  std::remove((stem + ".log").c_str());
  return "wrote " + o.out + " (" + o.kind + ", " + std::to_string(series.size()) + " series; data " + stem + ".dat, script " + stem + ".gp)";
}

}  // namespace apart
