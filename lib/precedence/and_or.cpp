#include "precedence/and_or.h"

#include "core/escape.h"

#include "core/error.h"
#include "core/output_file.h"

#include "model/strict_yaml.h"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace apart {

std::vector<std::vector<BlockerFamily>> and_or_precedence(const BlockingTable& table, Scope scope) {
  const size_t n = table.part_count();
  std::vector<std::vector<BlockerFamily>> out(n);
  for (size_t p = 0; p < n; ++p) {
    std::vector<BlockerFamily> all;
    for (size_t c = 0; c < table.cell_count(); ++c) {
      PartSet b = table.blockers(p, c, scope);
      b.reset(p);
      auto it = std::find_if(all.begin(), all.end(), [&](const BlockerFamily& f) { return f.blockers == b; });
      if (it == all.end()) all.push_back({b, {c}});
      else it->cells.push_back(c);
    }
    for (const BlockerFamily& f : all) {
      bool dominated = false;
      for (const BlockerFamily& g : all) dominated = dominated || (g.blockers != f.blockers && g.blockers.is_subset_of(f.blockers));
      if (!dominated) out[p].push_back(f);
    }
  }
  return out;
}

bool is_precedence_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".yaml" && ext != ".yml") return false;
  try {
    YAML::Node root = YAML::LoadFile(path);
    return root.IsMap() && root["precedence"];
  } catch (const YAML::Exception&) {
    return false;
  }
}

static PrecedenceModel read_precedence_unguarded(const std::string& path) {
  StrictYaml r(path, "precedence file");
  const YAML::Node& root = r.root();
  r.keys(root, {"precedence", "parts", "fixed", "fasteners", "targets", "tools", "points", "directions", "removal", "description"}, "precedence file");
  if (r.text(root["precedence"], "precedence (the format's version)") != "1")
    r.fail(root["precedence"], "unknown precedence file version '" + root["precedence"].as<std::string>() + "' (this apart reads version 1)");
  if (!root["parts"] || !root["directions"] || !root["removal"])
    throw_input_error(path, 0, "a precedence file needs 'parts', 'directions' and 'removal'");
  std::vector<std::string> names;
  std::map<std::string, size_t> index;
  for (const auto& p : r.sequence(root["parts"], "parts")) {
    std::string name = r.text(p, "part name");
    if (!index.emplace(name, names.size()).second) r.fail(p, "part '" + name + "' listed twice");
    names.push_back(name);
  }
  auto part = [&](const YAML::Node& n) {
    std::string name = r.text(n, "part name");
    auto it = index.find(name);
    if (it == index.end()) r.fail(n, "unknown part '" + name + "'");
    return it->second;
  };
  std::vector<DirectionCell> cells;
  std::map<std::string, size_t> direction;
  if (!root["directions"].IsMap() || root["directions"].size() == 0) r.fail(root["directions"], "directions must name at least one direction");
  for (const auto& kv : root["directions"]) {
    std::string name = kv.first.as<std::string>();
    const YAML::Node& v = r.sequence(kv.second, "direction '" + name + "'");
    if (v.size() != 3) r.fail(kv.second, "direction '" + name + "' needs three numbers");
    Vec3 d;
    try {
      for (int k = 0; k < 3; ++k) d[k] = parse_rational(r.text(v[static_cast<size_t>(k)], "coordinate"));
    } catch (const std::invalid_argument& e) {
      r.fail(kv.second, e.what());
    }
    if (is_zero(d)) r.fail(kv.second, "direction '" + name + "' is the zero vector");
    direction[name] = cells.size();
    cells.push_back({0, primitive(d)});
  }
  PrecedenceModel m;
  m.source = path;
  m.tools.assign(names.size(), "");
  m.points.assign(names.size(), {0, 0, 0});
  if (root["fixed"])
    for (const auto& f : r.sequence(root["fixed"], "fixed")) m.fixed.push_back(names[part(f)]);
  if (root["fasteners"])
    for (const auto& f : r.sequence(root["fasteners"], "fasteners")) m.fasteners.push_back(names[part(f)]);
  if (root["targets"])
    for (const auto& f : r.sequence(root["targets"], "targets")) m.targets.push_back(names[part(f)]);
  if (root["tools"]) {
    r.keys(root["tools"], std::set<std::string>(names.begin(), names.end()), "tools (part names)");
    for (const auto& kv : root["tools"]) m.tools[index.at(kv.first.as<std::string>())] = r.text(kv.second, "tool");
  }
  if (root["points"]) {
    r.keys(root["points"], std::set<std::string>(names.begin(), names.end()), "points (part names)");
    for (const auto& kv : root["points"]) {
      const YAML::Node& v = r.sequence(kv.second, "point");
      if (v.size() != 3) r.fail(kv.second, "a point needs three numbers (metres)");
      for (size_t k = 0; k < 3; ++k) m.points[index.at(kv.first.as<std::string>())][k] = r.number(v[k], "a point's coordinate (metres)");
    }
  }
  const size_t n = names.size();
  auto table = std::make_shared<BlockingTable>(names, cells, false);
  std::vector<std::vector<bool>> listed(n, std::vector<bool>(cells.size(), false));
  std::vector<bool> has_entry(n, false);
  r.keys(root["removal"], std::set<std::string>(names.begin(), names.end()), "removal (part names)");
  for (const auto& kv : root["removal"]) {
    size_t p = index.at(kv.first.as<std::string>());
    has_entry[p] = true;
    for (const auto& entry : r.sequence(kv.second, "removal of '" + names[p] + "'")) {
      r.keys(entry, {"after", "along"}, "removal entry");
      if (!entry["along"]) r.fail(entry, "a removal entry needs 'along' (directions)");
      PartSet after(n);
      if (entry["after"])
        for (const auto& q : r.sequence(entry["after"], "after")) {
          size_t b = part(q);
          if (b == p) r.fail(q, "part '" + names[p] + "' cannot wait for itself");
          after.set(b);
        }
      for (const auto& d : r.sequence(entry["along"], "along")) {
        std::string dn = r.text(d, "direction name");
        auto it = direction.find(dn);
        if (it == direction.end()) r.fail(d, "unknown direction '" + dn + "'");
        if (listed[p][it->second]) r.fail(d, "direction '" + dn + "' appears in two entries of '" + names[p] + "'");
        listed[p][it->second] = true;
        for (size_t b = after.find_first(); b != PartSet::npos; b = after.find_next(b))
          for (Scope s : {Scope::global, Scope::local}) table->add_blocker(p, it->second, s, b);
      }
    }
  }
  std::set<std::string> fixed(m.fixed.begin(), m.fixed.end());
  for (size_t p = 0; p < n; ++p) {
    if (!has_entry[p] && !fixed.count(names[p]))
      throw_input_error(path, 0, "part '" + names[p] + "' has no removal entry (give 'after: []' if it is always free)");
    for (size_t c = 0; c < cells.size(); ++c)
      if (!listed[p][c])
        for (size_t b = 0; b < n; ++b)
          if (b != p)
            for (Scope s : {Scope::global, Scope::local}) table->add_blocker(p, c, s, b);
  }
  m.table = table;
  return m;
}

void save_precedence(const std::string& path, const BlockingTable& table, Scope scope, const std::vector<std::string>& fixed,
                     const std::vector<std::string>& tools, const std::vector<std::array<double, 3>>& points) {
  const auto& names = table.part_names();
  auto families = and_or_precedence(table, scope);
  std::set<size_t> used;
  for (const auto& list : families)
    for (const BlockerFamily& f : list) used.insert(f.cells.begin(), f.cells.end());
  std::map<size_t, std::string> dname;
  for (size_t c : used) dname[c] = "d" + std::to_string(c + 1);
  std::ostringstream out;
  auto quoted = [](const std::string& s) { return yaml_string(s); };  // names are data (issue 34)
  out << "# apart precedence file: for each part, the sets of parts whose removal frees it (minimal\n"
      << "# blocker families) and the directions it then leaves along.\nprecedence: 1\nparts: [";
  for (size_t p = 0; p < names.size(); ++p) out << (p ? ", " : "") << quoted(names[p]);
  out << "]\n";
  if (!fixed.empty()) {
    out << "fixed: [";
    for (size_t i = 0; i < fixed.size(); ++i) out << (i ? ", " : "") << quoted(fixed[i]);
    out << "]\n";
  }
  bool any_tool = false;
  for (const auto& t : tools) any_tool = any_tool || !t.empty();
  if (any_tool) {
    out << "tools:\n";
    for (size_t p = 0; p < names.size(); ++p)
      if (p < tools.size() && !tools[p].empty()) out << "  " << quoted(names[p]) << ": " << quoted(tools[p]) << "\n";
  }
  if (!points.empty()) {
    out << "points:\n";
    for (size_t p = 0; p < names.size() && p < points.size(); ++p) {
      std::ostringstream xyz;
      xyz << std::setprecision(17) << points[p][0] << ", " << points[p][1] << ", " << points[p][2];
      out << "  " << quoted(names[p]) << ": [" << xyz.str() << "]\n";
    }
  }
  out << "directions:\n";
  for (const auto& [c, name] : dname) {
    const Vec3& d = table.cells()[c].representative;
    out << "  " << name << ": [" << format_rational(d.x) << ", " << format_rational(d.y) << ", " << format_rational(d.z) << "]\n";
  }
  out << "removal:\n";
  for (size_t p = 0; p < names.size(); ++p) {
    if (families[p].empty()) continue;
    out << "  " << quoted(names[p]) << ":\n";
    for (const BlockerFamily& f : families[p]) {
      out << "    - {after: [";
      bool first = true;
      for (size_t b = f.blockers.find_first(); b != PartSet::npos; b = f.blockers.find_next(b), first = false)
        out << (first ? "" : ", ") << quoted(names[b]);
      out << "], along: [";
      for (size_t i = 0; i < f.cells.size(); ++i) out << (i ? ", " : "") << dname[f.cells[i]];
      out << "]}\n";
    }
  }
  write_output_file(path, out.str(), "precedence file");
}

PrecedenceModel load_precedence(const std::string& path) {
  return with_yaml_errors(path, [&] { return read_precedence_unguarded(path); });
}

}  // namespace apart
