#include "support/test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace apart::test {

std::string dataset(const std::string& relative) { return std::string(APART_SOURCE_DIR) + "/datasets/" + relative; }

std::string scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir = fs::temp_directory_path() / "apart-tests" / (std::string(info->test_suite_name()) + "." + info->name());
  static std::string last;
  if (last != dir.string()) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    last = dir.string();
  }
  return dir.string();
}

Assembly random_boxes(std::mt19937& rng, size_t count, int span, std::vector<std::pair<Vec3, Vec3>>& boxes) {
  Assembly a;
  boxes.clear();
  std::uniform_int_distribution<int> coord(0, span), size(1, 4);
  while (boxes.size() < count) {
    Vec3 lo{coord(rng), coord(rng), coord(rng)};
    Vec3 hi = lo + Vec3{size(rng), size(rng), size(rng)};
    bool overlap = false;
    for (auto& [l, h] : boxes) {
      bool apart = false;
      for (int k = 0; k < 3; ++k) apart |= hi[k] <= l[k] || h[k] <= lo[k];
      overlap |= !apart;
    }
    if (overlap) continue;
    boxes.push_back({lo, hi});
    Part p;
    p.name = "b" + std::to_string(boxes.size() - 1);
    p.solids.push_back(box_mesh(lo, hi));
    p.convex_pieces = true;
    a.parts.push_back(p);
  }
  place_geometry(a);
  return a;
}

TriangleMesh tetrahedron() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

std::string write_file(const std::string& name, const std::string& content) {
  fs::path path = fs::path(scratch_dir()) / name;
  fs::create_directories(path.parent_path());
  std::ofstream(path) << content;
  return path.string();
}

}  // namespace apart::test
