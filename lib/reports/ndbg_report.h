// The answer of `apart ndbg`, built by the library (issue 38: the command line computed and
// printed it itself): the direction cells, the distinct directional blocking graphs and the NDBG
// regions, each part's free cells, whether some subassembly translates away, and what the mesh
// engine re-checked. One structure; its JSON (schema apart-ndbg) and its text are two renderings
// of it. The command line prints one of them, Python returns the JSON's value.
#pragma once

#include "blocking/blocking_table.h"
#include "blocking/certify.h"
#include "blocking/ndbg_regions.h"
#include "model/assembly.h"

#include <nlohmann/json_fwd.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace apart {

struct NdbgReport {
  std::string file, engine;
  int dimension = 3;
  bool continuous = true;
  std::vector<std::string> part_names;
  std::vector<DirectionCell> cells;
  std::map<int, size_t> cells_by_dimension;
  size_t distinct_graphs = 0;
  std::vector<NdbgRegion> regions;
  std::vector<size_t> region_graph;                  // per region: its graph in `graphs`
  std::vector<std::vector<PartSet>> graphs;          // the regions' distinct graphs, per moving part its blockers
  struct PartFreedom {
    std::vector<size_t> free;  // cells in which it translates away (certified)
    size_t locally_free = 0;
  };
  std::vector<PartFreedom> parts;
  struct Separation {
    PartSet moving;  // the side without fixed parts
    Vec3 direction;
  };
  std::optional<Separation> separable;
  std::optional<Certificate> certificate;
};

// Every verdict in it certified first (blocking/certify.h); `from_mesh_engine`: the table is the
// mesh engine's own (it cannot check itself). `engine` names the engine that built the table.
NdbgReport ndbg_report(const Assembly& assembly, const BlockingTable& table, bool from_mesh_engine, const std::string& engine);

nlohmann::json to_json(const NdbgReport& report);
std::string to_text(const NdbgReport& report);

}  // namespace apart
