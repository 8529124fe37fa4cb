#include "planning/why_not.h"

#include "core/option_ref.h"

#include "planning/json_values.h"

#include <algorithm>
#include <bit>
#include <map>

namespace apart {

WhyNot why_not(const Problem& problem) {
  WhyNot out;
  out.residue = problem.stuck_residue();
  const Mask stuck = out.residue & problem.targets();
  const size_t cells = problem.table().cell_count();
  for (size_t p = 0; p < problem.part_count(); ++p) {
    if (!stuck.has(p)) continue;
    StuckPart s;
    s.part = p;
    std::map<size_t, size_t> count;
    int fewest = -1;
    for (size_t c = 0; c < cells; ++c) {
      const Mask in_the_way = problem.blockers_of(p, c) & out.residue;
      for (size_t q = 0; q < problem.part_count(); ++q)
        if (in_the_way.has(q)) ++count[q];
      const int n = in_the_way.count();
      if (n > 0 && (fewest < 0 || n < fewest)) fewest = n, s.fewest_cell = c, s.fewest = in_the_way;
    }
    for (const auto& [q, n] : count) s.blockers.push_back({q, n});
    std::stable_sort(s.blockers.begin(), s.blockers.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    out.stuck.push_back(s);
  }
  if (stuck) {
    const std::vector<StepChoice> sets = problem.subassembly_choices(out.residue);
    if (!sets.empty()) out.together = sets.front();
  }
  return out;
}

std::vector<std::string> why_not_lines(const Problem& problem, const WhyNot& why) {
  const auto& names = problem.part_names();
  const size_t cells = problem.table().cell_count();
  const std::string unit = problem.table().continuous() ? " cells" : " directions";
  std::vector<std::string> lines;
  for (const StuckPart& s : why.stuck) {
    std::string by;
    for (const auto& [q, n] : s.blockers)
      by += (by.empty() ? "" : ", ") + names[q] + (problem.fixed().has(q) ? " (fixed)" : "") + " in " + std::to_string(n);
    lines.push_back(names[s.part] + ": blocked in all " + std::to_string(cells) + unit + " by " + by + "; fewest in the way along " +
                    direction_text(problem.table().cells()[s.fewest_cell].representative) + ": " + mask_to_string(s.fewest, names));
  }
  // What would help, from what was found.
  std::vector<std::string> help;
  for (const StuckPart& s : why.stuck)
    if (s.fewest.count() == 1) {
      const size_t q = s.fewest.first();
      help.push_back(names[s.part] + " would leave along " + direction_text(problem.table().cells()[s.fewest_cell].representative) +
                     " without " + names[q] + (problem.fixed().has(q) ? " (fixed: drop it from `fixed`)" : " (leave it out: " + option_ref("exclude", names[q]) + ")"));
    }
  if (why.together)
    help.push_back(mask_to_string(why.together->moving, names) + " leave together along " +
                   direction_text(problem.table().cells()[why.together->cell].representative) +
                   (problem.subassemblies() ? "" : ": allow subassembly steps (`subassemblies`)"));
  if (!problem.table().continuous()) help.push_back("a finite direction set was used: continuous direction cells (`directions: continuous`) try every direction");
  help.push_back("intended interference (a press fit, a thread cut into plastic) reads as blocking: a clearance (`clearance: C`) "
                 "or a joint annotation ({threaded: ...} with its axis, {fit: [part, seat], axis: ...}) states it; apart inspect lists "
                 "the overlaps and contacts between these parts");
  for (const std::string& h : help) lines.push_back("would help: " + h);
  return lines;
}

nlohmann::json why_not_json(const Problem& problem, const WhyNot& why) {
  const auto& names = problem.part_names();
  nlohmann::json stuck = nlohmann::json::array();
  for (const StuckPart& s : why.stuck) {
    nlohmann::json blockers = nlohmann::json::array();
    for (const auto& [q, n] : s.blockers) blockers.push_back({{"part", names[q]}, {"cells", n}, {"fixed", problem.fixed().has(q)}});
    nlohmann::json fewest = nlohmann::json::array();
    for (size_t q = 0; q < names.size(); ++q)
      if (s.fewest.has(q)) fewest.push_back(names[q]);
    nlohmann::json entry{{"part", names[s.part]}, {"blocked_cells", problem.table().cell_count()}, {"blockers", blockers}, {"fewest", fewest}};
    put_vector(entry, "fewest_direction", problem.table().cells()[s.fewest_cell].representative);
    stuck.push_back(entry);
  }
  nlohmann::json residue = nlohmann::json::array();
  for (size_t q = 0; q < names.size(); ++q)
    if (why.residue.has(q)) residue.push_back(names[q]);
  nlohmann::json out{{"stuck", stuck}, {"residue", residue}, {"together", nullptr}};
  if (why.together) {
    nlohmann::json moving = nlohmann::json::array();
    for (size_t q = 0; q < names.size(); ++q)
      if (why.together->moving.has(q)) moving.push_back(names[q]);
    out["together"] = {{"moving", moving}};
    put_vector(out["together"], "direction", problem.table().cells()[why.together->cell].representative);
  }
  return out;
}

}  // namespace apart
