#include "experiments/ompl_log.h"

#include "core/error.h"
#include "core/output_file.h"
#include "experiments/store_tables.h"

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <sstream>

namespace apart {
namespace {

// OMPL's parser splits on spaces: names keep their words joined.
std::string token(std::string text) {
  for (char& c : text)
    if (c == ' ' || c == '\t' || c == '\n' || c == ';' || c == ',') c = '_';
  return text.empty() ? "-" : text;
}

std::string number(const std::optional<double>& v) {
  if (!v) return "";  // OMPL reads an empty value as missing
  std::ostringstream out;
  out.precision(12);
  out << *v;
  return out.str();
}

struct Property {
  const char* name;
  const char* type;
};
const Property kProperties[] = {{"time", "REAL"},           {"solved", "BOOLEAN"},          {"cost", "REAL"},
                                {"gap", "REAL"},            {"optimal", "BOOLEAN"},         {"travel_m", "REAL"},
                                {"tool_changes", "INTEGER"}, {"removals", "INTEGER"},        {"nodes_expanded", "INTEGER"},
                                {"branches_pruned", "INTEGER"}, {"solutions_found", "INTEGER"}, {"feasibility_tests", "INTEGER"},
                                {"time_to_first", "REAL"},  {"proven_optimal", "BOOLEAN"}};

}  // namespace

std::vector<std::string> write_ompl_logs(const std::string& store, const std::string& dir) {
  const std::vector<nlohmann::json> records = sorted_records(store);
  const auto gap = metric_values(records, "gap", store), optimal = metric_values(records, "optimal", store);
  // (experiment, dataset) -> solver entry -> record indices, in grid order.
  std::map<std::pair<std::string, std::string>, std::vector<std::pair<std::string, std::vector<size_t>>>> logs;
  for (size_t i = 0; i < records.size(); ++i) {
    auto& planners = logs[{record_field(records[i], "experiment"), record_field(records[i], "dataset")}];
    const std::string solver = record_field(records[i], "solver_name");
    auto it = std::find_if(planners.begin(), planners.end(), [&](const auto& p) { return p.first == solver; });
    if (it == planners.end()) planners.push_back({solver, {}}), it = planners.end() - 1;
    it->second.push_back(i);
  }
  make_output_folder(dir, "OMPL logs");
  std::vector<std::string> written;
  for (const auto& [name, planners] : logs) {
    const nlohmann::json& first = records[planners.front().second.front()];
    size_t runs = 0;
    double total = 0;
    for (const auto& [solver, indices] : planners)
      for (size_t i : indices) runs = std::max(runs, indices.size()), total += records[i]["stats"].value("seconds", 0.0);
    std::ostringstream log;
    log << "apart version " << token(record_field(first, "git_revision")) << "\n"
        << "Experiment " << token(name.first + "-" + name.second) << "\n"
        << "Running on " << token(record_field(first, "host")) << "\n"
        << "Starting at " << record_field(first, "finished_at") << "\n"
        << "<<<|\n"
        << "apart experiment " << name.first << ", dataset " << name.second << " (" << record_field(first, "parts") << " parts, "
        << record_field(first, "directions") << " directions, objective " << record_field(first, "objective") << "); store " << store << "\n"
        << "|>>>\n"
        << "<<<|\n|>>>\n"
        << record_field(first, "seed") << " is the random seed\n"
        << "0 seconds per run\n"  // apart's budgets are per solver entry; 0: none recorded here
        << "0 MB per run\n"
        << runs << " runs per planner\n"
        << total << " seconds spent to collect the data\n"
        << "0 enum types\n"
        << planners.size() << " planners\n";
    for (const auto& [solver, indices] : planners) {
      const nlohmann::json& r0 = records[indices.front()];
      log << token(solver) << "\n"
          << "2 common properties\n"
          << "solver STRING = " << token(record_field(r0, "solver")) << "\n"
          << "params STRING = " << token(record_field(r0, "params")) << "\n"
          << std::size(kProperties) << " properties for each run\n";
      for (const Property& p : kProperties) log << p.name << " " << p.type << "\n";
      log << indices.size() << " runs\n";
      for (size_t i : indices) {
        const nlohmann::json& r = records[i];
        const nlohmann::json& st = r["stats"];
        const bool solved = record_field(r, "status") == "plan";
        auto field = [&](const char* key) -> std::optional<double> {
          if (!r.contains(key) || !r[key].is_number()) return std::nullopt;
          return r[key].get<double>();
        };
        auto stat = [&](const char* key) -> std::optional<double> {
          if (!st.contains(key)) return std::nullopt;
          if (st[key].is_boolean()) return st[key].get<bool>() ? 1.0 : 0.0;
          if (!st[key].is_number() || st[key].get<double>() < 0) return std::nullopt;
          return st[key].get<double>();
        };
        const std::optional<double> values[] = {stat("seconds"),          solved ? 1.0 : 0.0,        solved ? field("cost") : std::nullopt,
                                                gap[i],                   optimal[i],               solved ? field("travel_m") : std::nullopt,
                                                solved ? field("tool_changes") : std::nullopt, solved ? field("steps") : std::nullopt,
                                                stat("nodes_expanded"),   stat("branches_pruned"),  stat("solutions_found"),
                                                stat("feasibility_tests"), solved ? stat("seconds_to_first") : std::nullopt,
                                                stat("proven_optimal")};
        for (const auto& v : values) log << number(v) << "; ";
        log << "\n";
      }
      log << ".\n";
    }
    const std::string path = dir + "/" + safe_file_name(token(name.first) + "-" + token(name.second)) + ".log";  // names are data
    write_output_file(path, log.str(), "OMPL log");
    written.push_back(path);
  }
  return written;
}

}  // namespace apart
