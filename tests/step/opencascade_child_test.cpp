// The STEP translation's and the mesher's child process (step/opencascade_child.h): what comes
// back from the child is what the mesher leaves in this process, and a crash there is reported,
// naming the shape, instead of ending the test.
#include "step/opencascade_child.h"

#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <gp_Ax2.hxx>
#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <stdexcept>

namespace apart {
namespace {

std::vector<TopoDS_Shape> three_solids() {
  return {BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), gp_Pnt(3, 2, 1)).Shape(),
          BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(1, 1, 1), gp_Dir(0, 0, 1)), 0.75, 4).Shape(),
          BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(5, 0, 0), gp_Dir(1, 1, 0)), 2, 1).Shape()};
}

std::string mesh(const TopoDS_Shape& shape) {
  BRepMesh_IncrementalMesh(shape, 0.05, false, 0.5, false);
  return "";
}

// Every face's triangulation as numbers: the deflection, then nodes and triangles in order.
std::vector<double> triangulations(const TopoDS_Shape& shape) {
  std::vector<double> out;
  for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) {
    TopLoc_Location location;
    const Handle(Poly_Triangulation) t = BRep_Tool::Triangulation(TopoDS::Face(f.Current()), location);
    if (t.IsNull()) {
      out.push_back(-1);
      continue;
    }
    out.push_back(t->Deflection());
    for (int n = 1; n <= t->NbNodes(); ++n) out.insert(out.end(), {t->Node(n).X(), t->Node(n).Y(), t->Node(n).Z()});
    for (int k = 1; k <= t->NbTriangles(); ++k) {
      int a, b, c;
      t->Triangle(k).Get(a, b, c);
      out.insert(out.end(), {double(a), double(b), double(c)});
    }
  }
  return out;
}

bool every_face_meshed(const TopoDS_Shape& shape) {
  for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) {
    TopLoc_Location location;
    if (BRep_Tool::Triangulation(TopoDS::Face(f.Current()), location).IsNull()) return false;
  }
  return true;
}

bool no_face_meshed(const TopoDS_Shape& shape) {
  for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) {
    TopLoc_Location location;
    if (!BRep_Tool::Triangulation(TopoDS::Face(f.Current()), location).IsNull()) return false;
  }
  return true;
}

TEST(StepChild, TriangulationsFromTheChildAreTheMeshersHere) {
  const std::vector<TopoDS_Shape> here = three_solids(), there = three_solids();
  for (const TopoDS_Shape& s : here) mesh(s);
  for (const TopoDS_Shape& s : there) ASSERT_TRUE(no_face_meshed(s));
  const ChildMeshing outcome = mesh_in_a_child(there, mesh);
  EXPECT_TRUE(outcome.isolated);
  EXPECT_TRUE(outcome.signal.empty());
  for (size_t i = 0; i < here.size(); ++i) {
    EXPECT_TRUE(every_face_meshed(there[i])) << i;
    EXPECT_EQ(triangulations(there[i]), triangulations(here[i])) << i;  // bit for bit
    EXPECT_GT(triangulations(there[i]).size(), 100u) << i;
  }
}

TEST(StepChild, TheMeshersNotesComeBackByShape) {
  const std::vector<TopoDS_Shape> shapes = three_solids();
  const ChildMeshing outcome = mesh_in_a_child(shapes, [&](const TopoDS_Shape& shape) {
    mesh(shape);
    return shape.IsSame(shapes[1]) ? std::string("meshed again") : std::string();
  });
  EXPECT_EQ(outcome.notes, (std::vector<std::pair<size_t, std::string>>{{1, "meshed again"}}));
  for (const TopoDS_Shape& s : shapes) EXPECT_TRUE(every_face_meshed(s));
}

TEST(StepChild, ACrashInTheMesherNamesTheShapeAndKeepsTheEarlierOnes) {
  const std::vector<TopoDS_Shape> shapes = three_solids();
  const ChildMeshing outcome = mesh_in_a_child(shapes, [&](const TopoDS_Shape& shape) {
    if (shape.IsSame(shapes[1])) std::raise(SIGKILL);  // not one a sanitizer turns into an exit
    return mesh(shape);
  });
  EXPECT_TRUE(outcome.isolated);
  EXPECT_EQ(outcome.signal, "Killed");
  ASSERT_TRUE(outcome.crashed_on.has_value());
  EXPECT_EQ(*outcome.crashed_on, 1u);
  EXPECT_TRUE(every_face_meshed(shapes[0]));
  EXPECT_TRUE(no_face_meshed(shapes[2]));
}

TEST(StepChild, AnExceptionInTheChildMeshesTheRestHereAndReachesTheCaller) {
  const std::vector<TopoDS_Shape> shapes = three_solids();
  int here = 0;  // counts the calls in this process only: the child's are in its own memory
  EXPECT_THROW(mesh_in_a_child(shapes,
                               [&](const TopoDS_Shape& shape) {
                                 if (shape.IsSame(shapes[2]) && ++here) throw std::runtime_error("the mesher's own error");
                                 return mesh(shape);
                               }),
               std::runtime_error);
  EXPECT_EQ(here, 1);  // the first two came back from the child
  EXPECT_TRUE(every_face_meshed(shapes[0]));
  EXPECT_TRUE(every_face_meshed(shapes[1]));
}

TEST(StepChild, CrashInAChildSaysWhichSignal) {
  EXPECT_EQ(crash_in_a_child([] { std::raise(SIGKILL); }), std::optional<std::string>("Killed"));
  EXPECT_EQ(crash_in_a_child([] {}), std::nullopt);
  EXPECT_EQ(crash_in_a_child([] { throw std::runtime_error("left to the caller's run"); }), std::nullopt);
}

// The reading's child hands its answer back whole (a megabyte with every byte value), says where it
// was when a signal killed it, and an exception there is no answer, no crash.
TEST(StepChild, AnAnswerComesBackWholeAndACrashSaysItsStage) {
  std::string big(1 << 20, '\0');
  for (size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>(i * 7 + i / 256);
  const ChildAnswer answered = answer_of_a_child([&](const std::function<void(char)>& stage) {
    stage('r');
    return big;
  });
  ASSERT_TRUE(answered.isolated);
  ASSERT_TRUE(answered.text.has_value());
  EXPECT_EQ(*answered.text, big);
  EXPECT_TRUE(answered.signal.empty());
  EXPECT_EQ(answered.last_stage, 'r');
  const ChildAnswer crashed = answer_of_a_child([](const std::function<void(char)>& stage) -> std::string {
    stage('r');
    stage('t');
    std::raise(SIGSEGV);
    return "never";
  });
  EXPECT_FALSE(crashed.text.has_value());
  EXPECT_EQ(crashed.signal, ::strsignal(SIGSEGV));
  EXPECT_EQ(crashed.last_stage, 't');
  const ChildAnswer threw = answer_of_a_child([](const std::function<void(char)>&) -> std::string { throw std::runtime_error("no"); });
  EXPECT_TRUE(threw.isolated);
  EXPECT_FALSE(threw.text.has_value());
  EXPECT_TRUE(threw.signal.empty());
}

}  // namespace
}  // namespace apart
