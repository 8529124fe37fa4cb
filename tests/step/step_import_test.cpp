// The Costa 2018 starter motor through OpenCASCADE: instances, names, defects, clearance.
#include "step/step_import.h"

#include "blocking/mesh_table.h"
#include "geometry/check_assembly.h"
#include "geometry/clearance.h"
#include "geometry/coaxial_fits.h"
#include "geometry/joints.h"
#include "geometry/repair.h"
#include "model/assembly_io.h"
#include "pipeline/pipeline.h"
#include "model/integer_coordinates.h"
#include "support/test_support.h"
#include "written_step.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <tuple>

namespace apart {
namespace {

const std::string kStep = test::dataset("costa2018-starter-motor/StarterMotor.step");

class StarterMotor : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { motor_ = new Assembly(import_step(kStep, StepImportOptions{})); }
  static void TearDownTestSuite() { delete motor_; }
  static Assembly repaired() {
    Assembly a = *motor_;
    repair_assembly(a, parse_repairs({"all"}));
    return a;
  }
  static Assembly* motor_;
};
Assembly* StarterMotor::motor_ = nullptr;

TEST_F(StarterMotor, HasSixteenNamedInstances) {
  ASSERT_EQ(motor_->parts.size(), 16u);
  std::map<std::string, int> products;
  for (const Part& p : motor_->parts) products[p.name.substr(0, p.name.rfind('-'))]++;
  std::map<std::string, int> expected = {{"Bolt", 2},     {"Screw", 2},    {"MountingScrew", 3},   {"CoverCap", 1},
                                         {"Housing", 1},  {"Solenoid", 1}, {"CommutatorEndCover", 1}, {"BraidedCable", 1},
                                         {"DriveGearCasing", 1}, {"Shaft", 1}, {"Pinon", 1},     {"RubberStopper", 1}};
  EXPECT_EQ(products, expected);
  EXPECT_TRUE(motor_->find("MountingScrew-3").has_value());
  std::map<std::string, size_t> solids;
  for (const Part& p : motor_->parts) solids[p.name] = p.solids.size();
  EXPECT_EQ(solids["Shaft-1"], 4u);
  EXPECT_EQ(solids["Pinon-1"], 4u);
  EXPECT_EQ(solids["Solenoid-1"], 8u);
  EXPECT_EQ(solids["BraidedCable-1"], 3u);
  EXPECT_EQ(motor_->units, "mm");
}

TEST_F(StarterMotor, TessellationPointsLieOnAPicometreGrid) {
  // Every point on the 10^-9 mm grid: each solid has integer coordinates below 2^53 over a
  // denominator dividing 10^9, what lets the exact predicates run on doubles.
  for (const Part& p : motor_->parts)
    for (const TriangleMesh& mesh : p.solids) {
      std::optional<IntegerCoordinates> integers = integer_coordinates(mesh.vertices, 53);
      ASSERT_TRUE(integers.has_value()) << p.name;
      EXPECT_EQ(mpz_class(1000000000) % integers->denominator, 0) << p.name;
    }
}

TEST_F(StarterMotor, CadDefectsAreFoundAndNamed) {
  AssemblyCheck check = check_assembly(*motor_, CheckOptions{.contacts = false});
  auto has = [&](const std::string& part, Defect defect) {
    return std::any_of(check.findings.begin(), check.findings.end(),
                       [&](const Finding& f) { return f.part == part && f.defect == defect; });
  };
  EXPECT_TRUE(has("Pinon-1", Defect::open_boundary));
  EXPECT_TRUE(has("DriveGearCasing-1", Defect::degenerate_face));
  EXPECT_TRUE(has("Screw-1", Defect::nonmanifold_edge));
}

TEST_F(StarterMotor, RepairedItReportsTheShaftPinonOverlap) {
  Assembly a = repaired();
  AssemblyCheck check = check_assembly(a, CheckOptions{.contacts = false});
  auto overlap = std::find_if(check.overlaps.begin(), check.overlaps.end(), [&](const Overlap& o) {
    return a.parts[o.first].name == "Shaft-1" && a.parts[o.second].name == "Pinon-1";
  });
  ASSERT_NE(overlap, check.overlaps.end());
  EXPECT_GT(overlap->measure, 100) << "about 110-120 mm^3 of modelled interference";
  EXPECT_LT(overlap->measure, 140);
  // The only defect of a single solid left after repair is the casing's self-intersection.
  for (const Finding& f : check.findings)
    if (f.defect != Defect::overlap) {
      EXPECT_EQ(f.part, "DriveGearCasing-1");
      EXPECT_EQ(f.defect, Defect::self_intersection);
    }
}

TEST_F(StarterMotor, LoadsWithoutOverlapsAtTheStatedClearance) {
  Assembly a = repaired();
  exclude_parts(a, {"Shaft-1", "Pinon-1"});  // modelled interference, not tessellation
  apply_clearance(a, Rational(1, 5));
  AssemblyCheck check = check_assembly(a, CheckOptions{.contacts = false});
  EXPECT_TRUE(check.overlaps.empty());
  ASSERT_EQ(check.findings.size(), 1u);
  EXPECT_EQ(check.findings[0].part, "DriveGearCasing-1");
  EXPECT_EQ(check.findings[0].defect, Defect::self_intersection);
}

TEST_F(StarterMotor, SavedAssemblyReloadsExactly) {
  std::string path = test::scratch_dir() + "/motor.yaml";
  save_assembly(*motor_, path);
  Assembly back = load_assembly(path);
  ASSERT_EQ(back.parts.size(), motor_->parts.size());
  for (size_t i = 0; i < back.parts.size(); ++i) EXPECT_EQ(back.parts[i].placed_solids, motor_->parts[i].placed_solids);
}

// Costa 2018, section V: seven parts can be removed at the first level (two cap screws, three
// solenoid screws, two long bolts). The mesh engine on the six axis directions, after the repairs
// and a 0.2 mm clearance (tessellated mating faces overlap by up to 0.3 mm^3 at the solenoid
// screws), finds the same seven.
TEST_F(StarterMotor, SevenPartsAreFreeAtTheFirstLevel) {
  Assembly a = repaired();
  apply_clearance(a, Rational(1, 5));
  BlockingTable table = build_mesh_table(a, axis_directions(3));
  std::set<std::string> free;
  for (size_t p = 0; p < table.part_count(); ++p)
    if (!table.removable(p, all_parts(table.part_count())).empty()) free.insert(table.part_names()[p]);
  std::set<std::string> expected = {"Bolt-1", "Bolt-2", "Screw-1", "Screw-2", "MountingScrew-1", "MountingScrew-2",
                                    "MountingScrew-3"};
  EXPECT_EQ(free, expected);
}

TEST_F(StarterMotor, CandidateDirectionsIncludeTheAxesAndAreExactDirections) {
  EXPECT_GE(motor_->candidate_directions.size(), 6u);
  for (const Vec3& axis : axis_directions(3))
    EXPECT_NE(std::find(motor_->candidate_directions.begin(), motor_->candidate_directions.end(), axis),
              motor_->candidate_directions.end())
        << axis;
  for (const Vec3& d : motor_->candidate_directions) EXPECT_EQ(primitive(d), d);
}

// KiCad names every leaf product SOLID or COMPOUND; the footprint is the enclosing assembly's
// name. Parts take the nearest meaningful name, numbered per name (26 leaves, 11 footprints).
TEST(StepImport, GenericLeafNamesTakeTheEnclosingAssemblysName) {
  Assembly a = import_step(test::dataset("realcad/Hall_Effect_XY_Endstop.step"), StepImportOptions{});
  std::map<std::string, int> by_stem;
  for (const Part& p : a.parts) {
    EXPECT_NE(p.name.rfind("SOLID", 0), 0u) << p.name;
    by_stem[p.name.substr(0, p.name.rfind('-'))]++;
  }
  EXPECT_EQ(a.parts.size(), 26u);
  EXPECT_EQ(by_stem["R_0805_2012Metric"], 7);
  EXPECT_EQ(by_stem["SOT-23"], 2);
  EXPECT_EQ(by_stem["PinHeader_1x04_P2.54mm_Vertical"], 1);
}

// as1's product tree: the rod with its two nuts, and six bolts with a nut each, under two
// L-brackets. Kept together, a subassembly is one part of all its leaves' solids, named as the
// instance; a product name keeps every instance, Name-N one; the other parts are as before.
TEST(StepImport, SubassembliesKeptTogetherAreOnePart) {
  const std::string as1 = test::dataset("realcad/as1-oc-214.stp");
  const Assembly plain = import_step(as1, StepImportOptions{});
  ASSERT_EQ(plain.parts.size(), 18u);
  std::map<std::string, std::vector<std::string>> tree;
  for (const Assembly::Subassembly& sub : plain.step_subassemblies) tree[sub.name] = sub.parts;
  EXPECT_EQ(tree.size(), 9u);
  EXPECT_EQ(tree["rod-assembly-1"], (std::vector<std::string>{"nut-1", "nut-2", "rod-1"}));
  EXPECT_EQ(tree["nut-bolt-assembly-1"], (std::vector<std::string>{"bolt-1", "nut-3"}));
  EXPECT_EQ(tree["l-bracket-assembly-1"].size(), 7u);

  StepImportOptions keep;
  keep.keep_together = {"rod-assembly", "nut-bolt-assembly-2"};
  const Assembly kept = import_step(as1, keep);
  EXPECT_EQ(kept.parts.size(), 18u - 2 - 1);
  auto find = [&](const std::string& name) { return kept.find(name); };
  ASSERT_TRUE(find("rod-assembly-1") && find("nut-bolt-assembly-2"));
  EXPECT_EQ(kept.parts[*find("rod-assembly-1")].solids.size(), 3u);
  EXPECT_EQ(kept.parts[*find("nut-bolt-assembly-2")].solids.size(), 2u);
  EXPECT_FALSE(find("rod-1"));
  size_t plain_triangles = 0, kept_triangles = 0;
  for (const Part& p : plain.parts) plain_triangles += p.triangle_count();
  for (const Part& p : kept.parts) kept_triangles += p.triangle_count();
  EXPECT_EQ(kept_triangles, plain_triangles);  // the same solids, grouped

  keep.keep_together = {"rod"};
  const std::string error = test::input_error_of([&] { import_step(as1, keep); });
  EXPECT_NE(error.find("no subassembly 'rod'"), std::string::npos) << error;
  EXPECT_NE(error.find("its subassemblies: l-bracket-assembly, nut-bolt-assembly, rod-assembly"), std::string::npos) << error;
}

// datasets/step-multi-file: the main file names two part files. They are read from beside it
// (the tests run elsewhere); without one, the error names it.
TEST(StepImport, PartFilesAreReadFromBesideTheMainFile) {
  const Assembly a = import_step(test::dataset("step-multi-file/assembly.step"), StepImportOptions{});
  ASSERT_EQ(a.parts.size(), 2u);
  EXPECT_EQ(a.parts[0].name, "block-1");
  EXPECT_EQ(a.parts[1].name, "pin-1");
  EXPECT_EQ(bounding_box(a.parts[1].placed_solids.at(0)).min, (Vec3{8, 8, 5}));  // placed by the main file
  const std::string dir = test::scratch_dir();
  for (const char* f : {"assembly.step", "part-block.stp"})
    std::filesystem::copy_file(test::dataset(std::string("step-multi-file/") + f), dir + "/" + f);
  const std::string error = test::input_error_of([&] { import_step(dir + "/assembly.step", {}); });
  EXPECT_NE(error.find("1 could not be read beside it: part-pin.stp"), std::string::npos) << error;
}

// as1's exporter wrote every cylinder as a B-spline (28 faces, cylinders to 1e-11 mm): they are
// recognised, so its fits come from the B-rep like an analytic model's. The rod and the six
// bolts (radius 5) sit in nominal bores of their nuts, brackets and the plate: 22 fits, and the
// nuts' joints carry the axes they unscrew along (the rod's nuts off its two ends, the bolts'
// nuts away from the heads, downwards).
TEST(StepImport, As1sSplineCylindersGiveItsFits) {
  const Assembly a = import_step(test::dataset("realcad/as1-oc-214.stp"), StepImportOptions{});
  std::map<std::string, int> fits_of;
  for (const CoaxialFit& f : coaxial_fits(a)) {
    EXPECT_EQ(f.kind, FitKind::nominal);
    EXPECT_NEAR(f.shaft_radius, 5, 1e-6);
    fits_of[a.parts[f.shaft].name]++;
  }
  EXPECT_EQ(fits_of.size(), 7u);
  EXPECT_EQ(fits_of["rod-1"], 4);  // two nuts, two brackets
  EXPECT_EQ(fits_of["bolt-1"], 3);  // its nut, its bracket, the plate
  const JointInference joints = infer_joints(a, AssemblyCheck{});
  ASSERT_EQ(joints.joints.size(), 8u);
  std::map<std::string, Vec3> axis_of;
  for (const InferredJoint& j : joints.joints) {
    ASSERT_TRUE(j.axis) << j.evidence;
    axis_of[a.parts[j.fastener].name + " on " + a.parts[j.held].name] = *j.axis;
  }
  EXPECT_EQ(axis_of["nut-1 on rod-1"], (Vec3{1, 0, 0}));
  EXPECT_EQ(axis_of["nut-2 on rod-1"], (Vec3{-1, 0, 0}));
  EXPECT_EQ(axis_of["nut-3 on bolt-1"], (Vec3{0, 0, -1}));
}

TEST(StepImport, MissingAndBrokenFilesAreErrors) {
  EXPECT_NE(test::input_error_of([] { import_step("/nonexistent/x.step", {}); }).find("STEP file not found"),
            std::string::npos);
  std::string junk = test::write_file("junk.step", "ISO-10303-21;\nthis is not STEP\n");
  EXPECT_NE(test::input_error_of([&] { import_step(junk, {}); }).find("junk.step"), std::string::npos);
}

using JointList = std::set<std::tuple<std::string, std::string, std::string>>;
JointList joints_from_brep(const Assembly& a) {
  JointList out;
  for (const InferredJoint& j : infer_joints(a, AssemblyCheck{}).joints) out.insert({j.kind, a.parts[j.fastener].name, a.parts[j.held].name});
  return out;
}

// The Voron DIN-rail mount, read from its B-rep alone: the four M3x8 button-head screws go into
// holes of radius 1.45 in the printed bracket (an M3 thread cut into plastic: interference 0.05),
// the two M2 self-tapping screws pass a radius 1.2 clearance hole of the bracket and tap a radius
// 0.95 hole of the DIN clip, so they hold the clip to the bracket. Their meshes are defective
// (non-manifold thread ends): the B-rep says what the meshes cannot.
TEST(StepImport, TheDinMountsScrewsFromItsCylinders) {
  Assembly a = import_step(test::dataset("realcad/SKR_E3_V3_Din_Mount.step"), StepImportOptions{});
  const std::string tapping = "M2x10 self tapping screw for plastic:";
  const JointList expected = {{"threaded", "M3x8 BHCS-1", "SKR_E3_Bracket-1"}, {"threaded", "M3x8 BHCS-2", "SKR_E3_Bracket-1"},
                              {"threaded", "M3x8 BHCS-3", "SKR_E3_Bracket-1"}, {"threaded", "M3x8 BHCS-4", "SKR_E3_Bracket-1"},
                              {"threaded", tapping + "11-1", "PCB DIN Clip-1"},  {"threaded", tapping + "13-1", "PCB DIN Clip-1"}};
  EXPECT_EQ(joints_from_brep(a), expected);
  // Every screw comes out along (0, 1, 0): towards its head, out of the bracket's face.
  for (const InferredJoint& j : infer_joints(a, AssemblyCheck{}).joints) {
    ASSERT_TRUE(j.axis) << a.parts[j.fastener].name;
    EXPECT_EQ(*j.axis, (Vec3{0, 1, 0})) << a.parts[j.fastener].name;
  }
  for (const CoaxialFit& f : coaxial_fits(a))
    if (a.parts[f.shaft].name.rfind("M3x8", 0) == 0) {
      EXPECT_EQ(f.kind, FitKind::interference);
      EXPECT_NEAR(f.shaft_radius, 1.5, 1e-9);  // M3: a 3 mm thread
    }
}

// The starter motor from its B-rep alone, beside the hand-written threaded configuration of the
// Costa reproduction (papers/costa2018/costa2018.yaml): the three mounting screws tap radius 2.2
// holes of the solenoid (nominal fits) and come out along (0, 1, 0); the two bolts pass radius 2.5
// clearance holes of the drive-gear casing over 19.8 mm (through-bolts: the casing, as written by
// hand) and the two screws radius 2.1 holes of the commutator end cover (as written by hand), all
// four coming out along (0, -1, 0), the directions the optimal plan takes them.
// With the exact check's overlaps as well (the bolts' heads touch the end cover across their
// tessellations, 1e-16 mm^3): the same, since a clearance hole the B-rep shows outranks an overlap.
TEST_F(StarterMotor, FastenersFromItsCylindersAreTheHandWrittenOnes) {
  CheckOptions no_contacts;
  no_contacts.contacts = false;
  const AssemblyCheck check = check_assembly(*motor_, no_contacts);
  for (const AssemblyCheck* with : {static_cast<const AssemblyCheck*>(nullptr), &check}) {
    std::map<std::string, std::pair<std::string, Vec3>> got;
    for (const InferredJoint& j : infer_joints(*motor_, with ? *with : AssemblyCheck{}).joints) {
      if (j.kind != "threaded") continue;
      ASSERT_TRUE(j.axis) << motor_->parts[j.fastener].name;
      got[motor_->parts[j.fastener].name] = {motor_->parts[j.held].name, *j.axis};
    }
    const Vec3 up{0, 1, 0}, down{0, -1, 0};
    const std::map<std::string, std::pair<std::string, Vec3>> expected = {
        {"Bolt-1", {"DriveGearCasing-1", down}},     {"Bolt-2", {"DriveGearCasing-1", down}},
        {"Screw-1", {"CommutatorEndCover-1", down}}, {"Screw-2", {"CommutatorEndCover-1", down}},
        {"MountingScrew-1", {"Solenoid-1", up}},     {"MountingScrew-2", {"Solenoid-1", up}},
        {"MountingScrew-3", {"Solenoid-1", up}}};
    EXPECT_EQ(got, expected) << (with ? "with the check" : "B-rep alone");
  }
}

// The MG17 gearbox: the eight screws are modelled as heads only (radius 2.65, an M3 socket head
// of 5.3 mm) in counterbores of radius 3: four in the input flange, four in the housing, which
// they clamp. The circlip (inner radius 4.8) sits on the radius 4.7 groove of the output shaft,
// which is part of the housing solid "MG17 output". The 6801 bearing (12 x 21 x 5 mm) sits in a
// radius 10.5 bore of the flange over its 5 mm width, a nominal fit: no press fit is claimed.
TEST(StepImport, TheGearboxsScrewsAndCirclipFromItsCylinders) {
  Assembly a = import_step(test::dataset("realcad/MG17-G10.step"), StepImportOptions{});
  JointList expected;
  for (int i = 1; i <= 8; ++i)
    expected.insert({"threaded", "M3 hexagon socket screw head-" + std::to_string(i), i >= 2 && i <= 5 ? "42GN Input flange-1" : "MG17 output-1"});
  std::string circlip;
  for (const Part& p : a.parts)
    if (fastener_role(p.name) == FastenerRole::retainer) circlip = p.name;
  ASSERT_FALSE(circlip.empty());
  expected.insert({"threaded", circlip, "MG17 output-1"});
  EXPECT_EQ(joints_from_brep(a), expected);
  bool bearing = false;
  for (const CoaxialFit& f : coaxial_fits(a))
    if (a.parts[f.shaft].name == "6801-1" && a.parts[f.bore].name == "42GN Input flange-1") {
      bearing = true;
      EXPECT_EQ(f.kind, FitKind::nominal);
      EXPECT_NEAR(f.shaft_radius, 10.5, 1e-9);
      EXPECT_NEAR(f.length, 5, 1e-6);
    }
  EXPECT_TRUE(bearing);
}

// The gearbox's circlip is named in GB2312, outside STEP's escapes: its bytes A6 B5 are "Φ" there.
// Read as the standard's UTF-8 they become "¦µ", and the import says that names may be in a local
// code page; with the code page given the name is right, and the setting does not outlive the
// import (OpenCASCADE's is process-wide).
TEST(StepImport, NamesInALocalCodePage) {
  auto circlip = [](const Assembly& a) {
    for (const Part& p : a.parts)
      if (p.name.find("Circlip") != std::string::npos) return p.name;
    return std::string();
  };
  std::vector<std::string> messages;
  StepImportOptions plain;
  plain.report.on_message = [&](const std::string& stage, const std::string& text) { messages.push_back(stage + ": " + text); };
  EXPECT_EQ(circlip(import_step(test::dataset("realcad/MG17-G10.step"), plain)), "\u00a6\u00b510Circlip-1");
  ASSERT_EQ(std::count_if(messages.begin(), messages.end(), [](const std::string& m) { return m.find("`codepage`") != std::string::npos; }), 1);
  StepImportOptions gb;
  gb.code_page = "gb";
  EXPECT_EQ(circlip(import_step(test::dataset("realcad/MG17-G10.step"), gb)), "\u03a610Circlip-1");
  EXPECT_EQ(circlip(import_step(test::dataset("realcad/MG17-G10.step"), StepImportOptions{})), "\u00a6\u00b510Circlip-1");
  StepImportOptions unknown;
  unknown.code_page = "klingon";
  const std::string error = test::input_error_of([&] { import_step(test::dataset("realcad/MG17-G10.step"), unknown); });
  EXPECT_NE(error.find("unknown code page 'klingon' (known: utf8, gb"), std::string::npos) << error;
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

// A file over a STEP keeps the inferred joints but those it drops: the starter motor's seven
// fasteners (StarterMotor.FastenersFromItsCylindersAreTheHandWrittenOnes) less Bolt-2's, named
// in the other order. A drop that names no inferred joint, or comes without the inference, or
// names a part the STEP lacks, is refused with its line.
TEST(DropJoints, TheNamedPairIsLeftOutAndTheRestKept) {
  auto load = [&](const std::string& name, const std::string& rest, std::vector<std::string>* messages = nullptr,
                  const std::string& exclude = "Shaft-1, Pinon-1, RubberStopper-1") {
    InputOptions o;
    o.path = test::write_file(name, "step: " + kStep + "\ndeflection: 0.1\nrepair: [all]\nexclude: [" + exclude + "]\n" + rest);
    Reporter report;
    if (messages) report.on_message = [messages](const std::string& stage, const std::string& text) { messages->push_back(stage + ": " + text); };
    return load_input(o, report);
  };
  auto threaded = [](const Assembly& a) {
    std::set<std::pair<std::string, std::string>> out;
    for (const Annotation& an : a.annotations)
      if (an.kind == "threaded") out.insert({an.first, an.second});
    return out;
  };
  const auto all = threaded(load("all-joints.yaml", "joints: inferred\n"));
  ASSERT_EQ(all.size(), 7u);
  ASSERT_TRUE(all.count({"Bolt-2", "DriveGearCasing-1"}));
  std::vector<std::string> messages;
  const Assembly dropped = load("drop-bolt.yaml", "joints: inferred\ndrop_joints:\n  - [DriveGearCasing-1, Bolt-2]\n", &messages);
  auto expected = all;
  expected.erase({"Bolt-2", "DriveGearCasing-1"});
  EXPECT_EQ(threaded(dropped), expected);
  EXPECT_TRUE(std::any_of(messages.begin(), messages.end(), [](const std::string& m) {
    return m.find("joints: dropped (") == 0 && m.find("drop-bolt.yaml line 7): threaded [Bolt-2, DriveGearCasing-1]") != std::string::npos;
  })) << ::testing::PrintToString(messages);

  EXPECT_NE(test::input_error_of([&] { load("drop-none.yaml", "joints: inferred\ndrop_joints: [[Housing-1, CoverCap-1]]\n"); })
                .find("drop-none.yaml:6: drop_joints: no joint was inferred between 'Housing-1' and 'CoverCap-1' (the inferred ones: [Bolt-1, "),
            std::string::npos);
  EXPECT_NE(test::input_error_of([&] { load("drop-alone.yaml", "drop_joints: [[Bolt-2, DriveGearCasing-1]]\n"); })
                .find("drop-alone.yaml:5: drop_joints leaves out inferred joints, and none are inferred"),
            std::string::npos);
  EXPECT_NE(test::input_error_of([&] { load("drop-unknown.yaml", "joints: inferred\ndrop_joints: [[Bolt-9, DriveGearCasing-1]]\n"); })
                .find("drop-unknown.yaml:6: no part 'Bolt-9' in "),
            std::string::npos);
  EXPECT_NE(test::input_error_of([&] { load("drop-triple.yaml", "joints: inferred\ndrop_joints: [[Bolt-1, Bolt-2, DriveGearCasing-1]]\n"); })
                .find("drop-triple.yaml:6: each entry of drop_joints is a pair"),
            std::string::npos);
  // A dropped joint whose part is excluded goes with it, as annotations naming it do.
  EXPECT_EQ(threaded(load("drop-excluded.yaml", "joints: inferred\ndrop_joints: [[Bolt-2, DriveGearCasing-1]]\n", nullptr,
                          "Shaft-1, Pinon-1, RubberStopper-1, Bolt-2")),
            expected);
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

// A part pressed into another, written as a CAD system exports it (OpenCASCADE here): the host's
// blind hole of radius 2 from the top (z = 4 to 10), the pressed part a tube of outer radius
// 2.05 in it (its 0.05 mm interference is material of both in the tessellation), z = 5 to 10.
// Loaded from the STEP file with the joints inferred, a table on the axes.
struct PressedIn {
  LoadedProblem loaded;
  std::vector<std::string> messages;
  size_t pressed = 0, host = 0;
};
PipelineOptions pressed_in_options(const std::string& host, const std::string& pressed, double bore) {
  test::StepSolid body{host, {0, 0, 0}, {20, 20, 10}, {{10, 10, 4, 11, 2.0}}};
  test::StepSolid tube;
  tube.name = pressed, tube.tube = true, tube.centre[0] = 10, tube.centre[1] = 10;
  tube.z_from = 5, tube.z_to = 10, tube.outer = 2.05, tube.inner = bore;
  const std::string step = test::scratch_dir() + "/pressed-in.step";
  test::write_step(step, {body, tube});
  PipelineOptions o;
  o.input.path = step;
  o.input.infer_joints = true;
  o.input.deflection = 0.05;
  o.table.directions = DirectionSet::axes;
  return o;
}
void load_pressed_in(PressedIn& out, const PipelineOptions& o, const std::string& host, const std::string& pressed) {
  Reporter report;
  report.on_message = [&](const std::string& stage, const std::string& text) { out.messages.push_back(stage + ": " + text); };
  out.loaded = load_problem(o, "", report);
  const Assembly& a = *out.loaded.assembly;
  ASSERT_TRUE(a.find(pressed + "-1") && a.find(host + "-1")) << ::testing::PrintToString(out.messages);
  out.pressed = *a.find(pressed + "-1"), out.host = *a.find(host + "-1");
  // The fit, out of the hole's open side; along +z the pressed part leaves, along -z the host
  // slides off it, along every other axis each holds the other.
  ASSERT_EQ(a.annotations.size(), 1u) << ::testing::PrintToString(out.messages);
  EXPECT_EQ(a.annotations[0].kind, "fit");
  EXPECT_EQ(a.annotations[0].first, pressed + "-1");
  EXPECT_EQ(a.annotations[0].second, host + "-1");
  ASSERT_TRUE(a.annotations[0].axis);
  EXPECT_EQ(*a.annotations[0].axis, (Vec3{0, 0, 1}));
  const BlockingTable& t = *out.loaded.table;
  for (size_t c = 0; c < t.cell_count(); ++c) {
    const Vec3& d = t.cells()[c].representative;
    EXPECT_EQ(t.blocks(out.host, out.pressed, c, Scope::global), d != (Vec3{0, 0, 1})) << to_string(d);
    EXPECT_EQ(t.blocks(out.pressed, out.host, c, Scope::global), d != (Vec3{0, 0, -1})) << to_string(d);
  }
}

// A heat-set insert: its name and the body's bore give the fit and the tool 'heat'. Without the
// inference the overlap is refused, not planned through.
TEST(StepJoints, AHeatSetInsertLeavesItsBodyAlongTheHolesAxisWithHeat) {
  const PipelineOptions o = pressed_in_options("printed body", "M3 heat set insert", 1.5);
  PressedIn p;
  load_pressed_in(p, o, "printed body", "M3 heat set insert");
  ASSERT_FALSE(HasFatalFailure());
  EXPECT_EQ(p.loaded.assembly->parts[p.pressed].tool, "heat");
  PipelineOptions plain = o;
  plain.input.infer_joints = false;
  EXPECT_NE(test::input_error_of([&] { load_problem(plain); }).find("overlapping part pair"), std::string::npos);
}

// Left in its body (`inserts: stay`, the bare STEP default): the B-rep's fit seats it, the body
// holds its solid, and only the body is left to plan. A bearing is no insert: still pressed out.
TEST(StepJoints, AHeatSetInsertSeatedByTheBrepStaysInItsBody) {
  PipelineOptions o = pressed_in_options("printed body", "M3 heat set insert", 1.5);
  o.input.inserts_stay = true;
  const LoadedProblem loaded = load_problem(o);
  ASSERT_EQ(loaded.assembly->parts.size(), 1u);
  EXPECT_EQ(loaded.assembly->parts[0].name, "printed body-1");
  EXPECT_EQ(loaded.assembly->parts[0].placed_solids.size(), 2u);
  ASSERT_EQ(loaded.assembly->seated_inserts.size(), 1u);
  EXPECT_NE(loaded.assembly->seated_inserts[0].evidence.find("the B-rep seats it in 'printed body-1'"), std::string::npos)
      << loaded.assembly->seated_inserts[0].evidence;
  EXPECT_TRUE(loaded.assembly->annotations.empty()) << "the fit is inside the body now";
  PipelineOptions bearing = pressed_in_options("housing", "bearing", 1.0);
  bearing.input.inserts_stay = true;
  EXPECT_EQ(load_problem(bearing).assembly->parts.size(), 2u);
}

// The same geometry as a bearing pressed into a housing: a press fit, confirmed by the exact
// check's overlap, with the tool 'press'.
TEST(StepJoints, ABearingPressedIntoItsHousingLeavesAlongTheBoreWithAPress) {
  PressedIn p;
  load_pressed_in(p, pressed_in_options("housing", "bearing", 1.0), "housing", "bearing");
  ASSERT_FALSE(HasFatalFailure());
  EXPECT_EQ(p.loaded.assembly->parts[p.pressed].tool, "press");
}

}  // namespace
}  // namespace apart
