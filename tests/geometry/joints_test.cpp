// Joints inferred from names and overlaps: the roles names give, and the pairing rules on small
// hand-made assemblies whose overlaps are known exactly.
#include "geometry/joints.h"

#include "model/assembly_io.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

TEST(Joints, RolesFromNamesInSeveralLanguagesAndStandards) {
  for (const char* nut : {"nut-3", "Hex Nut M5", "Sechskantmutter", "ISO 4032 M6", "DIN 934 - M8", "écrou H M4", "tuerca", "locknut"})
    EXPECT_EQ(fastener_role(nut), FastenerRole::nut) << nut;
  for (const char* screw : {"bolt-1", "M3x8 BHCS-1", "M2.5x6", "ISO 4762 M3", "DIN 912", "Zylinderschraube", "vis CHC", "tornillo",
                            "M3 hexagon socket screw head-2", "M2x10 self tapping screw for plastic:11-1", "MountingScrew-1",
                            "DIN EN ISO 7049 - ST2.2 x 6.5 - F - Z:1 (2) (1)-1", "ST3.5x13-2", "ISO 7045 - M4 x 10", "DIN 913 M5x8"})
    EXPECT_EQ(fastener_role(screw), FastenerRole::screw) << screw;
  for (const char* ring : {"\302\246\302\26510Circlip-1", "Sicherungsring DIN 471 10x1", "retaining ring", "DIN 472 - 20"})
    EXPECT_EQ(fastener_role(ring), FastenerRole::retainer) << ring;
  // Inserts before screws: their names carry a thread size ("M3x5.7") and may say "screw".
  for (const char* insert : {"M3x5.7 heat set insert", "Heat-Set Insert M4", "Gewindeeinsatz M5", "threaded insert-2", "insert-1",
                             "Helicoil M6", "screw insert M3"})
    EXPECT_EQ(fastener_role(insert), FastenerRole::insert) << insert;
  // Words, not substrings: none of these is a fastener.
  for (const char* other : {"Housing", "Inserter arm", "Nutrition label", "Screwdriver", "Boltzmann plate", "Solenoid-1", "M3 spacer", "DIN rail clip", "CoverCap-1", "BraidedCable-1",
                            "ST2 bracket", "Stx5 plate", "ISO 9001 label",
                            "adxl_screw_spacer:1 (2)-1", "M3 nut trap cover", "bolt holder-2"})
    EXPECT_EQ(fastener_role(other), FastenerRole::none) << other;
}

// bolt through plate, nut on the bolt (overlapping it by 5/8 and the plate by 3/8: the bolt is its
// largest overlap); a screw in a block without a nut; a screw touching nothing; a ring on a shaft.
TEST(Joints, SpringClipsByName) {
  for (const char* clip : {"5_clips-1", "spring clip", "Clip-2", "Federklammer", "agrafe ressort", "molla"})
    EXPECT_TRUE(spring_clip_name(clip)) << clip;
  // A retaining ring is a retainer; words that only contain "clip" are no clip.
  for (const char* other : {"e-clip", "circlip", "clipboard holder", "eclipse", "Heater Block", "5_nozzle-1"})
    EXPECT_FALSE(spring_clip_name(other)) << other;
}

TEST(Joints, BoardsByName) {
  for (const char* board : {"PCB-1", "Main PCB", "MainBoard", "adxl board", "Platine v2", "PCBA"}) EXPECT_TRUE(board_name(board)) << board;
  for (const char* other : {"keyboard", "PCB_Spacer-1", "SKR board mount", "skateboard deck", "plate"})
    EXPECT_FALSE(board_name(other)) << other;
}

TEST(Joints, NutOnItsLargestOverlapScrewIntoItsPartUnpairedReported) {
  Assembly a = load_assembly(test::write_file("joints.yaml", R"(units: mm
parts:
  - {name: plate, box: [[0, 0, 0], [10, 10, 1]]}
  - {name: bolt, box: [[4, 4, -1], [5, 5, 4]]}
  - {name: nut, box: [["4.5", 4, "0.75"], [6, 5, 2]]}
  - {name: block, box: [[20, 0, 0], [30, 10, 10]]}
  - {name: screw M3x8, box: [[24, 4, 8], [25, 5, 12]]}
  - {name: lonely screw, box: [[50, 0, 0], [51, 1, 5]]}
  - {name: shaft, box: [[60, 0, 0], [62, 2, 20]]}
  - {name: circlip, box: [[62, 0, 5], [63, 2, 6]]}
)"));
  AssemblyCheck check = check_assembly(a);
  ASSERT_GE(check.overlaps.size(), 4u);
  JointInference j = infer_joints(a, check);
  ASSERT_EQ(j.joints.size(), 3u);
  EXPECT_EQ(a.parts[j.joints[0].fastener].name, "nut");
  EXPECT_EQ(a.parts[j.joints[0].held].name, "bolt");  // 1/2 x 1 x 5/4 with the bolt, 3/2 x 1 x 1/4 with the plate
  EXPECT_EQ(a.parts[j.joints[1].fastener].name, "screw M3x8");
  EXPECT_EQ(a.parts[j.joints[1].held].name, "block");
  EXPECT_NE(j.joints[0].evidence.find("overlaps 'bolt' by 0.625 mm^3"), std::string::npos) << j.joints[0].evidence;
  // The circlip overlaps nothing: its largest contact (a face on the shaft's side) pairs it.
  EXPECT_EQ(a.parts[j.joints[2].fastener].name, "circlip");
  EXPECT_EQ(a.parts[j.joints[2].held].name, "shaft");
  EXPECT_NE(j.joints[2].evidence.find("touches 'shaft' (face contact)"), std::string::npos) << j.joints[2].evidence;
  ASSERT_EQ(j.unpaired.size(), 1u);  // the bolt has its nut; the lonely screw has nobody
  EXPECT_EQ(j.unpaired[0].rfind("lonely screw: ", 0), 0u) << j.unpaired[0];
}

}  // namespace
}  // namespace apart
