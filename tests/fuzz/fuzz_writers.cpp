// Names from fuzzed bytes into the writers (issue 34), each output read back by a reader of its
// language to the same names: the bytes, split at NUL, are part names of an assembly file (YAML,
// read back by apart's own parser), then flow into the exploded-view page (its data script parsed
// as JSON), a DOT graph (Graphviz's string rules), and a result store's CSV table (libcsv) and
// Markdown table (one row per name). Names the input stage refuses (invalid UTF-8, empty, repeated)
// are dropped first, as apart's readers refuse them. A mismatch aborts: a finding.
#include "core/escape.h"
#include "experiments/csv_field.h"
#include "experiments/store_tables.h"
#include "fuzz_support.h"
#include "model/assembly_io.h"
#include "planning/plan_file.h"
#include "precedence/dot.h"
#include "reports/exploded_view.h"

#include <csv.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace {

void require(bool ok, const std::string& what) {
  if (ok) return;
  std::cerr << "fuzz_writers: " << what << "\n";
  std::abort();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Graphviz's double-quoted string: \" a quote, \\ a backslash, \n a line break; a bare quote ends it.
std::string dot_read(const std::string& s, size_t& at) {
  std::string out;
  for (; at < s.size() && s[at] != '"'; ++at) {
    if (s[at] != '\\') {
      out += s[at];
      continue;
    }
    ++at;
    out += s[at] == 'n' ? '\n' : s[at];
  }
  return out;
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  struct State {
    std::vector<std::vector<std::string>> rows{{}};
  } state;
  struct csv_parser p;
  csv_init(&p, CSV_APPEND_NULL);
  auto on_field = [](void* s, size_t len, void* data) { static_cast<State*>(data)->rows.back().emplace_back(static_cast<char*>(s), len); };
  auto on_row = [](int, void* data) { static_cast<State*>(data)->rows.emplace_back(); };
  csv_parse(&p, text.data(), text.size(), on_field, on_row, &state);
  csv_fini(&p, on_field, on_row, &state);
  csv_free(&p);
  state.rows.pop_back();
  return state.rows;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace apart;
  std::vector<std::string> names;
  std::string current;
  for (size_t i = 0; i <= size && names.size() < 6; ++i) {
    if (i < size && data[i] != 0) {
      current += static_cast<char>(data[i]);
      continue;
    }
    const bool refused = current.empty() || invalid_utf8_at(current) != std::string::npos ||
                         std::find(names.begin(), names.end(), current) != names.end();
    if (!refused) names.push_back(current);
    current.clear();
  }
  if (names.size() < 2) return 0;
  const std::string folder = "/tmp/apart-fuzz-writers-" + std::to_string(::getpid());
  std::filesystem::create_directories(folder);

  // The assembly file: unit cubes in a row, each named through yaml_string.
  std::string yaml = "units: mm\nparts:\n";
  for (size_t i = 0; i < names.size(); ++i)
    yaml += "  - name: " + yaml_string(names[i]) + "\n    box: [[" + std::to_string(2 * i) + ", 0, 0], [" + std::to_string(2 * i + 1) + ", 1, 1]]\n";
  Assembly assembly;
  try {
    assembly = parse_assembly(yaml, folder + "/assembly.yaml");
  } catch (const InputError& e) {
    // Names the assembly reader refuses on their own (say, a control character) are its to refuse.
    return 0;
  }
  require(assembly.parts.size() == names.size(), "the assembly file lost parts");
  for (size_t i = 0; i < names.size(); ++i) require(assembly.parts[i].name == names[i], "YAML changed a name");

  // The exploded view: every part lifted along +z in order; the page's data script as JSON.
  PlanFile plan;
  for (const std::string& name : names) plan.steps.push_back({name, {name}, Vec3{0, 0, 1}, std::nullopt, "", "+z"});
  ExplodedViewOptions view;
  view.out = folder + "/view";
  view.plan_path = folder + "/plan.json";
  write_exploded_view(assembly, plan, view);
  const std::string page = read_text(view.out + "/index.html");
  const std::string opening = "window.APART_EXPLODED = ";
  const size_t begin = page.find(opening);
  require(begin != std::string::npos, "the page has no data script");
  const size_t end = page.find(";</script>", begin);
  require(end != std::string::npos, "the data script does not end where it should");
  require(page.find("</script", begin) == end + 1, "a name ended the data script early");
  const nlohmann::json scene = nlohmann::json::parse(page.substr(begin + opening.size(), end - begin - opening.size()), nullptr, false);
  require(!scene.is_discarded(), "the page's data is not JSON");
  std::vector<std::string> in_scene;
  for (const auto& node : scene["gltf"]["nodes"])
    if (node.contains("mesh")) in_scene.push_back(node["name"].get<std::string>());
  require(in_scene == names, "the page's scene does not name the parts as given");

  // DOT: a chain of the parts; every label read back by Graphviz's string rules.
  PartGraph graph{names, {}, true};
  for (size_t i = 0; i + 1 < names.size(); ++i) graph.arcs.push_back({i, i + 1, names[i]});
  std::ostringstream dot;
  write_dot(dot, graph, names[0]);
  const std::string text = dot.str();
  size_t node = 0;
  for (size_t at = text.find("[label=\""); at != std::string::npos; at = text.find("[label=\"", at)) {
    at += 8;
    const std::string label = dot_read(text, at);
    std::string expected;
    const std::string& name = node < names.size() ? names[node] : names[node - names.size()];
    for (char c : name) expected += static_cast<unsigned char>(c) < 0x20 && c != '\n' ? ' ' : c;
    require(label == expected, "a DOT label does not read back as its name");
    ++node;
  }
  require(node == names.size() + graph.arcs.size(), "a name split or swallowed a DOT statement");

  // A result store: one record per name (as dataset and solver); the CSV table back through libcsv.
  const std::string store = folder + "/runs.jsonl";
  {
    std::ofstream out(store, std::ios::trunc);
    for (size_t i = 0; i < names.size(); ++i)
      out << nlohmann::json{{"key", "k" + std::to_string(i)}, {"experiment", "e"}, {"dataset", names[i]}, {"solver_name", names[i]},
                            {"seed", 0}, {"grid_index", i}, {"status", "plan"}, {"cost", i}}
                 .dump()
          << "\n";
  }
  StoreTableOptions table;
  table.store = store;
  table.format = "csv";
  const auto rows = csv_rows(metric_table(table));  // a header, then a line per (dataset, solver) cell
  require(rows.size() == names.size() + 1, "a name split or joined CSV rows");
  for (size_t i = 0; i < names.size(); ++i) {
    require(rows[i + 1].size() == 10, "a name split a CSV cell");
    const std::string expected = csv_rows(csv_field(names[i]) + "\n").at(0).at(0);  // the name, a formula neutralised
    require(rows[i + 1][0] == expected && rows[i + 1][1] == expected, "a CSV cell does not read back as its name");
  }
  table.format = "md";
  const std::string markdown = metric_table(table);
  require(static_cast<size_t>(std::count(markdown.begin(), markdown.end(), '\n')) >= names.size() + 2, "the Markdown table lost rows");
  std::filesystem::remove_all(folder);
  return 0;
}
