// Issue 36 item 2 on the shipped real products whose continuous cells finish (the others: see
// docs/blocking.md): loaded with the bare STEP defaults (joints, repairs, the derived clearance),
// the continuous table read at every CAD and cube direction gives exactly the mesh engine's
// blocking graphs there (between the two parts of a joint that explains an overlap, the joint's
// rule: blocking/certify.h), and the cells number what they did when measured. The pipeline
// certifies these probes on every run; here the comparison is made independently, part by part.
#include "blocking/certify.h"
#include "blocking/mesh_table.h"
#include "geometry/check_assembly.h"
#include "pipeline/input_defaults.h"
#include "pipeline/pipeline.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace apart {
namespace {

void agrees_at_cad_and_cube_directions(const std::string& file) {
  PipelineOptions o;
  const std::string path = APART_SOURCE_DIR "/datasets/" + file;
  apply_input_defaults(o, bare_step_defaults(path, [](const std::string&) { return false; }, /*planning=*/true));
  o.input.path = path;
  o.table.directions = DirectionSet::continuous;
  const LoadedProblem loaded = load_problem(o);
  ASSERT_TRUE(loaded.assembly && loaded.table && loaded.table->continuous()) << file;
  const Assembly& a = *loaded.assembly;
  const BlockingTable& table = *loaded.table;
  const std::vector<Vec3> directions = probe_directions(a);
  ASSERT_TRUE(table.probes());
  ASSERT_EQ(table.probes()->cell_count(), directions.size()) << file;
  EXPECT_GE(directions.size(), 26u) << file << ": the cube's, and the CAD ones beside them (as1's are all the cube's)";
  std::set<std::pair<size_t, size_t>> joint;  // the pairs a joint's rule decides, not geometry
  CheckOptions check;
  check.contacts = false, check.within_parts = false;
  for (const Overlap& ov : check_assembly(a, check).overlaps)
    if (ov.intended) joint.insert({ov.first, ov.second}), joint.insert({ov.second, ov.first});
  const BlockingTable mesh = build_mesh_table(a, directions);
  size_t compared = 0, differ = 0;
  for (size_t k = 0; k < directions.size(); ++k) {
    ASSERT_EQ(table.probes()->cells()[k].representative, directions[k]) << file;
    for (size_t p = 0; p < a.parts.size(); ++p)
      for (Scope s : {Scope::global, Scope::local}) {
        PartSet cells = table.probes()->blockers(p, k, s), meshes = mesh.blockers(p, k, s);
        for (size_t q = 0; q < a.parts.size(); ++q)
          if (joint.count({p, q})) cells.reset(q), meshes.reset(q);
        ++compared;
        if (cells == meshes) continue;
        if (++differ <= 5)
          ADD_FAILURE() << file << " along " << directions[k] << ": " << a.parts[p].name << (s == Scope::global ? " global" : " local")
                        << ": continuous cells " << to_string(cells, table.part_names()) << ", mesh engine " << to_string(meshes, table.part_names());
      }
  }
  std::cout << "[ agree    ] " << file << ": " << table.cell_count() << " cells, " << directions.size() << " CAD and cube directions, "
            << compared << " graphs compared, " << differ << " differ\n";
  EXPECT_NO_THROW(certify_probes(a, table));
}

TEST(StepContinuousAgrees, As1) { agrees_at_cad_and_cube_directions("realcad/as1-oc-214.stp"); }
TEST(StepContinuousAgrees, MiniSBAdxlMount) { agrees_at_cad_and_cube_directions("realcad/MiniSB_adxl_mount_ldo_15mm_c_c.step"); }
TEST(StepContinuousAgrees, SlantedKey) { agrees_at_cad_and_cube_directions("slanted-key/slanted-key.step"); }

}  // namespace
}  // namespace apart
