#include "pipeline/assembly_problem.h"

#include "core/error.h"

#include <algorithm>
#include <set>

namespace apart {
namespace {

// The centroid of solids (tetrahedra from the origin, weighted by signed volume: the centroid of
// (0, a, b, c) is (a + b + c) / 4), on integers over one common denominator D: the same rational
// as summing rationals, without a gcd at every addition (the starter motor's 33,000 triangles
// took 0.1 s that way). None where the volume is 0 or there are no solids.
std::optional<Vec3> solid_centroid(const std::vector<TriangleMesh>& solids) {
  mpz_class d = 1;
  for (const TriangleMesh& m : solids)
    for (const Vec3& v : m.vertices)
      for (int k = 0; k < 3; ++k)
        if (!mpz_divisible_p(d.get_mpz_t(), v[k].get_den_mpz_t())) mpz_lcm(d.get_mpz_t(), d.get_mpz_t(), v[k].get_den_mpz_t());
  mpz_class weight = 0;  // 6 volumes x D^3
  std::array<mpz_class, 3> moment{0, 0, 0};  // x D^4
  std::vector<std::array<mpz_class, 3>> p;
  for (const TriangleMesh& m : solids) {
    p.assign(m.vertices.size(), {});
    for (size_t i = 0; i < m.vertices.size(); ++i)
      for (int k = 0; k < 3; ++k) p[i][k] = m.vertices[i][k].get_num() * (d / m.vertices[i][k].get_den());
    mpz_class cx, cy, cz, v;
    for (const auto& t : m.triangles) {
      const auto &a = p[t[0]], &b = p[t[1]], &c = p[t[2]];
      cx = b[1] * c[2] - b[2] * c[1], cy = b[2] * c[0] - b[0] * c[2], cz = b[0] * c[1] - b[1] * c[0];
      v = a[0] * cx + a[1] * cy + a[2] * cz;
      weight += v;
      for (int k = 0; k < 3; ++k) moment[k] += v * (a[k] + b[k] + c[k]);
    }
  }
  if (weight == 0) return std::nullopt;
  const mpz_class below = 4 * weight * d;
  Vec3 centroid;
  for (int k = 0; k < 3; ++k) {
    mpq_class q(moment[k], below);
    q.canonicalize();
    centroid[k] = Rational(q);
  }
  return centroid;
}

}  // namespace

std::array<double, 3> reference_point(const Assembly& assembly, const Part& part, ReferencePoint kind) {
  const Rational scale = metres_per_unit(assembly.units).value_or(Rational(1, 1000));
  Vec3 point{0, 0, 0};
  if (kind == ReferencePoint::origin) {
    point = part.placement.translation;
  } else if (kind == ReferencePoint::bbox_centre) {
    bool first = true;
    Vec3 lo, hi;
    auto grow = [&](const Vec3& p) {
      for (int k = 0; k < 3; ++k) {
        if (first || p[k] < lo[k]) lo[k] = p[k];
        if (first || p[k] > hi[k]) hi[k] = p[k];
      }
      first = false;
    };
    for (const TriangleMesh& m : part.placed_solids)
      for (const Vec3& v : m.vertices) grow(v);
    for (const Polygon2& poly : part.placed_polygons)
      for (const Vec2& v : poly.vertices) grow({v.x, v.y, 0});
    if (!first) point = Rational(1, 2) * (lo + hi);
  } else {
    // Exact centroid: sum of tetrahedra (origin, a, b, c) weighted by signed volume; 2D triangles fan.
    if (const std::optional<Vec3> centroid = solid_centroid(part.placed_solids)) point = *centroid;
    Rational weight = 0;
    Vec3 moment{0, 0, 0};
    if (part.placed_solids.empty()) {
      for (const Polygon2& poly : part.placed_polygons)
        for (size_t i = 0; i < poly.vertices.size(); ++i) {
          const Vec2 &a = poly.vertices[i], &b = poly.vertices[(i + 1) % poly.vertices.size()];
          Rational w = cross(a, b);
          weight += w;
          moment = moment + w * Vec3{a.x + b.x, a.y + b.y, 0};  // triangle (0, a, b): centroid (a + b) / 3
        }
      if (weight != 0) point = Rational(1, 3) / weight * moment;
    }
  }
  return {to_double(point.x * scale), to_double(point.y * scale), to_double(point.z * scale)};
}


Problem make_problem(const Assembly& assembly, std::shared_ptr<const BlockingTable> table, const ProblemOptions& options) {
  std::vector<std::pair<std::string, std::string>> file;
  if (!options.tools_file.empty()) file = read_tools_file(options.tools_file);
  std::optional<std::string> default_tool;
  std::set<std::string> names, products;
  for (const Part& p : assembly.parts) names.insert(p.name), products.insert(product_of_part(p.name));
  for (const std::string& p : assembly.excluded) names.insert(p), products.insert(product_of_part(p));  // left out, not unknown
  for (const auto& [name, tool] : file) {
    if (name == "*") default_tool = tool;
    else if (!names.count(name) && !products.count(name))
      throw_input_error(options.tools_file, 0, "'" + name + "' names no part or product of " + assembly.source);
  }
  std::vector<std::string> tools, own_tools;
  std::vector<std::array<double, 3>> points;
  std::vector<std::string> part_names;
  for (const Part& p : assembly.parts) part_names.push_back(p.name);
  Mask fixed = names_to_mask(part_names, options.fixed, "fixed", assembly.source);
  for (size_t i = 0; i < assembly.parts.size(); ++i) {
    const Part& p = assembly.parts[i];
    // The file's part or product entry overrides the assembly's tool; its default does not.
    std::optional<std::string> tool = tool_from_file(file, p.name, false);
    if (!tool && !p.tool.empty()) tool = p.tool;
    if (!tool) tool = default_tool;
    own_tools.push_back(tool.value_or(""));
    tools.push_back(tool.value_or(options.objective.start_tool));
    points.push_back(reference_point(assembly, p, options.objective.reference));
    if (p.fixed) fixed.insert(i);
  }
  // The options' targets, else the assembly file's (selective disassembly either way).
  Mask targets = names_to_mask(part_names, options.targets.empty() ? assembly.targets : options.targets, "target", assembly.source);
  if (targets.intersects(fixed)) throw_input_error(assembly.source, 0, "a target part is fixed");
  std::vector<std::string> movable_tools;  // a fixed part's tool is never picked up
  for (size_t i = 0; i < own_tools.size(); ++i)
    if (!fixed.has(i)) movable_tools.push_back(own_tools[i]);
  check_start_tool(movable_tools, options.objective, assembly.source);
  Problem problem(std::move(table), options.scope, fixed, targets, options.objective, std::move(tools), std::move(points));
  problem.allow_subassemblies(options.subassemblies);
  problem.set_fasteners(names_to_mask(part_names, options.fasteners, "fastener", assembly.source));
  if (options.connected) {
    std::vector<Mask> near = touching_parts(problem.table());
    for (const auto& [a, b] : assembly.touching_before_clearance) {
      const Mask pa = names_to_mask(part_names, {a}, "touching", assembly.source), pb = names_to_mask(part_names, {b}, "touching", assembly.source);
      near[pa.first()] |= pb, near[pb.first()] |= pa;
    }
    problem.require_connected(std::move(near));
  }
  return problem;
}

}  // namespace apart
