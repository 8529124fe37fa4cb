#include "model/assembly.h"

#include "core/error.h"

#include <algorithm>

namespace apart {

size_t Part::triangle_count() const {
  size_t n = 0;
  for (const auto& s : solids) n += s.triangles.size();
  return n;
}

std::optional<size_t> Assembly::find(const std::string& part_name) const {
  for (size_t i = 0; i < parts.size(); ++i)
    if (parts[i].name == part_name) return i;
  return std::nullopt;
}

const Assembly::OverlapUnit* Assembly::unit_named(const std::string& part_name) const {
  for (const OverlapUnit& u : overlap_units)
    if (u.name == part_name) return &u;
  return nullptr;
}

void exclude_parts(Assembly& assembly, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    auto index = assembly.find(name);
    if (!index) throw_input_error(assembly.source, 0, "cannot exclude unknown part '" + name + "'");
    assembly.parts.erase(assembly.parts.begin() + static_cast<long>(*index));
    assembly.excluded.push_back(name);
    std::erase_if(assembly.annotations, [&](const Annotation& a) { return a.first == name || a.second == name; });
    std::erase_if(assembly.dropped_joints, [&](const Assembly::DroppedJoint& d) { return d.first == name || d.second == name; });
    if (std::find(assembly.targets.begin(), assembly.targets.end(), name) != assembly.targets.end())
      throw_input_error(assembly.source, 0, "cannot exclude '" + name + "': it is a target of the assembly file");
  }
  // Nothing left is no assembly: an empty plan would read as "proven optimal" (issue 34).
  if (!names.empty() && assembly.parts.empty())
    throw_input_error(assembly.source, 0, "`exclude` leaves no part (every part of the assembly is excluded)");
}

void place_geometry(Assembly& assembly) {
  for (Part& part : assembly.parts) {
    part.placed_solids = part.solids;
    if (part.placement != Placement{})  // most parts of a mesh file sit where they are
      for (TriangleMesh& mesh : part.placed_solids)
        for (Vec3& p : mesh.vertices) p = part.placement.apply(p);
    part.placed_polygons = part.polygons;
    for (Polygon2& polygon : part.placed_polygons)
      for (Vec2& p : polygon.vertices) {
        Vec3 q = part.placement.apply({p.x, p.y, 0});
        p = {q.x, q.y};
      }
  }
}

std::optional<Rational> metres_per_unit(const std::string& unit) {
  if (unit == "m") return Rational(1);
  if (unit == "mm") return Rational(1, 1000);
  if (unit == "cm") return Rational(1, 100);
  if (unit == "um") return Rational(1, 1000000);
  if (unit == "in") return Rational(127, 5000);
  if (unit == "ft") return Rational(381, 1250);
  return std::nullopt;
}

std::optional<Box3> placed_box(const Part& part) {
  std::optional<Box3> box;
  for (const TriangleMesh& mesh : part.placed_solids)
    if (!mesh.vertices.empty()) box = box ? union_box(*box, bounding_box(mesh)) : bounding_box(mesh);
  return box;
}

}  // namespace apart
