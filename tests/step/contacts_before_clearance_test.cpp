// Contacts before the clearance (pipeline/contacts_before_clearance.h) on shipped STEP files (the
// suite named Step* as the other STEP tests, which the sanitized run leaves out: OpenCASCADE leaks):
// the exact distance-0 pairs and the joints' pairs are the pairs the mesh table's local blockers
// in the cube's directions give (the rule they replaced), file by file.
#include "blocking/mesh_table.h"
#include "pipeline/contacts_before_clearance.h"
#include "pipeline/input_defaults.h"
#include "pipeline/pipeline.h"
#include "planning/problem.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace apart {
namespace {

void same_contacts_as_the_table(const std::string& file, size_t at_least) {
  PipelineOptions o;
  const std::string path = APART_SOURCE_DIR "/datasets/" + file;
  apply_input_defaults(o, bare_step_defaults(path, [](const std::string&) { return false; }, /*planning=*/true));
  o.input.path = path;
  o.input.clearance.reset(), o.input.clearance_from_chord_error = false;  // as the assembly is before it
  o.input.contact_gap.reset(), o.input.contact_gap_from_chord_error = false;
  o.input.overlaps_as_units = o.input.overlaps_pass = o.input.inserts_stay = false;  // stages after the contacts
  const Assembly a = load_input(o.input);
  const std::vector<std::pair<std::string, std::string>> exact = touching_pairs(a);
  std::vector<std::pair<std::string, std::string>> table;
  const std::vector<Mask> near = touching_parts(build_mesh_table(a, cube_directions(3)));
  for (size_t p = 0; p < near.size(); ++p)
    for (size_t q : parts_of(near[p]))
      if (p < q) table.emplace_back(a.parts[p].name, a.parts[q].name);
  std::sort(table.begin(), table.end());
  std::vector<std::pair<std::string, std::string>> sorted = exact;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, table) << file;
  EXPECT_GE(exact.size(), at_least) << file;
}

TEST(StepContactsBeforeClearance, As1) { same_contacts_as_the_table("realcad/as1-oc-214.stp", 30); }
TEST(StepContactsBeforeClearance, MiniSBAdxlMount) { same_contacts_as_the_table("realcad/MiniSB_adxl_mount_ldo_15mm_c_c.step", 10); }
// Four of its screws' joints join parts the solids leave apart (a clearance fit under the head).
TEST(StepContactsBeforeClearance, StarterMotor) { same_contacts_as_the_table("costa2018-starter-motor/StarterMotor.step", 15); }

}  // namespace
}  // namespace apart
