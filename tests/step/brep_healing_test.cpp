// Each healing step of lib/step/brep_healing.h on a B-rep made here the way exporters write
// broken ones, and what a STEP file of each kind gives after import.
#include "step/brep_healing.h"

#include "model/check_topology.h"
#include "model/mesh.h"
#include "step/step_import.h"
#include "support/test_support.h"
#include "written_step.h"

#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_Shape.hxx>
#include <gtest/gtest.h>

#include <algorithm>

namespace apart {
namespace {

size_t solids(const TopoDS_Shape& s) {
  size_t n = 0;
  for (TopExp_Explorer e(s, TopAbs_SOLID); e.More(); e.Next()) ++n;
  return n;
}

double volume(const TopoDS_Shape& s) {
  GProp_GProps props;
  BRepGProp::VolumeProperties(s, props);
  return props.Mass();
}

bool said(const BrepHealing& h, const std::string& step) {
  return std::any_of(h.steps.begin(), h.steps.end(), [&](const std::string& s) { return s.rfind(step + ":", 0) == 0; });
}

test::StepSolid box(const std::string& brep) {
  test::StepSolid s{"box", {0, 0, 0}, {20, 20, 10}, {}};
  s.brep = brep;
  return s;
}

test::StepSolid cylinder(const std::string& brep) {
  test::StepSolid s;
  s.name = "pin", s.cylinder = true, s.z_from = 0, s.z_to = 12, s.outer = 3, s.brep = brep;
  return s;
}

TEST(BrepHealing, ASoundSolidHasNothingToHeal) {
  TopoDS_Shape s = test::written_brep(box("solid"));
  EXPECT_EQ(free_edges(s), 0u);
  const BrepHealing h = heal_brep(s);
  EXPECT_FALSE(said(h, "sew"));
  EXPECT_FALSE(said(h, "solids"));
  EXPECT_EQ(solids(s), 1u);
}

TEST(BrepHealing, AClosedShellBecomesASolid) {
  TopoDS_Shape s = test::written_brep(box("shell"));
  ASSERT_EQ(solids(s), 0u);
  EXPECT_EQ(free_edges(s), 0u);
  const BrepHealing h = heal_brep(s);
  EXPECT_TRUE(said(h, "solids")) << ::testing::PrintToString(h.steps);
  EXPECT_FALSE(said(h, "sew"));
  EXPECT_EQ(h.solids_before, 0u);
  EXPECT_EQ(h.solids_after, 1u);
  EXPECT_NEAR(volume(s), 4000, 1e-6);  // outward: a shell turned inside out has a negative volume
}

TEST(BrepHealing, LooseFacesAreSewnIntoASolid) {
  for (const test::StepSolid& written : {box("loose faces"), cylinder("loose faces")}) {
    TopoDS_Shape s = test::written_brep(written);
    ASSERT_EQ(solids(s), 0u);
    const size_t open = free_edges(s);
    EXPECT_GT(open, 0u) << written.name;
    const BrepHealing h = heal_brep(s);
    EXPECT_TRUE(said(h, "sew")) << written.name << ::testing::PrintToString(h.steps);
    EXPECT_TRUE(said(h, "solids")) << written.name;
    EXPECT_EQ(h.free_edges_before, open);
    EXPECT_EQ(h.free_edges_after, 0u) << written.name;
    EXPECT_EQ(solids(s), 1u) << written.name;
    const double expected = written.cylinder ? M_PI * 9 * 12 : 4000;
    EXPECT_NEAR(volume(s), expected, 1e-6 * expected) << written.name;
  }
}

TEST(BrepHealing, AnOpenShellStaysOpenAndIsNoSolid) {
  TopoDS_Shape s = test::written_brep(box("open"));
  const BrepHealing h = heal_brep(s);
  EXPECT_EQ(h.solids_after, 0u);
  EXPECT_EQ(h.free_edges_after, 4u);  // the missing face's rim
}

TEST(BrepHealing, AFaceTurnedInwardsIsTurnedBack) {
  TopoDS_Shape s = test::written_brep(box("reversed face"));
  const double before = volume(s);
  EXPECT_LT(before, 4000 - 1);  // the inward face counts against the volume
  const BrepHealing h = heal_brep(s);
  EXPECT_TRUE(said(h, "fix")) << ::testing::PrintToString(h.steps);
  EXPECT_NEAR(volume(s), 4000, 1e-6);
}

// Through a STEP file: each kind imports as one closed, oriented solid (the reader's own
// shape processing or the healing makes it so), and what cannot be a solid is said, not lost.
struct Imported {
  Assembly assembly;
  std::vector<std::string> messages;
};
Imported import_written(const test::StepSolid& part, const std::string& file) {
  const std::string step = test::scratch_dir() + "/" + file;
  test::StepSolid stand{"stand", {100, 0, 0}, {110, 10, 10}, {}};
  test::write_step(step, {part, stand});
  Imported out;
  StepImportOptions o;
  o.report.on_message = [&](const std::string& stage, const std::string& text) { out.messages.push_back(stage + ": " + text); };
  out.assembly = import_step(step, o);
  return out;
}

TEST(BrepHealing, EveryKindOfWrittenBrepImportsAsASoundSolid) {
  for (const std::string& kind : {"shell", "loose faces", "reversed face"})
    for (const test::StepSolid& written : {box(kind), cylinder(kind)}) {
      const Imported in = import_written(written, "healing.step");
      const auto found = in.assembly.find(written.name + "-1");
      ASSERT_TRUE(found) << kind << " " << written.name << ::testing::PrintToString(in.messages);
      const Part& part = in.assembly.parts[*found];
      ASSERT_EQ(part.solids.size(), 1u) << kind << " " << written.name;
      const Findings defects = check_mesh_topology(part.solids[0]);
      EXPECT_TRUE(defects.empty()) << kind << " " << written.name << ": " << (defects.empty() ? "" : defects[0].describe())
                                   << ::testing::PrintToString(in.messages);
      if (!written.cylinder) EXPECT_EQ(six_signed_volume(part.solids[0]), Rational(6 * 4000)) << kind;
    }
}

TEST(BrepHealing, LooseFacesInTheFileAreSewnAndSaid) {
  const Imported in = import_written(cylinder("loose faces"), "loose.step");
  const bool sewn = std::any_of(in.messages.begin(), in.messages.end(), [](const std::string& m) {
    return m.find("product 'pin'") != std::string::npos && m.find("sew:") != std::string::npos && m.find("now 1 solid") != std::string::npos;
  });
  EXPECT_TRUE(sewn) << ::testing::PrintToString(in.messages);
}

TEST(BrepHealing, FacesThatBoundNoSolidAreSaidAndLeftOut) {
  const Imported in = import_written(box("open"), "open.step");
  EXPECT_FALSE(in.assembly.find("box-1"));
  EXPECT_TRUE(in.assembly.find("stand-1"));
  const bool told = std::any_of(in.messages.begin(), in.messages.end(), [](const std::string& m) {
    return m.find("product 'box'") != std::string::npos && m.find("bound no solid and are left out") != std::string::npos;
  });
  EXPECT_TRUE(told) << ::testing::PrintToString(in.messages);
}

}  // namespace
}  // namespace apart
