// Fits of coaxial B-rep cylinders, and the joints they give, on hand-made parts whose cylinders
// are set directly (as the STEP importer would record them): every kind, the tolerances, the
// sense of the axes, and the exact check's veto on an interference without an overlap.
#include "geometry/coaxial_fits.h"
#include "geometry/joints.h"

#include "model/assembly_io.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

CadCylinder cylinder(double x, double y, double radius, double from, double to, bool outer, double sense = 1) {
  CadCylinder c;
  c.origin = {x, y, 0};
  c.axis = {0, 0, sense};
  c.radius = radius;
  c.from = sense > 0 ? from : -to;
  c.to = sense > 0 ? to : -from;
  c.span = 2 * M_PI;
  c.outer = outer;
  return c;
}

// Boxes far apart (the exact check finds nothing between them); the cylinders are what a B-rep says.
Assembly boxes(const std::vector<std::string>& names) {
  std::string yaml = "units: mm\nparts:\n";
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string x = std::to_string(20 * i), size = std::to_string(2 + i);
    yaml += "  - {name: " + names[i] + ", box: [[" + x + ", 0, 0], [" + std::to_string(20 * i + 2 + i) + ", " + size + ", " + size + "]]}\n";
  }
  return load_assembly(test::write_file("fits.yaml", yaml));
}

const CoaxialFit* find_fit(const std::vector<CoaxialFit>& fits, size_t shaft, size_t bore) {
  for (const CoaxialFit& f : fits)
    if (f.shaft == shaft && f.bore == bore) return &f;
  return nullptr;
}

TEST(CoaxialFits, KindLengthAndTheTolerances) {
  Assembly a = boxes({"shaft", "tight", "loose", "equal", "beside", "further", "wide"});
  a.parts[0].cylinders = {cylinder(0, 0, 1.5, 0, 8, true)};
  a.parts[1].cylinders = {cylinder(0, 0, 1.45, 0, 5, false)};              // interference 0.05 over 5
  a.parts[2].cylinders = {cylinder(0, 0, 1.7, 5, 9, false, -1)};           // clearance 0.2 over 3, axis reversed
  a.parts[3].cylinders = {cylinder(0, 0, 1.5 + 5e-4, 2, 3, false)};        // within a micron: nominal
  a.parts[4].cylinders = {cylinder(2e-3, 0, 1.5, 0, 8, false)};            // 2 microns off the axis: not coaxial
  a.parts[5].cylinders = {cylinder(0, 0, 1.5, 8, 12, false)};              // touches the shaft's end only: no length
  a.parts[6].cylinders = {cylinder(0, 0, 2.5, 0, 8, false)};               // gap 1 > half the radius: not a fit
  const std::vector<CoaxialFit> fits = coaxial_fits(a);
  ASSERT_EQ(fits.size(), 3u);
  const CoaxialFit* tight = find_fit(fits, 0, 1);
  const CoaxialFit* loose = find_fit(fits, 0, 2);
  const CoaxialFit* equal = find_fit(fits, 0, 3);
  ASSERT_TRUE(tight && loose && equal);
  EXPECT_EQ(tight->kind, FitKind::interference);
  EXPECT_DOUBLE_EQ(tight->length, 5);
  EXPECT_EQ(loose->kind, FitKind::clearance);
  EXPECT_DOUBLE_EQ(loose->length, 3);
  EXPECT_EQ(equal->kind, FitKind::nominal);
  EXPECT_DOUBLE_EQ(equal->length, 1);
  EXPECT_EQ(describe(*tight, a), "'shaft' (radius 1.5 mm) in a radius 1.45 mm bore of 'tight' over 5 mm: interference fit by 0.05 mm");
}

TEST(CoaxialFits, TheTightestFitOfAPairIsKept) {
  Assembly a = boxes({"stepped shaft", "housing"});
  a.parts[0].cylinders = {cylinder(0, 0, 3, 0, 4, true), cylinder(0, 0, 2, 4, 10, true)};
  a.parts[1].cylinders = {cylinder(0, 0, 3.2, 0, 4, false), cylinder(0, 0, 1.98, 4, 10, false)};
  const std::vector<CoaxialFit> fits = coaxial_fits(a);
  ASSERT_EQ(fits.size(), 1u);
  EXPECT_EQ(fits[0].kind, FitKind::interference);
  EXPECT_DOUBLE_EQ(fits[0].shaft_radius, 2);
}

TEST(JointsFromFits, ThreadsClearanceHolesGroovesAndPressFits) {
  Assembly a = boxes({"nut M3", "rod", "screw M3x8", "clip", "bracket", "head screw", "flange", "circlip", "shaft", "bearing", "housing"});
  a.parts[0].cylinders = {cylinder(0, 0, 1.5, 0, 2, false)};                               // the nut's thread on the rod
  a.parts[1].cylinders = {cylinder(0, 0, 1.5, -10, 10, true), cylinder(0, 0, 3, -12, -10, true)};  // the rod's head below
  a.parts[2].cylinders = {cylinder(50, 0, 1.1, 0, 10, true), cylinder(50, 0, 2, -2, 0, true, -1)};  // through the bracket into the clip, head below
  a.parts[3].cylinders = {cylinder(50, 0, 0.95, 5, 10, false)};
  a.parts[4].cylinders = {cylinder(50, 0, 1.2, 0, 5, false)};
  a.parts[5].cylinders = {cylinder(100, 0, 2.65, 0, 3, true)};                             // a head in a counterbore
  a.parts[6].cylinders = {cylinder(100, 0, 3, 0, 3, false)};
  a.parts[7].cylinders = {cylinder(150, 0, 4.8, 0, 1, false)};                             // the ring in the shaft's groove
  a.parts[8].cylinders = {cylinder(150, 0, 4.7, 0, 1, true), cylinder(150, 0, 6, 1, 20, true)};
  a.parts[9].cylinders = {cylinder(200, 0, 10.52, 0, 5, true)};                            // a bearing pressed in a bore
  a.parts[10].cylinders = {cylinder(200, 0, 10.5, 0, 5, false)};
  const JointInference j = infer_joints(a, AssemblyCheck{});  // no check: the B-rep alone
  std::vector<std::tuple<std::string, std::string, std::string>> got;
  for (const InferredJoint& x : j.joints) got.emplace_back(x.kind, a.parts[x.fastener].name, a.parts[x.held].name);
  const std::vector<std::tuple<std::string, std::string, std::string>> expected = {
      {"threaded", "nut M3", "rod"},  {"threaded", "screw M3x8", "clip"}, {"threaded", "head screw", "flange"},
      {"threaded", "circlip", "shaft"}, {"press_fit", "bearing", "housing"}};
  EXPECT_EQ(got, expected);
  ASSERT_EQ(j.joints.size(), 5u);
  EXPECT_NE(j.joints[1].evidence.find("through a clearance hole of 'bracket', which it clamps"), std::string::npos) << j.joints[1].evidence;
  EXPECT_NE(j.joints[2].evidence.find("runs it furthest through a hole of 'flange'"), std::string::npos) << j.joints[2].evidence;
  EXPECT_NE(j.joints[4].evidence.find("not confirmed by an overlap"), std::string::npos) << j.joints[4].evidence;
  EXPECT_TRUE(j.unpaired.empty());
  // Out along the axis: the nut away from the rod's head (+z), the screw towards its own (-z, its
  // head cylinder given with the axis reversed), the ring off the shaft's end away from its
  // radius 6 body (-z); the head-only screw: nothing tells.
  ASSERT_TRUE(j.joints[0].axis && j.joints[1].axis && j.joints[3].axis);
  EXPECT_EQ(*j.joints[0].axis, (Vec3{0, 0, 1}));
  EXPECT_EQ(*j.joints[1].axis, (Vec3{0, 0, -1}));
  EXPECT_FALSE(j.joints[2].axis);
  EXPECT_EQ(*j.joints[3].axis, (Vec3{0, 0, -1}));
  EXPECT_FALSE(j.joints[4].confirmed);  // the press fit: no check confirmed it
  // The bearing has no collar; the housing's material runs on above the bore (to z = 13): it is
  // pressed out of the open side, along -z.
  ASSERT_TRUE(j.joints[4].axis);
  EXPECT_EQ(*j.joints[4].axis, (Vec3{0, 0, -1}));
}

// A heat-set insert (outer radius 2 in the printed body's radius 1.95 bore over z 0..2: its knurls
// melted in; the body's material runs on to z = 3 above, so the hole is open below) and a screw
// in it (shank radius 1.5 in the insert's thread, head below). The insert is no screw, although
// named "M3x5.7": it sits in the body and leaves it only along -z, out of the open side; the screw
// is threaded into the insert, not the body, and unscrews towards its head (-z).
TEST(JointsFromFits, AHeatSetInsertSitsInItsHostAndTakesTheScrew) {
  Assembly a = boxes({"M3x5.7 heat set insert", "printed body", "M3x8 screw"});
  const double x = 21.5, y = 1.5;  // the body's box is [20, 23] x [0, 3] x [0, 3]
  a.parts[0].cylinders = {cylinder(x, y, 2.0, 0, 2, true), cylinder(x, y, 1.5, 0, 2, false)};
  a.parts[1].cylinders = {cylinder(x, y, 1.95, 0, 2, false)};
  a.parts[2].cylinders = {cylinder(x, y, 1.5, 0, 2, true), cylinder(x, y, 2.75, -2, 0, true)};
  const JointInference j = infer_joints(a, AssemblyCheck{});
  std::vector<std::tuple<std::string, std::string, std::string>> got;
  for (const InferredJoint& x : j.joints) got.emplace_back(x.kind, a.parts[x.fastener].name, a.parts[x.held].name);
  const std::vector<std::tuple<std::string, std::string, std::string>> expected = {
      {"threaded", "M3x8 screw", "M3x5.7 heat set insert"}, {"fit", "M3x5.7 heat set insert", "printed body"}};
  ASSERT_EQ(got, expected);
  ASSERT_TRUE(j.joints[0].axis && j.joints[1].axis);
  EXPECT_EQ(*j.joints[0].axis, (Vec3{0, 0, -1}));
  EXPECT_EQ(*j.joints[1].axis, (Vec3{0, 0, -1}));
  EXPECT_NE(j.joints[1].evidence.find("is named an insert and the B-rep seats it in 'printed body'"), std::string::npos) << j.joints[1].evidence;
  // Without the body's bore it is no seat: the insert's only evidence would be an overlap, and there is none.
  a.parts[1].cylinders.clear();
  const JointInference alone = infer_joints(a, AssemblyCheck{});
  ASSERT_EQ(alone.unpaired.size(), 1u);
  EXPECT_NE(alone.unpaired[0].find("named an insert, but neither"), std::string::npos) << alone.unpaired[0];
}

// A nozzle is no fastener by name, but "M6" in its name and a radius 3 cylinder (M6's nominal) in a
// radius 2.5 bore (its tap drill) say it is screwed in: a fit along the axis, out of the block's
// open side, with a wrench; not a press fit. A size its cylinders do not have ("M8") says nothing,
// and the interference is a press fit again.
TEST(JointsFromFits, APartWithAThreadSizeInItsNameIsScrewedIn) {
  Assembly a = boxes({"MK8 nozzle M6", "heater block"});
  const double x = 21.5, y = 1.5;  // the block's box is [20, 23] x [0, 3] x [0, 3]
  a.parts[0].cylinders = {cylinder(x, y, 3.0, 0, 2, true), cylinder(x, y, 4.0, -3, 0, true)};
  a.parts[1].cylinders = {cylinder(x, y, 2.5, 0, 3, false)};
  const JointInference j = infer_joints(a, AssemblyCheck{});
  ASSERT_EQ(j.joints.size(), 1u);
  EXPECT_EQ(j.joints[0].kind, "fit");
  EXPECT_EQ(a.parts[j.joints[0].fastener].name, "MK8 nozzle M6");
  EXPECT_EQ(j.joints[0].tool, "wrench");
  ASSERT_TRUE(j.joints[0].axis);
  EXPECT_EQ(*j.joints[0].axis, (Vec3{0, 0, -1}));  // towards its hex
  EXPECT_NE(j.joints[0].evidence.find("carries the thread M6 in its name"), std::string::npos) << j.joints[0].evidence;
  a.parts[0].name = "MK8 nozzle M8";
  const JointInference other = infer_joints(a, AssemblyCheck{});
  ASSERT_EQ(other.joints.size(), 1u);
  EXPECT_EQ(other.joints[0].kind, "press_fit");
}

// The exact check decided the bearing and the housing and found no overlap: their cylinders face
// each other across other material, so there is no press fit.
TEST(JointsFromFits, AnInterferenceTheExactCheckDoesNotSeeIsNoFit) {
  Assembly a = boxes({"bearing", "housing"});
  a.parts[0].cylinders = {cylinder(0, 0, 10.52, 0, 5, true)};
  a.parts[1].cylinders = {cylinder(0, 0, 10.5, 0, 5, false)};
  const AssemblyCheck check = check_assembly(a);
  ASSERT_TRUE(check.pairs_checked);
  ASSERT_TRUE(check.overlaps.empty());
  EXPECT_TRUE(infer_joints(a, check).joints.empty());
  EXPECT_EQ(infer_joints(a, AssemblyCheck{}).joints.size(), 1u);
}

}  // namespace
}  // namespace apart
