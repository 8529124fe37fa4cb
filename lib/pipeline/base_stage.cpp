#include "pipeline/base_stage.h"

#include "model/check_topology.h"
#include "pipeline/overlap_units.h"

#include <algorithm>
#include <cstdio>

namespace apart {

void name_units_in(const Assembly& assembly, ProblemOptions& options, const Reporter& report) {
  if (assembly.overlap_units.empty()) return;
  for (std::vector<std::string>* names : {&options.fixed, &options.targets, &options.fasteners}) {
    std::vector<std::string> out;
    for (const std::string& name : *names) {
      const std::string unit = unit_of(assembly, name);
      if (unit != name) report.message("overlaps", "'" + name + "' is in the unit '" + unit + "': the unit is meant");
      if (std::find(out.begin(), out.end(), unit) == out.end()) out.push_back(unit);
    }
    *names = std::move(out);
  }
}

Rational six_volume(const Part& p) {
  Rational six = 0;
  for (const TriangleMesh& solid : p.placed_solids) six += six_signed_volume(solid);
  for (const Polygon2& polygon : p.placed_polygons) six += 3 * twice_signed_area(polygon);  // six times the area
  return six;
}

const Part* largest_part(const Assembly& assembly, const std::function<bool(size_t)>& among) {
  const Part* largest = nullptr;
  Rational most = -1;
  for (size_t i = 0; i < assembly.parts.size(); ++i) {
    const Part& p = assembly.parts[i];
    if (!among(i)) continue;
    const Rational six = six_volume(p);
    if (six > most || (six == most && largest && p.name < largest->name)) most = six, largest = &p;
  }
  return largest;
}

void choose_base(const Assembly& assembly, ProblemOptions& options, const Reporter& report) {
  if (!options.fixed.empty() || !options.targets.empty() || !assembly.targets.empty() || assembly.parts.size() < 2) return;
  for (const Part& p : assembly.parts)
    if (p.fixed) return;
  const Part* largest = largest_part(assembly, [](size_t) { return true; });
  const Rational most = six_volume(*largest);
  char volume[48];
  std::snprintf(volume, sizeof volume, "%.6g", to_double(most / 6));
  const std::string why = "'" + largest->name + "', the largest part (" + volume + " " + assembly.units +
                          (assembly.dimension == 3 ? "^3" : "^2") + ")";
  if (options.auto_base) {
    options.fixed.push_back(largest->name);
    report.message("base", why + ", stays in place as the base (`base: none` takes every part off)");
  } else {
    report.message("base", "no part is fixed: every part is taken off; `base: auto` would keep " + why + ", or `fixed: NAME`");
  }
}

}  // namespace apart
