#include "reports/inspect_report.h"

#include "geometry/coaxial_fits.h"
#include "geometry/joints.h"
#include "pipeline/overlap_units.h"
#include "planning/json_values.h"
#include "reports/report_json.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <sstream>

namespace apart {
namespace {

std::string clearance_text(const Assembly& a) { return a.clearance ? format_rational(*a.clearance) : "0"; }

// printf's formatting into a string (the part table's columns).
std::string printed(const char* format, ...) {
  char buffer[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return buffer;
}

struct PartSummary {
  std::string name;
  size_t solids = 0, triangles = 0;
  Rational size;  // volume (3D) or area (2D), exact
  Vec3 min, max;
};

PartSummary summarize(const Assembly& a, const Part& part) {
  PartSummary s{part.name, a.dimension == 3 ? part.placed_solids.size() : part.placed_polygons.size(), part.triangle_count(), 0, {}, {}};
  bool first = true;
  auto extend = [&](const Vec3& p) {
    if (first) s.min = s.max = p, first = false;
    for (int k = 0; k < 3; ++k) s.min[k] = std::min(s.min[k], p[k]), s.max[k] = std::max(s.max[k], p[k]);
  };
  for (const auto& mesh : part.placed_solids) {
    s.size += six_signed_volume(mesh) / 6;
    for (const auto& p : mesh.vertices) extend(p);
  }
  for (const auto& polygon : part.placed_polygons) {
    s.size += twice_signed_area(polygon) / 2;
    for (const auto& p : polygon.vertices) extend({p.x, p.y, 0});
  }
  return s;
}

// "[0, 1, 0]": an axis as an annotation file writes it (exact).
std::string axis_text(const Vec3& v) {
  return "[" + format_rational(v.x) + ", " + format_rational(v.y) + ", " + format_rational(v.z) + "]";
}

std::string fixed_text(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

// Overlap triage (issue 35): every interpenetrating pair with its class. A joint: an annotation
// (stated, inferred, or a screw through a tight hole) explains it. A sliver: it overlapped before
// the clearance and no longer does, with no joint: the tessellation's. Unexplained: it is still
// there with no joint, and its parts are planned as one unit (--overlaps units).
struct OverlapClass {
  std::string first, second, kind, detail;
  Rational volume;
};

std::vector<OverlapClass> overlap_classes(const Assembly& a, const AssemblyCheck& check) {
  std::vector<OverlapClass> out;
  auto joint_between = [&](const std::string& x, const std::string& y) -> const Annotation* {
    for (const Annotation& an : a.annotations)
      if (explains_overlap(an) && ((an.first == x && an.second == y) || (an.first == y && an.second == x))) return &an;
    return nullptr;
  };
  auto overlapping_now = [&](const std::string& x, const std::string& y) {
    return std::any_of(check.overlaps.begin(), check.overlaps.end(), [&](const Overlap& o) {
      const std::string &p = a.parts[o.first].name, &q = a.parts[o.second].name;
      return (p == x && q == y) || (p == y && q == x);
    });
  };
  for (const Overlap& o : check.overlaps)
    if (const Annotation* an = o.intended ? joint_between(a.parts[o.first].name, a.parts[o.second].name) : nullptr)
      out.push_back({a.parts[o.first].name, a.parts[o.second].name, an->kind == "pass" ? "unexplained" : "joint",
                     an->kind == "pass" ? "read as passing through each other" : an->kind + " [" + an->first + ", " + an->second + "]",
                     o.measure});
  for (const Assembly::OverlapUnit& u : a.overlap_units)
    for (const Assembly::OverlapPair& p : u.pairs)
      out.push_back({p.first, p.second, "unexplained", "planned as one unit '" + u.name + "'", p.volume});
  for (const Assembly::SeatedInsert& i : a.seated_inserts)
    if (i.overlap > 0) out.push_back({i.insert, i.host, "joint", "insert seated in '" + i.host + "': stays in it", i.overlap});
  for (const Assembly::OverlapPair& p : a.overlaps_before_clearance) {
    const std::string x = unit_of(a, p.first), y = unit_of(a, p.second);
    if (x == y) continue;  // inside a unit: listed with it (or absorbed there)
    if (const Annotation* an = joint_between(x, y)) {
      if (!overlapping_now(x, y))
        out.push_back({p.first, p.second, "joint", an->kind + " [" + an->first + ", " + an->second + "], the overlap gone at the clearance", p.volume});
    } else if (!overlapping_now(x, y)) {
      out.push_back({p.first, p.second, "sliver", "gone at the clearance " + clearance_text(a), p.volume});
    }
  }
  return out;
}

nlohmann::json report_json(const Assembly& a, const std::vector<PartSummary>& parts, const AssemblyCheck& check) {
  nlohmann::json out;
  out["schema"] = kInspectSchema;
  out["file"] = a.source;
  out["dimension"] = a.dimension;
  out["units"] = a.units;
  out["clearance"] = clearance_text(a);
  out["valid"] = check.valid();
  for (size_t i = 0; i < parts.size(); ++i) {
    const auto& p = parts[i];
    const Part& part = a.parts[i];
    nlohmann::json entry{{"name", p.name},
                         {"solids", p.solids},
                         {"triangles", p.triangles},
                         {a.dimension == 3 ? "volume" : "area", to_double(p.size)},
                         {a.dimension == 3 ? "volume_exact" : "area_exact", format_rational(p.size)},
                         {"tool", part.tool},
                         {"fixed", part.fixed},
                         {"fastener", part.fastener}};
    put_vector(entry, "bbox_min", p.min, a.dimension);
    put_vector(entry, "bbox_max", p.max, a.dimension);
    out["parts"].push_back(entry);
  }
  out["contacts"] = nlohmann::json::array();
  for (const Contact& c : check.contacts) out["contacts"].push_back(contact_json(a, c));
  out["fits"] = nlohmann::json::array();
  for (const CoaxialFit& f : coaxial_fits(a))
    out["fits"].push_back({{"kind", to_string(f.kind)},
                           {"shaft", a.parts[f.shaft].name},
                           {"bore", a.parts[f.bore].name},
                           {"shaft_radius", f.shaft_radius},
                           {"bore_radius", f.bore_radius},
                           {"length", f.length},
                           {"axis", f.axis}});
  const JointInference joints = infer_joints(a, check);
  out["inferred_joints"] = nlohmann::json::array();
  for (const InferredJoint& j : joints.joints) {
    nlohmann::json entry{{"kind", j.kind},
                         {"parts", {a.parts[j.fastener].name, a.parts[j.held].name}},
                         {"evidence", j.evidence},
                         {"applicable", j.confirmed},
                         {"dropped", dropped_by(a, j) != nullptr}};
    if (j.axis) entry["axis_exact"] = {format_rational(j.axis->x), format_rational(j.axis->y), format_rational(j.axis->z)};
    out["inferred_joints"].push_back(entry);
  }
  out["unpaired_fasteners"] = joints.unpaired;
  out["defects"] = nlohmann::json::array();
  for (const Finding& f : check.findings)
    out["defects"].push_back(
        {{"part", f.part}, {"solid", f.solid}, {"defect", to_string(f.defect)}, {"detail", f.detail}, {"where", f.where}});
  out["unchecked_solids"] = nlohmann::json::array();
  for (const auto& [part, solid] : check.unchecked_solids)
    out["unchecked_solids"].push_back({{"part", a.parts[part].name}, {"solid", solid}});
  out["solids_overlaps"] = nlohmann::json::array();
  for (const SolidsOverlap& o : check.solids_overlaps)
    out["solids_overlaps"].push_back({{"part", a.parts[o.part].name},
                                      {"solids", {o.first, o.second}},
                                      {"measure", to_double(o.measure)},
                                      {"measure_exact", format_rational(o.measure)}});
  out["overlap_classes"] = nlohmann::json::array();
  for (const OverlapClass& c : overlap_classes(a, check))
    out["overlap_classes"].push_back({{"parts", {c.first, c.second}}, {"class", c.kind}, {"detail", c.detail},
                                      {"volume", to_double(c.volume)}, {"volume_exact", format_rational(c.volume)}});
  out["units_planned"] = overlap_units_json(a);
  out["overlaps"] = nlohmann::json::array();
  for (const Overlap& o : check.overlaps)
    out["overlaps"].push_back({{"parts", {a.parts[o.first].name, a.parts[o.second].name}},
                               {"measure", to_double(o.measure)},
                               {"measure_exact", format_rational(o.measure)},
                               {"intended", o.intended}});
  if (!a.step_subassemblies.empty()) {
    out["subassemblies"] = nlohmann::json::array();
    for (const Assembly::Subassembly& sub : a.step_subassemblies) out["subassemblies"].push_back({{"name", sub.name}, {"parts", sub.parts}});
  }
  out["annotations"] = nlohmann::json::array();
  for (const Annotation& an : a.annotations) {
    nlohmann::json entry = {{"kind", an.kind}, {"parts", {an.first, an.second}}};
    if (an.axis) entry["axis_exact"] = {format_rational(an.axis->x), format_rational(an.axis->y), format_rational(an.axis->z)};
    out["annotations"].push_back(entry);
  }
  return out;
}

void print_text(std::ostream& cout, const Assembly& a, const std::vector<PartSummary>& parts, const AssemblyCheck& check, double seconds) {
  cout << "assembly " << a.source << ": " << a.dimension << "D, units " << a.units << ", " << parts.size()
            << " parts, clearance " << clearance_text(a) << "\n\n";
  cout << printed("%-24s %6s %9s %14s  %s\n", "part", "solids", "triangles", a.dimension == 3 ? "volume" : "area", "bounding box");
  for (size_t i = 0; i < parts.size(); ++i) {
    const auto& p = parts[i];
    const Part& part = a.parts[i];
    std::string box = "[" + fixed_text(to_double(p.min.x)) + ", " + fixed_text(to_double(p.min.y)) +
                      (a.dimension == 3 ? ", " + fixed_text(to_double(p.min.z)) : "") + "] - [" +
                      fixed_text(to_double(p.max.x)) + ", " + fixed_text(to_double(p.max.y)) +
                      (a.dimension == 3 ? ", " + fixed_text(to_double(p.max.z)) : "") + "]";
    std::string extra;
    if (part.fixed) extra += " fixed";
    if (!part.tool.empty()) extra += " tool=" + part.tool;
    if (!part.fastener.empty()) extra += " fastener=" + part.fastener;
    cout << printed("%-24s %6zu %9zu %14s  %s%s\n", p.name.c_str(), p.solids, p.triangles, fixed_text(to_double(p.size)).c_str(),
                    box.c_str(), extra.c_str());
  }
  if (!a.step_subassemblies.empty()) {
    cout << "\nsubassemblies of the STEP file (" << a.step_subassemblies.size() << "; `keep_together: NAME` imports one as a part):\n";
    for (const Assembly::Subassembly& sub : a.step_subassemblies) {
      std::string parts;
      for (const std::string& p : sub.parts) parts += (parts.empty() ? "" : ", ") + p;
      cout << "  " << sub.name << ": " << parts << "\n";
    }
  }
  cout << "\ncontacts (" << check.contacts.size() << "):\n";
  for (const Contact& c : check.contacts) {
    std::string measure = c.kind == ContactKind::face ? (a.dimension == 3 ? ", area " : ", length ") + fixed_text(c.measure)
                          : c.kind == ContactKind::edge ? ", length " + fixed_text(c.measure)
                                                        : "";
    cout << "  " << a.parts[c.first].name << " - " << a.parts[c.second].name << ": " << to_string(c.kind)
              << " contact" << measure << " at " << c.where << "\n";
  }
  for (const Annotation& an : a.annotations)
    cout << "  annotation: " << an.first << " " << (an.kind == "pass" ? "passes through" : an.kind)
              << (an.kind == "clip" ? " on " : an.kind == "pass" ? " " : " into ") << an.second
              << (an.kind == "clip"   ? " (its spring: it comes off first, what it holds stays until then)"
                  : an.kind == "pass" ? " (an unexplained overlap read as modelling: neither blocks the other)"
                                      : "")
              << (an.axis ? (an.kind == "fit" ? ", slides out along " : ", unscrews along ") + direction_text(*an.axis) : "") << "\n";
  for (const Overlap& o : check.overlaps)
    if (o.intended)
      cout << "  intended interference (a threaded, fit or clip annotation): " << a.parts[o.first].name << " - " << a.parts[o.second].name << ", volume "
                << fixed_text(to_double(o.measure)) << " " << a.units << "^3\n";
  const std::vector<CoaxialFit> fits = coaxial_fits(a);
  if (!fits.empty()) {
    cout << "\nfits of coaxial cylinders in the B-rep (" << fits.size() << "):\n";
    for (const CoaxialFit& f : fits) cout << "  " << describe(f, a) << "\n";
  }
  const JointInference joints = infer_joints(a, check);
  if (!joints.joints.empty() || !joints.unpaired.empty()) {
    cout << "\njoints inferred from names, fits and overlaps (" << joints.joints.size()
              << "; state them under 'annotations' or give `joints: inferred`)"
              << (!a.clearance || *a.clearance == 0
                      ? std::string()
                      : ", here after the clearance " + clearance_text(a) +
                            " (`joints: inferred` infers before it, where the overlaps it removes are evidence too; the annotations above "
                            "are what was applied)")
              << ":\n";
    for (const InferredJoint& j : joints.joints)
      cout << "  " << (j.axis ? "{" : "") << j.kind << ": [" << a.parts[j.fastener].name << ", " << a.parts[j.held].name << "]"
                << (j.axis ? ", axis: " + axis_text(*j.axis) + "}" : "") << "  # "
                << (dropped_by(a, j) ? "(dropped: drop_joints, line " + std::to_string(dropped_by(a, j)->line) + ") "
                    : j.confirmed    ? ""
                                     : "(not applied) ")
                << j.evidence << "\n";
    for (const std::string& u : joints.unpaired) cout << "  not inferred: " << u << "\n";
  }
  const std::vector<OverlapClass> classes = overlap_classes(a, check);
  if (!classes.empty()) {
    size_t joints_n = 0, slivers = 0, unexplained = 0;
    for (const OverlapClass& c : classes) (c.kind == "joint" ? joints_n : c.kind == "sliver" ? slivers : unexplained)++;
    auto count = [](size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); };
    cout << "\noverlaps and what they are (" << count(joints_n, "joint", "joints") << ", "
              << count(slivers, "tessellation sliver", "tessellation slivers") << ", " << unexplained << " unexplained):\n";
    for (const OverlapClass& c : classes)
      cout << "  " << c.kind << ": " << c.first << " - " << c.second << ", volume " << fixed_text(to_double(c.volume)) << " "
                << a.units << (a.dimension == 3 ? "^3" : "^2") << ": " << c.detail << "\n";
    if (unexplained > 0 && !a.overlap_units.empty())
      // What the plan does next is the plan's to say, but the reader of this list should know it.
      cout << "  (where the units leave no plan, the plan of a bare STEP file is made again with these pairs read as "
              "passing through one another, and says so; `overlaps` decides it otherwise)\n";
  }
  if (!check.solids_overlaps.empty()) {
    cout << "\nsolids of one part that overlap (" << check.solids_overlaps.size()
              << "; not a defect: blocking takes the part's union, but its volume, which picks the base, sums its solids):\n";
    for (const SolidsOverlap& o : check.solids_overlaps)
      cout << "  " << a.parts[o.part].name << ": solids " << o.first << " and " << o.second << ", "
                << (a.dimension == 3 ? "volume " : "area ") << fixed_text(to_double(o.measure)) << " " << a.units
                << (a.dimension == 3 ? "^3" : "^2") << (o.where.empty() ? "" : " at " + o.where) << "\n";
  }
  if (check.valid()) {
    const bool intended = std::any_of(check.overlaps.begin(), check.overlaps.end(), [](const Overlap& o) { return o.intended; });
    cout << "\nvalid: closed, manifold, outward, no degenerate faces, no self-intersections, no overlaps"
              << (intended ? " but the intended ones of threads and fits" : "") << " (" << fixed_text(seconds) << " s)\n";
    return;
  }
  cout << "\nINVALID: " << check.findings.size() << " defects\n";
  for (const Finding& f : check.findings) cout << "  " << a.source << ": " << f.describe() << "\n";
  for (const auto& [part, solid] : check.unchecked_solids)
    cout << "not checked for overlaps and contacts (defective): part '" << a.parts[part].name << "' solid " << solid << "\n";
  cout << "repair: fix the model, set a clearance (`clearance: C`) for tessellation overlaps, state an intended "
               "overlap in an assembly file ({threaded: [screw, part]} or {fit: [part, seat], axis: [x, y, z]}), "
               "or leave a part out (`exclude: NAME`)\n";
}

}  // namespace

nlohmann::json to_json(const InspectReport& r) {
  std::vector<PartSummary> parts;
  for (const Part& p : r.assembly.parts) parts.push_back(summarize(r.assembly, p));
  return report_json(r.assembly, parts, r.check);
}

std::string to_text(const InspectReport& r) {
  std::vector<PartSummary> parts;
  for (const Part& p : r.assembly.parts) parts.push_back(summarize(r.assembly, p));
  std::ostringstream out;
  print_text(out, r.assembly, parts, r.check, r.seconds);
  return out.str();
}

}  // namespace apart
