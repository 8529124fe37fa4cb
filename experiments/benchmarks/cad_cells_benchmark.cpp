// Continuous direction cells on real CAD (issue 36): the cone engine with boundary patches
// (convolution patches joined per part pair, geometry/cone_union.h) against the mesh engine on
// the CAD and cube directions, in one run, on the same loaded assembly (the bare-STEP defaults:
// joints, repairs, the derived clearance, units). Counters: cells, parts, patch cones, the union
// triangles the fill reads, and the stages' seconds (patch, masking and union summed over threads).
//
//   build/experiments/benchmarks/cad_cells_benchmark [--benchmark_filter=As1]
#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"
#include "geometry/check_assembly.h"
#include "pipeline/input_defaults.h"
#include "pipeline/pipeline.h"

#include <benchmark/benchmark.h>

#include <string>

namespace apart {
namespace {

Assembly loaded_assembly(const std::string& file) {
  PipelineOptions o;
  if (file == "cylinders") {
    o.input.generator.family = "cylinders";  // eight tessellated cylinders in a row, apart
    o.input.path = "generated cylinders";
    o.table.directions = DirectionSet::axes;
  } else {
    apply_input_defaults(o, bare_step_defaults(file, [](const std::string&) { return false; }, /*planning=*/true));
    o.input.path = APART_SOURCE_DIR "/datasets/" + file;
  }
  return *load_problem(o).assembly;
}

ConeTableOptions patch_options(const Assembly& a) {
  ConeTableOptions options;
  options.boundary_patches = true;
  CheckOptions check;
  check.contacts = false, check.within_parts = false;
  for (const Overlap& o : check_assembly(a, check).overlaps)
    if (o.intended) options.intended_overlaps.emplace_back(o.first, o.second);
  return options;
}

void continuous_cells(benchmark::State& state, const std::string& file) {
  const Assembly a = loaded_assembly(file);
  const ConeTableOptions options = patch_options(a);
  for (auto _ : state) {
    ConeTableStats st;
    const BlockingTable t = build_cone_table(a, {}, &st, options);
    state.counters["parts"] = static_cast<double>(a.parts.size());
    state.counters["cells"] = static_cast<double>(t.cell_count());
    state.counters["patches"] = static_cast<double>(st.patches);
    state.counters["triangles"] = static_cast<double>(st.union_triangles);
    state.counters["patch_s"] = st.patch_seconds, state.counters["mask_s"] = st.masking_seconds;
    state.counters["union_s"] = st.union_seconds, state.counters["fill_s"] = st.table_seconds;
  }
}

void cad_directions(benchmark::State& state, const std::string& file) {
  const Assembly a = loaded_assembly(file);
  TableOptions o;
  o.directions = DirectionSet::cad_and_cube;
  const std::vector<Vec3> directions = table_directions(a, o, file);
  for (auto _ : state) {
    const BlockingTable t = build_mesh_table(a, directions);
    state.counters["parts"] = static_cast<double>(a.parts.size());
    state.counters["cells"] = static_cast<double>(t.cell_count());
  }
}

#define CAD_CELLS(name, file)                                                                                      \
  BENCHMARK_CAPTURE(continuous_cells, name, std::string(file))->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime(); \
  BENCHMARK_CAPTURE(cad_directions, name, std::string(file))->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()
CAD_CELLS(EightCylinders, "cylinders");
CAD_CELLS(As1, "realcad/as1-oc-214.stp");
CAD_CELLS(DinMount, "realcad/SKR_E3_V3_Din_Mount.step");
CAD_CELLS(MiniSBAdxlMount, "realcad/MiniSB_adxl_mount_ldo_15mm_c_c.step");
CAD_CELLS(SlantedKey, "slanted-key/slanted-key.step");

}  // namespace
}  // namespace apart

BENCHMARK_MAIN();
