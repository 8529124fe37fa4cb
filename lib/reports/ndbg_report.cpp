#include "reports/ndbg_report.h"

#include "planning/json_values.h"

#include <nlohmann/json.hpp>

#include <set>
#include <sstream>

namespace apart {
namespace {

const char* cell_kind(int dimension, int assembly_dimension, bool continuous = true) {
  if (!continuous) return "direction";
  if (assembly_dimension == 2) return dimension == 0 ? "point" : "arc";
  return dimension == 0 ? "vertex" : dimension == 1 ? "edge" : "face";
}

std::vector<PartSet> graph_at(const BlockingTable& table, size_t cell) {
  std::vector<PartSet> g;
  for (size_t p = 0; p < table.part_count(); ++p) g.push_back(table.blockers(p, cell, Scope::global));
  return g;
}

}  // namespace

NdbgReport ndbg_report(const Assembly& assembly, const BlockingTable& table, bool from_mesh_engine, const std::string& engine) {
  NdbgReport r;
  r.file = assembly.source, r.engine = engine, r.dimension = assembly.dimension, r.continuous = table.continuous();
  r.part_names = table.part_names(), r.cells = table.cells();
  for (const DirectionCell& c : table.cells()) r.cells_by_dimension[c.dimension]++;
  std::set<std::vector<PartSet>> graphs;
  for (size_t c = 0; c < table.cell_count(); ++c) graphs.insert(graph_at(table, c));
  r.distinct_graphs = graphs.size();
  // Regions: connected cells with one blocking graph, what the cells' cutting does not change;
  // each distinct graph once (a cube grid's regions have thousands of arcs each).
  r.regions = ndbg_regions(table);
  std::map<std::vector<PartSet>, size_t> graph_index;
  for (const NdbgRegion& region : r.regions) {
    auto [it, added] = graph_index.emplace(graph_at(table, region.representative), r.graphs.size());
    if (added) r.graphs.push_back(it->first);
    r.region_graph.push_back(it->second);
  }
  // Every verdict is certified first: the separation's cell and every free cell listed by the
  // mesh engine at their directions; "no subassembly moves" at the probes.
  const SeparationVerdicts verdicts = certified_verdicts(assembly, table, from_mesh_engine);
  const PartSet everything = all_parts(table.part_count());
  for (size_t p = 0; p < table.part_count(); ++p)
    r.parts.push_back({verdicts.free_cells[p], table.removable(p, everything, Scope::local).size()});
  if (verdicts.separation) {
    // Moving a set along d is moving the rest along -d: name the side without fixed parts.
    PartSet fixed(table.part_count());
    for (size_t p = 0; p < assembly.parts.size(); ++p)
      if (assembly.parts[p].fixed) fixed.set(p);
    PartSet set = verdicts.separation->second;
    Vec3 d = table.cells()[verdicts.separation->first].representative;
    if (set.intersects(fixed) && !(everything - set).intersects(fixed)) set = everything - set, d = Rational(-1) * d;
    r.separable = NdbgReport::Separation{set, d};
  }
  r.certificate = verdicts.certificate;
  return r;
}

nlohmann::json to_json(const NdbgReport& r) {
  nlohmann::json out;
  out["schema"] = kNdbgSchema;
  out["file"] = r.file;
  out["engine"] = r.engine;
  out["continuous"] = r.continuous;
  for (auto [d, n] : r.cells_by_dimension) out["cells"][cell_kind(d, r.dimension)] = n;
  out["distinct_blocking_graphs"] = r.distinct_graphs;
  if (!r.regions.empty()) {
    nlohmann::json list = nlohmann::json::array(), graph_list = nlohmann::json::array();
    std::map<int, size_t> by_dimension;
    for (size_t k = 0; k < r.regions.size(); ++k) {
      const NdbgRegion& region = r.regions[k];
      by_dimension[region.dimension]++;
      nlohmann::json item{{"dimension", region.dimension}, {"cells", region.cells.size()}};
      put_vector(item, "direction", r.cells[region.representative].representative, r.dimension);
      item["graph"] = r.region_graph[k];
      list.push_back(std::move(item));
    }
    for (const std::vector<PartSet>& g : r.graphs) {
      nlohmann::json blockers = nlohmann::json::array();
      for (const PartSet& b : g) {
        nlohmann::json of = nlohmann::json::array();
        for (size_t q = b.find_first(); q != PartSet::npos; q = b.find_next(q)) of.push_back(q);
        blockers.push_back(std::move(of));
      }
      graph_list.push_back(std::move(blockers));
    }
    out["regions"]["count"] = r.regions.size();
    for (auto [d, n] : by_dimension) out["regions"][cell_kind(d, r.dimension)] = n;
    out["regions"]["list"] = std::move(list);
    out["regions"]["graphs"] = std::move(graph_list);
  }
  for (size_t p = 0; p < r.parts.size(); ++p) {
    nlohmann::json part{{"name", r.part_names[p]}, {"free_cells", r.parts[p].free.size()}, {"locally_free_cells", r.parts[p].locally_free}};
    part["free"] = nlohmann::json::array();
    for (size_t c : r.parts[p].free) {
      nlohmann::json cell{{"index", c}, {"cell", cell_kind(r.cells[c].dimension, r.dimension, r.continuous)}};
      put_vector(cell, "direction", r.cells[c].representative, r.dimension);
      part["free"].push_back(cell);
    }
    out["parts"].push_back(part);
  }
  if (r.separable) {
    nlohmann::json moving = nlohmann::json::array();
    for (size_t p = r.separable->moving.find_first(); p != PartSet::npos; p = r.separable->moving.find_next(p)) moving.push_back(r.part_names[p]);
    out["separable"] = {{"moving", moving}};
    put_vector(out["separable"], "direction", r.separable->direction, r.dimension);
  } else {
    out["separable"] = nullptr;
  }
  if (r.certificate) out["certificate"] = {{"engine", "meshes"}, {"cells", r.certificate->cells}, {"probes", r.certificate->probes}};
  return out;
}

std::string to_text(const NdbgReport& r) {
  std::ostringstream out;
  out << "assembly " << r.file << ": " << r.part_names.size() << " parts, engine " << r.engine << ", ";
  if (r.continuous) {
    out << "cells:";
    for (auto [d, n] : r.cells_by_dimension) {
      std::string kind = cell_kind(d, r.dimension);
      out << " " << n << " " << (n == 1 ? kind : kind == "vertex" ? "vertices" : kind + "s");
    }
  } else {
    out << r.cells.size() << " directions";
  }
  out << "; " << r.distinct_graphs << " distinct directional blocking graphs";
  if (!r.regions.empty()) {
    std::map<int, size_t> by_dimension;
    for (const NdbgRegion& region : r.regions) by_dimension[region.dimension]++;
    out << "; " << r.regions.size() << " NDBG regions (";
    const char* sep = "";
    for (auto it = by_dimension.rbegin(); it != by_dimension.rend(); ++it, sep = ", ") out << sep << it->second << " of dimension " << it->first;
    out << ")";
  }
  out << "\n\n";
  for (size_t p = 0; p < r.parts.size(); ++p) {
    const auto& free = r.parts[p].free;
    out << r.part_names[p] << ": ";
    if (free.empty()) out << (r.continuous ? std::string("blocked in every direction") : "blocked in all " + std::to_string(r.cells.size()) + " directions");
    else out << "free in " << free.size() << " of " << r.cells.size() << (r.continuous ? " cells" : " directions");
    out << " (locally free in " << r.parts[p].locally_free << ")\n";
    for (size_t c : free) {
      const DirectionCell& cell = r.cells[c];
      out << "  " << cell_kind(cell.dimension, r.dimension, r.continuous) << " " << direction_text(cell.representative, r.dimension)
          << (cell.dimension == 2 ? "  (a representative inside the face)" : "") << "\n";
    }
  }
  if (r.separable) {
    out << "\nseparable: " << to_string(r.separable->moving, r.part_names) << " can translate away along "
        << direction_text(r.separable->direction, r.dimension) << "\n";
  } else {
    out << "\nnot separable: no subassembly can be translated away in any of " << r.cells.size()
        << (r.continuous ? " cells (interlocked)" : " directions (a finite set: continuous cells try every direction)") << "\n";
  }
  if (r.certificate) {
    out << "certified: the mesh engine gives the same blocking graphs at the " << r.certificate->cells << " cell"
        << (r.certificate->cells == 1 ? "" : "s") << " these answers rest on";
    if (r.certificate->probes) out << " and at " << r.certificate->probes << " cube and CAD directions, where no subassembly moves either";
    out << "\n";
  }
  return out.str();
}

}  // namespace apart
