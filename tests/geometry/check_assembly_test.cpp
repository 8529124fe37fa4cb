#include "geometry/check_assembly.h"

#include "model/assembly_io.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace apart {
namespace {

using test::dataset;
using test::write_file;

struct ExpectedContact {
  const char *a, *b;
  ContactKind kind;
  double measure;
};

// Contacts derived by hand from the dataset notes (areas in mm^2, lengths in mm).
void expect_contacts(const std::string& name, const std::vector<ExpectedContact>& expected) {
  SCOPED_TRACE(name);
  Assembly a = load_assembly(dataset(name + "/assembly.yaml"));
  AssemblyCheck check = check_assembly(a);
  EXPECT_TRUE(check.valid()) << (check.findings.empty() ? "" : check.findings.front().describe());
  ASSERT_EQ(check.contacts.size(), expected.size());
  for (const ExpectedContact& e : expected) {
    auto found = std::find_if(check.contacts.begin(), check.contacts.end(), [&](const Contact& c) {
      return a.parts[c.first].name == e.a && a.parts[c.second].name == e.b;
    });
    ASSERT_NE(found, check.contacts.end()) << e.a << " - " << e.b;
    EXPECT_EQ(found->kind, e.kind) << e.a << " - " << e.b;
    EXPECT_NEAR(found->measure, e.measure, 1e-9 * std::max(1.0, e.measure)) << e.a << " - " << e.b;
  }
}

TEST(CheckAssembly, HandDatasetsAreValidWithHandDerivedContacts) {
  const auto face = ContactKind::face;
  expect_contacts("box-stack", {{"base", "bottom", face, 900}, {"bottom", "middle", face, 400}, {"middle", "top", face, 100}});
  expect_contacts("peg-blind-hole", {{"block", "peg", face, 100 + 4 * 200}});
  expect_contacts("peg-through-hole", {{"block", "peg", face, 4 * 200}});
  expect_contacts("screw-two-plates", {{"bottom_plate", "top_plate", face, 1600 - 100},
                                       {"bottom_plate", "screw", face, 4 * 100},
                                       {"top_plate", "screw", face, 4 * 100 + 400 - 100}});
  expect_contacts("l-in-slot", {{"channel", "l_part", face, 400 + 2 * 400 + 100 + 2 * 100 + 100}});
  expect_contacts("interlocked-three", {{"cup", "core", face, 900 + 4 * 600},
                                        {"cup", "lid", face, 4 * 300 + 900 - 400},
                                        {"core", "lid", face, 900}});
  expect_contacts("2d-peg-in-slot", {{"slot", "peg", face, 10 + 20 + 20}});
  expect_contacts("2d-interlocked", {{"channel", "anchor", face, 4 + 4 + 4 + 1 + 1 + 2 + 2}});
}

Assembly two_boxes(const std::string& second_box) {
  return load_assembly(write_file("boxes.yaml", "units: mm\nparts:\n  - name: a\n    box: [[0, 0, 0], [2, 2, 2]]\n"
                                                "  - name: b\n    box: " + second_box + "\n"));
}

TEST(CheckAssembly, OverlapIsAnErrorWithExactVolume) {
  AssemblyCheck check = check_assembly(two_boxes("[[1, 1, 1], [3, 3, \"7/3\"]]"));
  ASSERT_EQ(check.overlaps.size(), 1u);
  EXPECT_EQ(check.overlaps[0].measure, Rational(1));  // the unit cube [1,2]^3
  ASSERT_EQ(check.findings.size(), 1u);
  EXPECT_EQ(check.findings[0].defect, Defect::overlap);
  EXPECT_NE(check.findings[0].describe().find("overlaps 'b', volume 1 mm^3"), std::string::npos) << check.findings[0].describe();
  EXPECT_TRUE(check.contacts.empty());
}

TEST(CheckAssembly, NestedSolidOverlapsByItsVolume) {
  AssemblyCheck check = check_assembly(two_boxes("[[\"1/2\", \"1/2\", \"1/2\"], [1, 1, 1]]"));
  ASSERT_EQ(check.overlaps.size(), 1u);
  EXPECT_EQ(check.overlaps[0].measure, Rational(1, 8));
}

TEST(CheckAssembly, TouchingIsDecidedExactly) {
  struct Case {
    const char* box;
    ContactKind kind;
    double measure;
  } cases[] = {
      {"[[2, 0, 0], [3, 2, 2]]", ContactKind::face, 4},        // shares the face x = 2
      {"[[2, 1, 0], [3, 3, 2]]", ContactKind::face, 2},        // half of it
      {"[[2, 2, 0], [3, 3, 2]]", ContactKind::edge, 2},        // shares the edge x = y = 2
      {"[[2, 2, 2], [3, 3, 3]]", ContactKind::point, 0},       // shares the corner
      {"[[2, 0, 0], [3, 2, \"1/1000000000000\"]]", ContactKind::face, 2e-12},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.box);
    AssemblyCheck check = check_assembly(two_boxes(c.box));
    EXPECT_TRUE(check.valid());
    ASSERT_EQ(check.contacts.size(), 1u);
    EXPECT_EQ(check.contacts[0].kind, c.kind);
    EXPECT_NEAR(check.contacts[0].measure, c.measure, 1e-9 * std::max(1.0, c.measure));
  }
  // A gap of 10^-30 is not a contact.
  AssemblyCheck apart_check = check_assembly(two_boxes("[[\"2.000000000000000000000000000001\", 0, 0], [3, 2, 2]]"));
  EXPECT_TRUE(apart_check.valid());
  EXPECT_TRUE(apart_check.contacts.empty());
  // Overlapping by 10^-30 is an overlap.
  AssemblyCheck overlap = check_assembly(two_boxes("[[\"1.999999999999999999999999999999\", 0, 0], [3, 2, 2]]"));
  ASSERT_EQ(overlap.overlaps.size(), 1u);
  EXPECT_EQ(overlap.overlaps[0].measure, Rational(4) / mpz_class("1000000000000000000000000000000"));
}

// Issue 34: two solids of one part that interpenetrate were not checked (the part's volume, which
// picks the base, counts the overlap twice). Listed with the exact volume, not a defect: blocking
// takes the union, and real CAD parts are often overlapping bodies (the starter motor's shaft).
TEST(CheckAssembly, SolidsOfOnePartThatOverlapAreListedWithTheExactVolume) {
  auto load = [](const std::string& second) {
    return load_assembly(write_file("bodies.yaml", "units: mm\nparts:\n  - name: pin\n    box: [[5, 0, 0], [6, 1, 1]]\n"
                                                   "  - name: bracket\n    solids:\n"
                                                   "      - {box: [[0, 0, 0], [2, 2, 2]]}\n      - {box: " + second + "}\n"));
  };
  AssemblyCheck overlapping = check_assembly(load("[[1, 0, 0], [3, 2, \"1/2\"]]"));
  EXPECT_TRUE(overlapping.valid());
  ASSERT_EQ(overlapping.solids_overlaps.size(), 1u);
  EXPECT_EQ(overlapping.solids_overlaps[0].part, 1u);
  EXPECT_EQ(overlapping.solids_overlaps[0].first, 0u);
  EXPECT_EQ(overlapping.solids_overlaps[0].second, 1u);
  EXPECT_EQ(overlapping.solids_overlaps[0].measure, 1) << "[1, 2] x [0, 2] x [0, 1/2]";
  EXPECT_TRUE(overlapping.overlaps.empty()) << "no part pair overlaps";
  EXPECT_TRUE(check_assembly(load("[[2, 0, 0], [3, 2, 2]]")).solids_overlaps.empty()) << "bodies sharing a face";
  CheckOptions plan_check;
  plan_check.within_parts = false;
  EXPECT_TRUE(check_assembly(load("[[1, 0, 0], [3, 2, \"1/2\"]]"), plan_check).solids_overlaps.empty());
  // The same in 2D, by area.
  Assembly flat = load_assembly(write_file("bodies2.yaml", "units: mm\ndimension: 2\nparts:\n  - name: a\n    polygons:\n"
                                                          "      - [[0, 0], [2, 0], [2, 2], [0, 2]]\n      - [[1, 1], [3, 1], [3, 3], [1, 3]]\n"));
  AssemblyCheck check2 = check_assembly(flat);
  ASSERT_EQ(check2.solids_overlaps.size(), 1u);
  EXPECT_EQ(check2.solids_overlaps[0].measure, 1);
}

TEST(CheckAssembly, SelfIntersectingSolidIsReported) {
  // One mesh made of two tetrahedra that pass through each other: closed, manifold, outward,
  // but its faces cross.
  std::string off =
      "OFF\n8 8 0\n0 0 0\n2 0 0\n0 2 0\n0 0 2\n1 1 1\n-1 1 1\n1 -1 1\n1 1 -1\n"
      "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"
      "3 4 5 6\n3 4 6 7\n3 4 7 5\n3 5 7 6\n";
  write_file("twisted.off", off);
  Assembly a = load_assembly(write_file("self.yaml", "units: mm\nparts:\n  - name: knot\n    mesh: twisted.off\n"));
  AssemblyCheck check = check_assembly(a);
  ASSERT_FALSE(check.findings.empty());
  EXPECT_EQ(check.findings[0].defect, Defect::self_intersection) << check.findings[0].describe();
  EXPECT_EQ(check.findings[0].part, "knot");
}

TEST(CheckAssembly, TwoDimensionalOverlapAndPointContact) {
  auto load2 = [](const std::string& polygon) {
    return load_assembly(write_file("flat.yaml", "units: mm\ndimension: 2\nparts:\n  - name: a\n    rectangle: [[0, 0], [2, 2]]\n"
                                                 "  - name: b\n    polygon: " + polygon + "\n"));
  };
  AssemblyCheck overlap = check_assembly(load2("[[1, 1], [3, 1], [3, 3]]"));
  ASSERT_EQ(overlap.overlaps.size(), 1u);
  EXPECT_EQ(overlap.overlaps[0].measure, Rational(1, 2));
  AssemblyCheck point = check_assembly(load2("[[2, 2], [3, 2], [3, 3]]"));
  EXPECT_TRUE(point.valid());
  ASSERT_EQ(point.contacts.size(), 1u);
  EXPECT_EQ(point.contacts[0].kind, ContactKind::point);
  AssemblyCheck clockwise = check_assembly(load2("[[3, 3], [3, 2], [2, 2]]"));
  ASSERT_EQ(clockwise.findings.size(), 1u);
  EXPECT_EQ(clockwise.findings[0].defect, Defect::clockwise_polygon);
}

// The two parts of a threaded annotation may interfere (the thread): listed as intended, no defect.
TEST(CheckAssembly, AThreadedPairsInterferenceIsIntended) {
  const std::string parts = R"(units: mm
parts:
  - {name: block, box: [[0, 0, 0], [10, 10, 10]]}
  - {name: screw, box: [[4, 4, 8], [6, 6, 14]]}
)";
  Assembly plain = load_assembly(test::write_file("thread-plain.yaml", parts));
  AssemblyCheck defect = check_assembly(plain);
  ASSERT_EQ(defect.overlaps.size(), 1u);
  EXPECT_FALSE(defect.overlaps[0].intended);
  EXPECT_FALSE(defect.valid());
  Assembly threaded = load_assembly(test::write_file("thread-annotated.yaml", parts + "annotations:\n  - threaded: [screw, block]\n"));
  AssemblyCheck meant = check_assembly(threaded);
  ASSERT_EQ(meant.overlaps.size(), 1u);
  EXPECT_TRUE(meant.overlaps[0].intended);
  EXPECT_EQ(meant.overlaps[0].measure, Rational(8));
  EXPECT_TRUE(meant.valid());
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

// The memo keeps each distinct mesh once and a pair by its two meshes, in order: an equal mesh
// that is another object finds the pair, a mesh one coordinate apart or the pair reversed does
// not, and a pair added again takes the newer answer.
TEST(OverlapMemo, FindsAPairByItsMeshesExactlyAndInOrder) {
  OverlapMemo memo;
  const TriangleMesh a = box_mesh({0, 0, 0}, {1, 1, 1}), b = box_mesh({1, 0, 0}, {2, 1, 1}), c = box_mesh({0, 1, 0}, {1, 2, 1});
  memo.add(a, b, Rational(0), "");
  memo.add(a, c, Rational(1, 3), "near c");
  const TriangleMesh a_again = box_mesh({0, 0, 0}, {1, 1, 1});
  ASSERT_TRUE(memo.find(a_again, b));
  EXPECT_EQ(memo.find(a_again, b)->first, Rational(0));
  EXPECT_EQ(*memo.find(a, c), std::make_pair(Rational(1, 3), std::string("near c")));
  EXPECT_FALSE(memo.find(b, a));
  EXPECT_FALSE(memo.find(b, c));
  TriangleMesh moved = b;
  moved.vertices[0].x += Rational(1, 1000000000);
  EXPECT_FALSE(memo.find(a, moved));
  memo.add(a, c, Rational(2), "again");
  EXPECT_EQ(memo.find(a, c)->first, Rational(2));
}

}  // namespace
}  // namespace apart
