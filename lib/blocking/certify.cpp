#include "blocking/certify.h"

#include "blocking/mesh_table.h"
#include "blocking/separation.h"

#include <algorithm>
#include <chrono>

namespace apart {
namespace {

std::string cell_words(const BlockingTable& table, size_t cell, int dimension) {
  const DirectionCell& c = table.cells()[cell];
  const char* kind = !table.continuous() ? "direction" : dimension == 2 ? (c.dimension == 0 ? "point" : "arc")
                                                      : c.dimension == 0 ? "vertex" : c.dimension == 1 ? "edge" : "face";
  return std::to_string(cell) + " (" + kind + " " + direction_text(c.representative, dimension) + ")";
}

// Per part, the parts a joint that explains an overlap ties it to (a thread, a fit, a clip, a
// pass). Their blocking is the joint's rule over interpenetrating material, which the engines
// read differently (the cone engine: blocked everywhere, then the joint; the mesh engine: its
// entry and exit faces through the overlap), so it is no geometric claim to certify.
std::vector<std::vector<size_t>> joint_partners(const Assembly& assembly, size_t parts) {
  std::vector<std::vector<size_t>> out(parts);
  for (const Annotation& a : assembly.annotations) {
    if (!explains_overlap(a)) continue;
    const auto first = assembly.find(a.first), second = assembly.find(a.second);
    if (!first || !second || *first >= parts || *second >= parts) continue;
    out[*first].push_back(*second), out[*second].push_back(*first);
  }
  return out;
}

// The first part and scope where `table` at `cell` and `mesh` at `mesh_cell` differ, as words.
std::string difference(const BlockingTable& table, size_t cell, const BlockingTable& mesh, size_t mesh_cell,
                       const std::vector<std::vector<size_t>>& partners) {
  for (size_t p = 0; p < table.part_count(); ++p)
    for (Scope s : {Scope::global, Scope::local}) {
      PartSet a = table.blockers(p, cell, s), b = mesh.blockers(p, mesh_cell, s);
      for (size_t q : partners[p]) a.reset(q), b.reset(q);
      if (a != b)
        return "'" + table.part_names()[p] + "' is blocked " + (s == Scope::global ? "globally" : "locally") + " by " +
               to_string(a, table.part_names()) + " in the table, by " + to_string(b, table.part_names()) + " by the mesh engine";
    }
  return {};
}

Certificate compare(const Assembly& assembly, const BlockingTable& table, const std::vector<size_t>& cells, const std::string& what,
                    const std::string& claim) {
  Certificate out;
  if (cells.empty()) return out;
  const auto start = std::chrono::steady_clock::now();
  std::vector<Vec3> directions;
  for (size_t c : cells) directions.push_back(table.cells()[c].representative);
  const BlockingTable mesh = build_mesh_table(assembly, directions);
  const std::vector<std::vector<size_t>> partners = joint_partners(assembly, table.part_count());
  for (size_t k = 0; k < cells.size(); ++k) {
    const std::string differs = difference(table, cells[k], mesh, k, partners);
    if (!differs.empty())
      throw CertificationError("certificate failed for " + claim + ": at " + what + " " + cell_words(table, cells[k], assembly.dimension) +
                               " of " + assembly.source + ", " + differs + ". This is a bug in apart (the two engines share no code); "
                               "no verdict is given. Please report it with the input file.");
  }
  out.cells = cells.size();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace

bool certifiable(const Assembly& assembly, const BlockingTable& table) {
  if (assembly.parts.size() != table.part_count() || assembly.parts.empty()) return false;
  for (size_t p = 0; p < assembly.parts.size(); ++p) {
    const Part& part = assembly.parts[p];
    if (part.name != table.part_names()[p]) return false;
    if (assembly.dimension == 3 ? part.placed_solids.empty() : part.placed_polygons.empty()) return false;
  }
  return true;
}

std::vector<Vec3> probe_directions(const Assembly& assembly) {
  std::vector<Vec3> out;
  auto add = [&](const Vec3& d) {
    if (is_zero(d)) return;
    const Vec3 p = primitive(d);
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  };
  for (const Vec3& d : cube_directions(assembly.dimension)) add(d);
  for (const Vec3& d : assembly.candidate_directions) add(d);
  return out;
}

Certificate certify_cells(const Assembly& assembly, const BlockingTable& table, std::vector<size_t> cells, const std::string& claim) {
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return compare(assembly, table, cells, "cell", claim);
}

Certificate certify_probes(const Assembly& assembly, const BlockingTable& table) {
  if (!table.probes()) return {};
  const BlockingTable& probes = *table.probes();
  std::vector<size_t> all(probes.cell_count());
  for (size_t k = 0; k < all.size(); ++k) all[k] = k;
  Certificate c = compare(assembly, probes, all, "probe", "the continuous cells' blocking at the cube and CAD directions");
  c.probes = c.cells, c.cells = 0;
  return c;
}

void certify_none_separable(const BlockingTable& table, const PartSet& remaining, Scope scope, const std::string& claim) {
  if (!table.probes()) return;
  const BlockingTable& probes = *table.probes();
  for (size_t k = 0; k < probes.cell_count(); ++k)
    if (auto set = separating_subassembly(probes, k, remaining, scope))
      throw CertificationError("certificate failed for " + claim + ": along the probe direction " +
                               direction_text(probes.cells()[k].representative) + " " + to_string(*set, probes.part_names()) +
                               " can move " + (scope == Scope::global ? "away" : "infinitesimally") +
                               " (the mesh engine agrees there), so a cell of the table is wrong. This is a bug in apart; no verdict is given.");
}

SeparationVerdicts certified_verdicts(const Assembly& assembly, const BlockingTable& table, bool from_mesh_engine) {
  SeparationVerdicts out;
  const PartSet everything = all_parts(table.part_count());
  for (size_t c = 0; c < table.cell_count() && !out.separation; ++c)
    if (auto s = separating_subassembly(table, c, everything)) out.separation = {c, *s};
  for (size_t p = 0; p < table.part_count(); ++p) out.free_cells.push_back(table.removable(p, everything));
  if (from_mesh_engine || !certifiable(assembly, table)) return out;
  std::vector<size_t> claimed;
  if (out.separation) claimed.push_back(out.separation->first);
  for (const std::vector<size_t>& cells : out.free_cells) claimed.insert(claimed.end(), cells.begin(), cells.end());
  out.certificate = certify_cells(assembly, table, claimed, out.separation ? "a separation and the free directions" : "the free directions");
  if (!out.separation) {
    certify_none_separable(table, everything, Scope::global, "'no subassembly can be translated away'");
    if (table.probes()) out.certificate->probes = table.probes()->cell_count();
  }
  return out;
}

}  // namespace apart
