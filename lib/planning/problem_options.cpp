#include "planning/problem_options.h"

#include "core/error.h"
#include "core/input_file.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

namespace apart {
namespace {

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

}  // namespace

std::string product_of_part(const std::string& part) {
  size_t dash = part.rfind('-');
  if (dash == std::string::npos || dash + 1 == part.size()) return part;
  for (size_t i = dash + 1; i < part.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(part[i]))) return part;
  return part.substr(0, dash);
}

Mask names_to_mask(const std::vector<std::string>& parts, const std::vector<std::string>& names, const std::string& what,
                   const std::string& source) {
  Mask m;
  for (const std::string& n : names) {
    auto it = std::find(parts.begin(), parts.end(), n);
    if (it == parts.end()) throw_input_error(source, 0, "unknown " + what + " part '" + n + "'");
    m.insert(static_cast<size_t>(it - parts.begin()));
  }
  return m;
}

std::optional<std::string> tool_from_file(const std::vector<std::pair<std::string, std::string>>& file, const std::string& part,
                                          bool with_default) {
  for (const std::string& key : {part, product_of_part(part), std::string("*")}) {
    if (key == "*" && !with_default) break;
    for (const auto& [name, tool] : file)
      if (name == key) return tool;
  }
  return std::nullopt;
}

std::vector<std::pair<std::string, std::string>> read_tools_file(const std::string& path) {
  std::istringstream in(read_input_file(path, "tools file"));
  std::vector<std::pair<std::string, std::string>> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    if (trim(line).empty()) continue;
    auto arrow = line.find("->");
    if (arrow == std::string::npos) throw_input_error(path, number, "expected 'Name -> Tool'");
    std::string name = trim(line.substr(0, arrow)), tool = trim(line.substr(arrow + 2));
    if (name.empty() || tool.empty()) throw_input_error(path, number, "expected 'Name -> Tool'");
    out.emplace_back(name, tool);
  }
  return out;
}

void check_start_tool(const std::vector<std::string>& tools, const Objective& objective, const std::string& source) {
  if (objective.start_tool == Objective{}.start_tool) return;
  std::set<std::string> used;
  for (const std::string& t : tools) {
    if (t.empty() || t == objective.start_tool) return;  // a part is taken with it
    used.insert(t);
  }
  std::string list;
  for (const std::string& t : used) list += (list.empty() ? "" : ", ") + t;
  throw_input_error(source, 0, "start tool '" + objective.start_tool + "' is no part's tool (tools: " + list + ")");
}


}  // namespace apart
