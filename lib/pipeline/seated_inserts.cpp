#include "pipeline/seated_inserts.h"

#include "geometry/joints.h"
#include "pipeline/part_merge.h"

#include <algorithm>
#include <map>

namespace apart {

size_t seat_inserts(Assembly& assembly, const Reporter& report) {
  auto seated = [&](const std::string& insert) {
    return std::any_of(assembly.seated_inserts.begin(), assembly.seated_inserts.end(),
                       [&](const Assembly::SeatedInsert& s) { return s.insert == insert; });
  };
  for (const Annotation& a : assembly.annotations)  // stated: a fit of an insert in a part that is none
    if (a.kind == "fit" && fastener_role(a.first) == FastenerRole::insert && fastener_role(a.second) != FastenerRole::insert &&
        !seated(a.first) && assembly.find(a.first) && assembly.find(a.second))
      assembly.seated_inserts.push_back({a.first, a.second, "stated: fit [" + a.first + ", " + a.second + "]", 0});
  std::map<size_t, std::vector<size_t>> by_host;  // host index -> insert indices, in the order recorded
  std::vector<Assembly::SeatedInsert> kept;
  for (const Assembly::SeatedInsert& s : assembly.seated_inserts) {
    const std::optional<size_t> insert = assembly.find(s.insert), host = assembly.find(s.host);
    if (!insert || !host) continue;  // left out (excluded)
    kept.push_back(s);
    by_host[*host].push_back(*insert);
    report.message("inserts", "'" + s.insert + "' stays in '" + s.host + "' (" + s.evidence +
                                  "): a mechanic leaves an insert in its part; what is screwed into it is screwed into '" + s.host +
                                  "' (`inserts: remove` plans it out)");
  }
  assembly.seated_inserts = std::move(kept);
  std::vector<PartGroup> groups;
  size_t count = 0;
  for (auto& [host, inserts] : by_host) {
    PartGroup group{assembly.parts[host].name, {host}};
    group.members.insert(group.members.end(), inserts.begin(), inserts.end());
    count += inserts.size();
    groups.push_back(std::move(group));
  }
  merge_part_groups(assembly, groups, report);
  return count;
}

}  // namespace apart
