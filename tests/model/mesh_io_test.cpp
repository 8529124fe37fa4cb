#include "model/mesh_io.h"

#include "support/test_support.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

namespace apart {
namespace {

using test::input_error_of;
using test::write_file;

const char* kTetraOff = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1/3\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

TEST(MeshIo, ReadsOffWithExactCoordinates) {
  TriangleMesh m = read_mesh_file(write_file("t.off", kTetraOff));
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.vertices[3].z, Rational(1, 3));
  EXPECT_EQ(six_signed_volume(m), Rational(1, 3));
}

TEST(MeshIo, WriteOffRoundTripsExactly) {
  TriangleMesh m = read_mesh_file(write_file("t.off", kTetraOff));
  m.vertices[1].x = rational_from_double(0.1);
  std::string path = test::scratch_dir() + "/out.off";
  write_off(m, path);
  EXPECT_EQ(read_mesh_file(path), m);
}

TEST(MeshIo, ReadsObjWithPolygonsAndNegativeIndices) {
  std::string obj =
      "# unit square pyramid\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\nvn 0 0 1\n"
      "f 4 3 2 1\nf 1/1/1 2/2/1 5\nf 2 3 5\nf 3 4 5\nf -2 -5 -1\n";
  TriangleMesh m = read_mesh_file(write_file("p.obj", obj));
  EXPECT_EQ(m.triangles.size(), 6u);
  EXPECT_EQ(six_signed_volume(m), 2);  // volume 1/3
}

TEST(MeshIo, ReadsAsciiAndBinaryStl) {
  std::string ascii = "solid t\n";
  const float tri[4][3][3] = {{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}},
                              {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}},
                              {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                              {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  for (const auto& t : tri) {
    ascii += "facet normal 0 0 0\nouter loop\n";
    for (const auto& v : t) ascii += "vertex " + std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
    ascii += "endloop\nendfacet\n";
  }
  ascii += "endsolid t\n";
  TriangleMesh a = read_mesh_file(write_file("a.stl", ascii));
  EXPECT_EQ(a.vertices.size(), 4u) << "STL triangles share welded vertices";
  EXPECT_EQ(six_signed_volume(a), 1);

  std::string binary(80, ' ');
  uint32_t n = 4;
  binary.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tri) {
    float record[12] = {0};
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k) record[3 + 3 * v + k] = t[v][k];
    binary.append(reinterpret_cast<const char*>(record), sizeof record);
    binary.append(2, '\0');
  }
  TriangleMesh b = read_mesh_file(write_file("b.stl", binary));
  EXPECT_EQ(b, a);
  EXPECT_NE(input_error_of([&] { read_mesh_file(write_file("c.stl", binary.substr(0, 150))); }).find("truncated binary STL"),
            std::string::npos);
}

TEST(MeshIo, ReadsAsciiAndBinaryPly) {
  std::string header = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
  std::string body = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  TriangleMesh a = read_mesh_file(write_file("a.ply", header + body));
  EXPECT_EQ(six_signed_volume(a), 1);

  std::string bin = "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
                    "property double z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
  const double v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  bin.append(reinterpret_cast<const char*>(v), sizeof v);
  const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& t : f) {
    bin.push_back(3);
    bin.append(reinterpret_cast<const char*>(t), sizeof t);
  }
  EXPECT_EQ(read_mesh_file(write_file("b.ply", bin)), a);
}

// ASCII PLY errors name the line of the body they are on; unknown types the header line.
TEST(MeshIo, AsciiPlyErrorsNameTheirLine) {
  std::string header = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
  std::string bad_number = "0 0 0\n1 0 0\n0 1 zero\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  EXPECT_NE(input_error_of([&] { read_mesh_file(write_file("n.ply", header + bad_number)); }).find("n.ply:12: "), std::string::npos)
      << input_error_of([&] { read_mesh_file(write_file("n.ply", header + bad_number)); });
  std::string bad_index = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 -2\n3 1 2 3\n";
  EXPECT_NE(input_error_of([&] { read_mesh_file(write_file("i.ply", header + bad_index)); }).find("i.ply:16: bad face index"),
            std::string::npos);
  std::string truncated = "0 0 0\n1 0 0\n";
  EXPECT_NE(input_error_of([&] { read_mesh_file(write_file("t.ply", header + truncated)); }).find("truncated PLY body"),
            std::string::npos);
  std::string unknown_type = "ply\nformat ascii 1.0\nelement vertex 1\nproperty quaternion x\nend_header\n0\n";
  EXPECT_NE(input_error_of([&] { read_mesh_file(write_file("u.ply", unknown_type)); }).find("u.ply:4: unknown PLY property type 'quaternion'"),
            std::string::npos);
}

TEST(MeshIo, TruncatedObjIsAnError) {
  std::string message = input_error_of([] { read_mesh_file(write_file("broken.obj", "v 0 0 0\nv 1 0 0\nv 0 1")); });
  EXPECT_NE(message.find("broken.obj:3"), std::string::npos) << message;
  EXPECT_NE(message.find("3 coordinates"), std::string::npos) << message;
  message = input_error_of([] { read_mesh_file(write_file("nofaces.obj", "v 0 0 0\nv 1 0 0\n")); });
  EXPECT_NE(message.find("no faces"), std::string::npos) << message;
}

TEST(MeshIo, TruncatedOffIsAnError) {
  std::string message = input_error_of([] { read_mesh_file(write_file("short.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n")); });
  EXPECT_NE(message.find("short.off"), std::string::npos);
  EXPECT_NE(message.find("truncated OFF file: expected 4 vertices, got 2"), std::string::npos) << message;
}

TEST(MeshIo, BadIndicesNumbersAndFormatsAreErrors) {
  EXPECT_NE(input_error_of([] { read_mesh_file(write_file("i.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")); })
                .find("i.off:6: face 0 uses vertex 7 of 3"),
            std::string::npos);
  EXPECT_NE(input_error_of([] { read_mesh_file(write_file("n.off", "OFF\n3 1 0\n0 0 zero\n1 0 0\n0 1 0\n3 0 1 2\n")); })
                .find("n.off:3: not a number: 'zero'"),
            std::string::npos);
  EXPECT_NE(input_error_of([] { read_mesh_file(write_file("m.3ds", "x")); }).find("unknown mesh format"), std::string::npos);
  EXPECT_NE(input_error_of([] { read_mesh_file("/nonexistent/apart/x.off"); }).find("mesh file not found"), std::string::npos);
}

}  // namespace
}  // namespace apart
