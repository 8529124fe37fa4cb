#include "pipeline/contacts_before_clearance.h"

#include "blocking/mesh_table.h"
#include "geometry/proximity.h"
#include "planning/problem.h"

#include <algorithm>
#include <set>

namespace apart {

std::vector<std::pair<std::string, std::string>> touching_pairs(const Assembly& assembly) {
  std::set<std::pair<size_t, size_t>> pairs;
  if (assembly.dimension == 3) {
    for (const auto& pair : parts_within(assembly, Rational(0))) pairs.insert(pair);
    for (const Annotation& a : assembly.annotations) {
      auto first = assembly.find(a.first), second = assembly.find(a.second);
      if (!explains_overlap(a) || !first || !second || *first == *second) continue;
      const std::pair<size_t, size_t> pair = std::minmax(*first, *second);
      if (a.kind == "pass") pairs.erase(pair);
      else pairs.insert(pair);
    }
  } else {
    const std::vector<Mask> near = touching_parts(build_mesh_table(assembly, cube_directions(assembly.dimension)));
    for (size_t p = 0; p < near.size(); ++p)
      for (size_t q : parts_of(near[p]))
        if (p < q) pairs.emplace(p, q);
  }
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [p, q] : pairs) out.emplace_back(assembly.parts[p].name, assembly.parts[q].name);
  return out;
}

}  // namespace apart
