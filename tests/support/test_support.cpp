#include "support/test_support.h"

#include "datasets/random_cells.h"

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

Problem random_planning_problem(std::mt19937& rng, ObjectiveKind kind) {
  std::uniform_int_distribution<int> parts_d(3, 8), cells_d(1, 4), coin(0, 99);
  const size_t n = static_cast<size_t>(parts_d(rng)), cells = static_cast<size_t>(cells_d(rng));
  std::vector<std::string> names;
  for (size_t p = 0; p < n; ++p) names.push_back("p" + std::to_string(p));
  std::vector<DirectionCell> cell_list;
  for (size_t c = 0; c < cells; ++c) cell_list.push_back({0, datasets::random_direction(rng)});
  auto table = std::make_shared<BlockingTable>(names, cell_list, false);
  const int density = coin(rng) % 40 + 10;
  for (size_t c = 0; c < cells; ++c)
    for (size_t p = 0; p < n; ++p)
      for (size_t b = 0; b < n; ++b)
        if (b != p && coin(rng) < density) {
          table->add_blocker(p, c, Scope::global, b);
          if (coin(rng) < 50) table->add_blocker(p, c, Scope::local, b);
        }
  Objective o;
  o.kind = kind;
  o.tool_change_penalty = coin(rng) / 100.0;
  o.start_tool = "t0";
  std::vector<std::string> tools;
  std::vector<std::array<double, 3>> points;
  for (size_t p = 0; p < n; ++p) {
    tools.push_back("t" + std::to_string(coin(rng) % 3));
    points.push_back({coin(rng) / 100.0, coin(rng) / 100.0, coin(rng) / 100.0});
  }
  Mask fixed = coin(rng) < 30 ? part_bit(n - 1) : Mask();
  Mask targets;
  if (kind == ObjectiveKind::removals || coin(rng) < 25)
    for (size_t p = 0; p + 1 < n; ++p)
      if (coin(rng) < 30) targets |= part_bit(p);
  return Problem(table, coin(rng) < 80 ? Scope::global : Scope::local, fixed, targets - fixed, o, tools, points);
}

}  // namespace apart::test
