#include "model/assembly_io.h"

#include "support/test_support.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace apart {
namespace {

using test::dataset;
using test::input_error_of;
using test::write_file;

const char* kHandDatasets[] = {"box-stack",         "peg-blind-hole",    "peg-through-hole", "screw-two-plates",
                               "l-in-slot",         "interlocked-three", "2d-peg-in-slot",   "2d-interlocked"};

void expect_same_assembly(const Assembly& a, const Assembly& b) {
  EXPECT_EQ(a.dimension, b.dimension);
  EXPECT_EQ(a.units, b.units);
  EXPECT_EQ(a.annotations.size(), b.annotations.size());
  ASSERT_EQ(a.parts.size(), b.parts.size());
  for (size_t i = 0; i < a.parts.size(); ++i) {
    const Part &p = a.parts[i], &q = b.parts[i];
    EXPECT_EQ(p.name, q.name);
    EXPECT_EQ(p.placed_solids, q.placed_solids) << p.name;
    EXPECT_EQ(p.placed_polygons, q.placed_polygons) << p.name;
    EXPECT_EQ(p.placement, q.placement) << p.name;
    EXPECT_EQ(p.convex_pieces, q.convex_pieces);
    EXPECT_EQ(p.tool, q.tool);
    EXPECT_EQ(p.fixed, q.fixed);
    EXPECT_EQ(p.fastener, q.fastener);
  }
  for (size_t k = 0; k < a.annotations.size() && k < b.annotations.size(); ++k) {
    EXPECT_EQ(a.annotations[k].first, b.annotations[k].first);
    EXPECT_EQ(a.annotations[k].second, b.annotations[k].second);
  }
}

TEST(AssemblyIo, EveryHandDatasetRoundTripsExactly) {
  for (const char* name : kHandDatasets) {
    SCOPED_TRACE(name);
    Assembly original = load_assembly(dataset(std::string(name) + "/assembly.yaml"));
    std::string copy = test::scratch_dir() + "/" + name + ".yaml";
    save_assembly(original, copy);
    expect_same_assembly(original, load_assembly(copy));
  }
}

// Issue 34: "x/y-1" and "x_y-1" map to one file-safe stem; each part keeps its own meshes.
TEST(AssemblyIo, PartsWhoseNamesMapToOneFileKeepTheirOwnMeshes) {
  std::string path = write_file("alike.yaml", R"(
units: mm
parts:
  - {name: "x/y-1", box: [[0, 0, 0], [1, 1, 1]]}
  - {name: "x_y-1", box: [[5, 0, 0], [7, 1, 1]]}
  - {name: "x?y-1", box: [[9, 0, 0], [12, 1, 1]]}
)");
  Assembly original = load_assembly(path);
  std::string copy = test::scratch_dir() + "/alike-copy.yaml";
  save_assembly(original, copy);
  expect_same_assembly(original, load_assembly(copy));
}

TEST(AssemblyIo, RationalPlacementsAreExact) {
  std::string path = write_file("placed.yaml", R"(
units: mm
parts:
  - name: a
    box: [[0, 0, 0], [1, 1, 1]]
    placement:
      translation: ["1/3", 0.1, -2]
      rotation: {quaternion: [1, 1, 0, 0]}   # 90 degrees about x, not normalised
  - name: b
    box: [[0, 0, 0], [1, 1, 1]]
    placement:
      rotation: {matrix: [["3/5", "-4/5", 0], ["4/5", "3/5", 0], [0, 0, 1]]}
  - name: c
    box: [[0, 0, 0], [2, 1, 1]]
    placement: {rotation: {axis: z, quarter_turns: 1}}
  - name: d
    box: [[0, 0, 0], [2, 1, 1]]
    placement: {rotation: {axis: z, quarter_turns: -36893488147419103231}}   # -(2^65 - 1): 1 turn mod 4
)");
  Assembly a = load_assembly(path);
  // (1, 1, 1) rotated 90 degrees about x is (1, -1, 1), then translated.
  const auto& corners = a.parts[0].placed_solids[0].vertices;
  EXPECT_NE(std::find(corners.begin(), corners.end(), Vec3{Rational(4, 3), Rational(-9, 10), -1}), corners.end());
  EXPECT_EQ(a.parts[0].placement.translation, (Vec3{Rational(1, 3), Rational(1, 10), -2}));
  const auto& b = a.parts[1].placed_solids[0].vertices;
  EXPECT_NE(std::find(b.begin(), b.end(), Vec3{Rational(3, 5), Rational(4, 5), 0}), b.end());
  const auto& c = a.parts[2].placed_solids[0].vertices;
  EXPECT_NE(std::find(c.begin(), c.end(), Vec3{0, 2, 0}), c.end()) << "x axis turns onto y";
  EXPECT_EQ(a.parts[3].placed_solids[0].vertices, c) << "a turn count past 64 bits is taken mod 4";
  EXPECT_EQ(six_signed_volume(a.parts[1].placed_solids[0]), 6) << "rotations keep volume exactly";
}

TEST(AssemblyIo, UnknownKeyIsAnErrorWithItsLine) {
  std::string path = write_file("unknown.yaml", "units: mm\nparts:\n  - name: a\n    box: [[0,0,0],[1,1,1]]\n    colour: red\n");
  std::string message = input_error_of([&] { load_assembly(path); });
  EXPECT_NE(message.find("unknown.yaml:5: unknown key 'colour' in part"), std::string::npos) << message;
}

TEST(AssemblyIo, UnknownPartInAnnotationIsAnError) {
  std::string path = write_file("annotation.yaml",
                                "units: mm\nparts:\n  - name: a\n    box: [[0,0,0],[1,1,1]]\n"
                                "annotations:\n  - threaded: [a, nut]\n");
  std::string message = input_error_of([&] { load_assembly(path); });
  EXPECT_NE(message.find("annotation.yaml:6: annotation names unknown part 'nut'"), std::string::npos) << message;
}

TEST(AssemblyIo, MissingMeshFileIsAnError) {
  std::string path = write_file("missing.yaml", "units: mm\nparts:\n  - name: a\n    mesh: nowhere.off\n");
  std::string message = input_error_of([&] { load_assembly(path); });
  EXPECT_NE(message.find("missing.yaml:4: mesh file not found"), std::string::npos) << message;
  EXPECT_NE(message.find("nowhere.off"), std::string::npos) << message;
  EXPECT_NE(input_error_of([] { load_assembly("/nonexistent/apart.yaml"); }).find("assembly file not found"),
            std::string::npos);
}

TEST(AssemblyIo, OtherMistakesAreNamed) {
  struct Case {
    const char* text;
    const char* expected;
  } cases[] = {
      {"parts:\n  - name: a\n    box: [[0,0,0],[1,1,1]]\n", "must declare its units"},
      {"units: furlong\nparts:\n  - name: a\n    box: [[0,0,0],[1,1,1]]\n", ":1: unknown units 'furlong'"},
      {"units: mm\nparts:\n  - name: a\n    box: [[0,0,0],[1,1,1]]\n  - name: a\n    box: [[2,0,0],[3,1,1]]\n",
       ":5: duplicate part name 'a'"},
      {"units: mm\nparts:\n  - name: a\n    box: [[0,0,0],[1,1,1]]\n    mesh: x.off\n", "needs exactly one geometry"},
      {"units: mm\nparts:\n  - name: a\n    box: [[0,0,0],[1,1,1]]\n    placement: {rotation: {matrix: [[1,0,0],[0,1,0],[0,0,2]]}}\n",
       "not a rotation"},
      {"units: mm\nparts:\n  - name: a\n    box: [[0,0,0],[1,one,1]]\n", ":4: not a number: 'one'"},
      {"units: mm\nparts:\n  - name: a\n    box: [[1,0,0],[0,1,1]]\n", "box needs min < max"},
      {"units: mm\ndimension: 2\nparts:\n  - name: a\n    box: [[0,0,0],[1,1,1]]\n", "'box' does not fit a 2D assembly"},
      {"units: mm\nparts: [\n", "YAML syntax error"},
      {"units: mm\nrepair: [magic]\nparts:\n  - name: a\n    box: [[0,0,0],[1,1,1]]\n", ":2: unknown repair 'magic'"},
      // Issue 34: three rotations at once were accepted and one of them silently used.
      {"units: mm\nparts:\n  - name: a\n    box: [[0,0,0],[1,1,1]]\n    placement: {rotation: {quaternion: [1,1,0,0], "
       "matrix: [[1,0,0],[0,1,0],[0,0,1]], quarter_turns: 1}}\n",
       ":5: a rotation is one of matrix, quaternion or quarter_turns, not several"},
      {"units: mm\nparts:\n  - name: a\n    box: [[0,0,0],[1,1,1]]\n    placement: {rotation: {matrix: [[1,0,0],[0,1,0],[0,0,1]], axis: x}}\n",
       "axis belongs to quarter_turns"},
  };
  int k = 0;
  for (const auto& c : cases) {
    std::string path = write_file("case" + std::to_string(k++) + ".yaml", c.text);
    std::string message = input_error_of([&] { load_assembly(path); });
    EXPECT_NE(message.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in '" << message << "'";
    EXPECT_NE(message.find(path), std::string::npos) << message;
  }
}

TEST(AssemblyIo, ExcludingPartsDropsTheirAnnotations) {
  Assembly a = load_assembly(dataset("screw-two-plates/assembly.yaml"));
  exclude_parts(a, {"screw"});
  EXPECT_EQ(a.parts.size(), 2u);
  EXPECT_TRUE(a.annotations.empty());
  EXPECT_NE(input_error_of([&] { exclude_parts(a, {"bolt"}); }).find("cannot exclude unknown part 'bolt'"), std::string::npos);
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

// A unit cube as OBJ, shifted by x (one part per file, the layout of public assembly datasets).
std::string cube_obj(int x) {
  std::string v;
  for (int i = 0; i < 8; ++i)
    v += "v " + std::to_string(x + (i & 1)) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string((i >> 2) & 1) + "\n";
  return v + "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
}

TEST(MeshFolder, OnePartPerFileNamedByTheFile) {
  test::write_file("folder/plain/b-right.obj", cube_obj(1));
  std::string dir = std::filesystem::path(test::write_file("folder/plain/a-left.OBJ", cube_obj(0))).parent_path().string();
  test::write_file("folder/plain/notes.txt", "not a mesh");
  Assembly a = load_mesh_folder(dir);
  ASSERT_EQ(a.parts.size(), 2u);
  EXPECT_EQ(a.parts[0].name, "a-left");
  EXPECT_EQ(a.parts[1].name, "b-right");
  EXPECT_EQ(a.units, "mm");
  EXPECT_EQ(six_signed_volume(a.parts[1].placed_solids[0]), 6);
  EXPECT_EQ(bounding_box(a.parts[1].placed_solids[0]).min.x, 1);
}

TEST(MeshFolder, TheSidecarAddsUnitsAnnotationsAndPartKeys) {
  test::write_file("folder/sidecar/screw.obj", cube_obj(1));
  test::write_file("folder/sidecar/plate.obj", cube_obj(0));
  std::string sidecar = test::write_file("folder/sidecar/apart.yaml",
                                         "units: cm\nannotations:\n  - {threaded: [screw, plate]}\n"
                                         "parts:\n  plate: {fixed: true}\n  screw: {tool: hex-key, fastener: screw}\n");
  Assembly a = load_mesh_folder(std::filesystem::path(sidecar).parent_path().string());
  EXPECT_EQ(a.units, "cm");
  ASSERT_EQ(a.parts.size(), 2u);
  EXPECT_TRUE(a.parts[0].fixed);
  EXPECT_EQ(a.parts[1].tool, "hex-key");
  EXPECT_EQ(a.parts[1].fastener, "screw");
  ASSERT_EQ(a.annotations.size(), 1u);
  EXPECT_EQ(a.annotations[0].first, "screw");
}

TEST(MeshFolder, MistakesAreNamed) {
  std::string empty = std::filesystem::path(test::write_file("folder/empty/readme.txt", "")).parent_path().string();
  EXPECT_EQ(input_error_of([&] { load_mesh_folder(empty); }), empty + ": no mesh files (.obj, .stl, .ply, .off) in this folder");
  test::write_file("folder/twice/gear.obj", cube_obj(0));
  std::string twice = std::filesystem::path(test::write_file("folder/twice/gear.stl", "solid x\nendsolid x\n")).parent_path().string();
  EXPECT_EQ(input_error_of([&] { load_mesh_folder(twice); }), twice + ": two mesh files make part 'gear': gear.obj and gear.stl");
  test::write_file("folder/ghost/a.obj", cube_obj(0));
  std::string ghost = test::write_file("folder/ghost/apart.yaml", "units: mm\nparts:\n  a: {fixed: true}\n  b: {tool: x}\n");
  EXPECT_NE(input_error_of([&] { load_mesh_folder(std::filesystem::path(ghost).parent_path().string()); })
                .find("apart.yaml:4: no mesh file for part 'b'"),
            std::string::npos);
  test::write_file("folder/badkey/a.obj", cube_obj(0));
  std::string badkey = test::write_file("folder/badkey/apart.yaml", "units: mm\ncolour: red\n");
  EXPECT_NE(input_error_of([&] { load_mesh_folder(std::filesystem::path(badkey).parent_path().string()); }).find("apart.yaml:2: unknown key 'colour'"),
            std::string::npos);
}

}  // namespace
}  // namespace apart
