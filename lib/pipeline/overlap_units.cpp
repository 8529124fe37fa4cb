#include "pipeline/overlap_units.h"

#include "core/union_find.h"
#include "geometry/check_assembly.h"
#include "geometry/joints.h"
#include "pipeline/part_merge.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>

namespace apart {
namespace {

std::string volume_text(const Rational& volume, const Assembly& assembly) {
  char text[48];
  std::snprintf(text, sizeof text, "%.3g", to_double(volume));
  return std::string(text) + " " + assembly.units + (assembly.dimension == 3 ? "^3" : "^2");
}

// A screw whose thread the joints put in one part that overlaps another too passes through a
// tight (or tessellated) hole of that one: it clamps it as it holds its thread's part, so the
// other part stays until the screw is out, and the screw leaves it along the same axis (the
// ADXL board's tapping screws through the board into the mount; the bowden module's M3x8
// through the spacer into a chain anchor). Stated as a threaded joint of its own.
bool passes_through(Assembly& assembly, const Overlap& o, const Reporter& report) {
  for (const auto& [screw, other] : {std::pair(o.first, o.second), std::pair(o.second, o.first)}) {
    const std::string& name = assembly.parts[screw].name;
    const auto thread = std::find_if(assembly.annotations.begin(), assembly.annotations.end(),
                                     [&](const Annotation& a) { return a.kind == "threaded" && a.first == name && a.axis; });
    if (thread == assembly.annotations.end()) continue;
    const Annotation through{"threaded", name, assembly.parts[other].name, 0, thread->axis};
    report.message("overlaps", "'" + name + "' (screwed into '" + thread->second + "') passes through '" + through.second + "' (" +
                                   volume_text(o.measure, assembly) + " of overlap): it clamps it, and leaves it along the same axis");
    assembly.annotations.push_back(through);
    return true;
  }
  return false;
}

// A part named a spring clip that overlaps one not so named is on it: the overlap is its spring
// (the hotend's clips on the heater block and the nozzle). Stated as a clip joint: it comes off
// first, and what it holds stays until then.
bool clips_onto(Assembly& assembly, const Overlap& o, const Reporter& report) {
  for (const auto& [clip, held] : {std::pair(o.first, o.second), std::pair(o.second, o.first)}) {
    const std::string &name = assembly.parts[clip].name, &on = assembly.parts[held].name;
    if (!spring_clip_name(name) || spring_clip_name(on)) continue;
    report.message("overlaps", "'" + name + "' is named a clip and overlaps '" + on + "' (" + volume_text(o.measure, assembly) +
                                   "): its spring; it holds '" + on + "' and comes off first");
    assembly.annotations.push_back({"clip", name, on, 0, std::nullopt});
    return true;
  }
  return false;
}

// A printed circuit board by its name (geometry/joints.h) and shape: a plate whose thinnest side
// along an axis is at most a fifth of the other two. Its normal, that axis; none for a board
// turned off the axes (the overlap then stays unexplained).
std::optional<size_t> board_axis(const Part& part) {
  const std::optional<Box3> box = placed_box(part);
  if (!board_name(part.name) || !box) return std::nullopt;
  for (size_t k = 0; k < 3; ++k) {
    const Rational thin = box->max[k] - box->min[k];
    const Rational a = box->max[(k + 1) % 3] - box->min[(k + 1) % 3], b = box->max[(k + 2) % 3] - box->min[(k + 2) % 3];
    if (thin * 5 <= a && thin * 5 <= b) return k;
  }
  return std::nullopt;
}

// A part whose pins are in a circuit board (a through-hole connector: the Daylight bar's JST
// connectors) comes out of it along the board's normal, on the side its body stands, once
// desoldered: a fit along that axis. Its tool stays (Costa's tools are grippers; desoldering is
// work before the step, and a tool change there cost the branch-and-bound its proof on the
// Daylight board: 0.008 s proven without, not proven in 15 s with).
bool pins_in_board(Assembly& assembly, const Overlap& o, const Reporter& report) {
  for (const auto& [pins, board] : {std::pair(o.first, o.second), std::pair(o.second, o.first)}) {
    const Part &part = assembly.parts[pins], &plate = assembly.parts[board];
    const std::optional<size_t> axis = board_axis(plate);
    const std::optional<Box3> own = placed_box(part), under = placed_box(plate);
    if (!axis || board_axis(part) || !own) continue;
    const Rational side = (own->min[*axis] + own->max[*axis]) - (under->min[*axis] + under->max[*axis]);  // twice the centres' difference
    if (side == 0) continue;
    Vec3 out{0, 0, 0};
    out[*axis] = side > 0 ? 1 : -1;
    report.message("overlaps", "'" + part.name + "' overlaps the board '" + plate.name + "' (" + volume_text(o.measure, assembly) +
                                   "): its pins, soldered through it; it leaves along the board's normal " + direction_text(out) +
                                   ", desoldered");
    assembly.annotations.push_back({"fit", part.name, plate.name, 0, out});
    return true;
  }
  return false;
}

// The overlaps no joint explains, once the joints read here (a screw through a hole, a clip, pins
// in a board) are stated as annotations.
std::vector<Overlap> unexplained_overlaps(Assembly& assembly, const Reporter& report, OverlapMemo* memo) {
  CheckOptions check;
  check.contacts = false;
  check.within_parts = false;
  check.report = report;
  check.memo = memo;
  const AssemblyCheck checked = check_assembly(assembly, check);
  std::vector<Overlap> out;
  for (const Overlap& o : checked.overlaps) {
    if (o.intended) continue;
    if (passes_through(assembly, o, report) || clips_onto(assembly, o, report) || pins_in_board(assembly, o, report)) continue;
    out.push_back(o);
  }
  return out;
}

}  // namespace

size_t let_unexplained_overlaps_pass(Assembly& assembly, const Reporter& report, OverlapMemo* memo, bool say_each) {
  const std::vector<Overlap> unexplained = unexplained_overlaps(assembly, report, memo);
  for (const Overlap& o : unexplained) {
    const std::string &a = assembly.parts[o.first].name, &b = assembly.parts[o.second].name;
    assembly.annotations.push_back({"pass", a, b, 0, std::nullopt});
    assembly.passing_overlaps.push_back({a, b, o.measure, o.where});
    if (say_each)
      report.message("overlaps", "interpenetrating with no joint to explain it: '" + a + "' and '" + b + "' (" +
                                     volume_text(o.measure, assembly) + " at " + o.where +
                                     "): read as passing through each other (neither blocks the other)");
  }
  return unexplained.size();
}

size_t passing_overlaps_into_units(Assembly& assembly, const Reporter& report) {
  const std::vector<Assembly::OverlapPair> unexplained = std::move(assembly.passing_overlaps);
  assembly.passing_overlaps.clear();
  std::erase_if(assembly.annotations, [](const Annotation& a) { return a.kind == "pass"; });
  UnionFind groups(assembly.parts.size());
  auto index = [&](const std::string& name) { return *assembly.find(name); };
  for (const Assembly::OverlapPair& o : unexplained) groups.join(index(o.first), index(o.second));
  if (unexplained.empty()) return 0;
  std::map<size_t, std::vector<size_t>> members;  // root -> part indices, ascending
  for (size_t p = 0; p < assembly.parts.size(); ++p) members[groups.find(p)].push_back(p);
  std::vector<PartGroup> groups_to_merge;
  std::vector<Assembly::OverlapUnit> units;
  for (const auto& [root, parts] : members) {
    if (parts.size() < 2) continue;
    Assembly::OverlapUnit unit;
    for (size_t p : parts) {
      unit.name += (unit.name.empty() ? "" : "+") + assembly.parts[p].name;
      unit.parts.push_back(assembly.parts[p].name);
    }
    while (assembly.find(unit.name)) unit.name += "'";  // a part of that name already: never two of one name
    std::string pairs;
    size_t listed = 0, count = 0;
    for (const Assembly::OverlapPair& o : unexplained) {
      if (groups.find(index(o.first)) != root) continue;
      unit.pairs.push_back({o.first, o.second, o.volume, o.where});
      ++count;
      if (listed++ < 4)
        pairs += (pairs.empty() ? "" : ", ") + std::string("'") + o.first + "' and '" + o.second + "' (" + volume_text(o.volume, assembly) +
                 " at " + o.where + ")";
    }
    if (count > 4) pairs += ", ...";
    report.message("overlaps", "interpenetrating with no joint to explain it: " + pairs + ". Planned as one unit '" + unit.name +
                                   "' (its parts leave together); state a joint, leave a part out (`exclude: NAME`) or refuse "
                                   "(`overlaps: refuse`)");
    groups_to_merge.push_back({unit.name, parts});
    units.push_back(std::move(unit));
  }
  merge_part_groups(assembly, groups_to_merge, report);
  assembly.overlap_units.insert(assembly.overlap_units.end(), units.begin(), units.end());
  return units.size();
}

size_t merge_unexplained_overlaps(Assembly& assembly, const Reporter& report, OverlapMemo* memo) {
  let_unexplained_overlaps_pass(assembly, report, memo, false);
  return passing_overlaps_into_units(assembly, report);
}

std::string unit_of(const Assembly& assembly, const std::string& part) {
  for (const Assembly::SeatedInsert& s : assembly.seated_inserts)  // its host, or the host's unit (renamed along)
    if (s.insert == part) return s.host;
  for (const Assembly::OverlapUnit& u : assembly.overlap_units)
    if (std::find(u.parts.begin(), u.parts.end(), part) != u.parts.end()) return u.name;
  return part;
}

}  // namespace apart
