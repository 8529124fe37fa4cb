#include "pipeline/joint_stage.h"

#include "core/error.h"
#include "geometry/check_assembly.h"
#include "geometry/joints.h"
#include "geometry/proximity.h"
#include "pipeline/stage_timer.h"

#include <algorithm>
#include <set>

namespace apart {

void add_inferred_joints(Assembly& assembly, const std::string& path, const Reporter& report, OverlapMemo* memo, bool inserts_stay) {
  StageTimer timer(report, "joints");
  CheckOptions check_options;  // contacts only for retaining rings (one may only touch its shaft): the slowest check
  check_options.report = report;
  check_options.memo = memo;
  check_options.within_parts = false;  // the joints are between parts
  check_options.contacts = std::any_of(assembly.parts.begin(), assembly.parts.end(),
                                       [](const Part& p) { return fastener_role(p.name) == FastenerRole::retainer; });
  const AssemblyCheck checked = check_assembly(assembly, check_options);
  for (const Overlap& o : checked.overlaps)
    assembly.overlaps_before_clearance.push_back({assembly.parts[o.first].name, assembly.parts[o.second].name, o.measure});
  const JointInference inferred = infer_joints(assembly, checked);
  std::set<const Assembly::DroppedJoint*> used;
  for (const InferredJoint& j : inferred.joints) {
    if (const Assembly::DroppedJoint* drop = dropped_by(assembly, j)) {
      used.insert(drop);
      report.message("joints", "dropped (" + path + " line " + std::to_string(drop->line) + "): " + j.kind + " [" +
                                   assembly.parts[j.fastener].name + ", " + assembly.parts[j.held].name + "]: " + j.evidence);
      continue;
    }
    if (j.kind == "press_fit") {  // pressed out along its axis with a press: a fit, and its tool
      Part& pressed = assembly.parts[j.fastener];
      const std::string& seat = assembly.parts[j.held].name;
      if (!j.confirmed) {
        report.message("joints", "not applied: press fit of '" + pressed.name + "': " + j.evidence);
        continue;
      }
      std::string tool = "gets the tool 'press'";
      if (!pressed.tool.empty()) tool = "keeps its tool '" + pressed.tool + "'";
      else pressed.tool = "press";
      // Between the interfering solids the geometry cannot say which way is free (the plan refuses
      // an overlap no annotation explains): the fit says it, where the B-rep gave the sense.
      const bool stated = std::any_of(assembly.annotations.begin(), assembly.annotations.end(), [&](const Annotation& s) {
        return s.kind == "fit" && ((s.first == pressed.name && s.second == seat) || (s.first == seat && s.second == pressed.name));
      });
      if (j.axis && !stated) assembly.annotations.push_back({"fit", pressed.name, seat, 0, j.axis});
      report.message("joints", "press fit [" + pressed.name + ", " + seat + "]" +
                                   (stated   ? ", as stated"
                                    : j.axis ? ", leaves along " + direction_text(*j.axis)
                                             : " (which way it leaves the B-rep does not say: state {fit: [" + pressed.name + ", " + seat +
                                                   "], axis: [x, y, z]})") +
                                   ", " + tool + ": " + j.evidence);
      continue;
    }
    if (j.kind == "fit" && inserts_stay && fastener_role(assembly.parts[j.fastener].name) == FastenerRole::insert) {
      const std::string &insert = assembly.parts[j.fastener].name, &host = assembly.parts[j.held].name;
      Rational overlap = 0;
      for (const Overlap& o : checked.overlaps)
        if ((o.first == j.fastener && o.second == j.held) || (o.first == j.held && o.second == j.fastener)) overlap = o.measure;
      assembly.seated_inserts.push_back({insert, host, j.seat, overlap});
      continue;
    }
    if (j.kind == "fit") {  // an insert heated out of its host, a nozzle unscrewed from its block: only along the axis
      Part& inserted = assembly.parts[j.fastener];
      if (!j.axis) {
        report.message("joints", "not applied: '" + inserted.name + "' in '" + assembly.parts[j.held].name + "' (state {fit: [" +
                                     inserted.name + ", " + assembly.parts[j.held].name + "], axis: [x, y, z]}): " + j.evidence);
        continue;
      }
      if (inserted.tool.empty()) inserted.tool = j.tool.empty() ? "heat" : j.tool;
    }
    Annotation a{j.kind, assembly.parts[j.fastener].name, assembly.parts[j.held].name, 0, j.axis};
    if (std::any_of(assembly.annotations.begin(), assembly.annotations.end(),
                    [&](const Annotation& s) { return s.kind == a.kind && s.first == a.first && s.second == a.second; }))
      continue;  // stated already: the statement wins
    assembly.annotations.push_back(a);
    report.message("joints", a.kind + " [" + a.first + ", " + a.second + "]" +
                                 (a.axis ? (a.kind == "fit" ? ", leaves along " : ", unscrews along ") + direction_text(*a.axis) : "") + ": " +
                                 j.evidence);
  }
  for (const std::string& line : inferred.unpaired) report.message("joints", "not inferred: " + line);
  for (const Assembly::DroppedJoint& drop : assembly.dropped_joints) {
    if (used.count(&drop)) continue;
    std::string listed;
    for (const InferredJoint& j : inferred.joints)
      listed += (listed.empty() ? "" : ", ") + std::string("[") + assembly.parts[j.fastener].name + ", " + assembly.parts[j.held].name + "]";
    throw_input_error(path, drop.line, "drop_joints: no joint was inferred between '" + drop.first + "' and '" + drop.second +
                                           "' (the inferred ones: " + (listed.empty() ? "none" : listed) + ")");
  }
}

void require_joined_annotations(const Assembly& assembly, const std::string& path, size_t from, const Rational& spread) {
  if (assembly.dimension != 3) return;
  for (size_t k = from; k < assembly.annotations.size(); ++k) {
    const Annotation& a = assembly.annotations[k];
    const auto first = assembly.find(a.first), second = assembly.find(a.second);
    if (!first || !second) continue;
    Rational size = -1;
    for (size_t p : {*first, *second}) {
      Rational longest = 0;
      for (const TriangleMesh& mesh : assembly.parts[p].placed_solids) {
        const Box3 b = bounding_box(mesh);
        for (const Rational& side : {Rational(b.max.x - b.min.x), Rational(b.max.y - b.min.y), Rational(b.max.z - b.min.z)})
          if (side > longest) longest = side;
      }
      if (size < 0 || longest < size) size = longest;
    }
    if (parts_within(assembly, *first, *second, size + spread)) continue;
    throw_input_error(path, a.line, a.kind + " [" + a.first + ", " + a.second + "]: the two parts are further apart than the smaller " +
                                        "one's size (" + format_rational(size) + " " + assembly.units + "), so no " +
                                        (a.kind == "fit" ? "fit" : "thread") + " joins them: a name mixed up? (apart inspect lists the parts and contacts)");
  }
}

}  // namespace apart
