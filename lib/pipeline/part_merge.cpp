#include "pipeline/part_merge.h"

#include <algorithm>
#include <map>

namespace apart {
namespace {

// Renames member names to their merged part's; `renamed` maps every member.
void rename_references(Assembly& assembly, const std::map<std::string, std::string>& renamed, const Reporter& report) {
  auto unit = [&](const std::string& name) {
    const auto it = renamed.find(name);
    return it == renamed.end() ? name : it->second;
  };
  std::vector<Annotation> kept;
  for (Annotation a : assembly.annotations) {
    const std::string first = unit(a.first), second = unit(a.second);
    if (first == second) {
      report.message("overlaps", a.kind + " [" + a.first + ", " + a.second + "] is between two parts of '" + first + "' now: left out");
      continue;
    }
    a.first = first, a.second = second;
    if (std::find(kept.begin(), kept.end(), a) == kept.end()) kept.push_back(a);
  }
  assembly.annotations = std::move(kept);
  for (Assembly::DroppedJoint& d : assembly.dropped_joints) d.first = unit(d.first), d.second = unit(d.second);
  for (Assembly::SeatedInsert& s : assembly.seated_inserts) s.host = unit(s.host);
  std::vector<std::string> targets;
  for (const std::string& t : assembly.targets)
    if (std::find(targets.begin(), targets.end(), unit(t)) == targets.end()) targets.push_back(unit(t));
  assembly.targets = std::move(targets);
  std::vector<std::pair<std::string, std::string>> touching;
  for (const auto& [a, b] : assembly.touching_before_clearance)
    if (unit(a) != unit(b) && std::find(touching.begin(), touching.end(), std::pair(unit(a), unit(b))) == touching.end())
      touching.emplace_back(unit(a), unit(b));
  assembly.touching_before_clearance = std::move(touching);
  for (Assembly::Subassembly& s : assembly.step_subassemblies) {
    std::vector<std::string> parts;
    for (const std::string& p : s.parts)
      if (std::find(parts.begin(), parts.end(), unit(p)) == parts.end()) parts.push_back(unit(p));
    s.parts = std::move(parts);
  }
}

}  // namespace

void merge_part_groups(Assembly& assembly, const std::vector<PartGroup>& groups, const Reporter& report) {
  std::map<std::string, std::string> renamed;
  std::vector<bool> merged_away(assembly.parts.size(), false);
  for (const PartGroup& group : groups) {
    Part whole;
    whole.name = group.name;
    whole.line = assembly.parts[group.members.front()].line;
    whole.convex_pieces = true;
    for (size_t p : group.members) {
      const Part& part = assembly.parts[p];
      whole.solids.insert(whole.solids.end(), part.placed_solids.begin(), part.placed_solids.end());
      whole.polygons.insert(whole.polygons.end(), part.placed_polygons.begin(), part.placed_polygons.end());
      whole.cylinders.insert(whole.cylinders.end(), part.cylinders.begin(), part.cylinders.end());
      whole.fixed = whole.fixed || part.fixed;
      whole.convex_pieces = whole.convex_pieces && part.convex_pieces;
      if (whole.tool.empty()) {
        whole.tool = part.tool;
      } else if (!part.tool.empty() && part.tool != whole.tool) {
        report.message("overlaps", "'" + group.name + "' takes the tool '" + whole.tool + "' of its first part, not '" + part.tool +
                                       "' of '" + part.name + "'");
      }
    }
    whole.placed_solids = whole.solids;
    whole.placed_polygons = whole.polygons;
    for (size_t p : group.members) renamed[assembly.parts[p].name] = group.name;
    for (size_t k = 1; k < group.members.size(); ++k) merged_away[group.members[k]] = true;
    assembly.parts[group.members.front()] = std::move(whole);
  }
  std::vector<Part> kept;
  for (size_t p = 0; p < assembly.parts.size(); ++p)
    if (!merged_away[p]) kept.push_back(std::move(assembly.parts[p]));
  assembly.parts = std::move(kept);
  rename_references(assembly, renamed, report);
}

}  // namespace apart
