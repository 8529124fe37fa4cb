#include "datasets/families.h"

namespace apart::datasets {
namespace {

Part box_part(const std::string& name, const std::vector<std::pair<Vec3, Vec3>>& boxes) {
  Part part;
  part.name = name;
  part.convex_pieces = true;
  for (const auto& [lo, hi] : boxes) part.solids.push_back(box_mesh(lo, hi));
  return part;
}

Assembly finish(Assembly a, const std::string& name) {
  a.source = name;
  place_geometry(a);
  return a;
}

}  // namespace

Assembly cube_grid(int k) {
  Assembly a;
  for (int x = 0; x < k; ++x)
    for (int y = 0; y < k; ++y)
      for (int z = 0; z < k; ++z)
        a.parts.push_back(box_part("c" + std::to_string(x) + "_" + std::to_string(y) + "_" + std::to_string(z),
                                   {{{x, y, z}, {x + 1, y + 1, z + 1}}}));
  return finish(a, "cube_grid(" + std::to_string(k) + ")");
}

Assembly plate_stack(int n) {
  // Plates (4n + 4) x 6 x 1 at heights 1..n on a fixed base at height 0, all drilled with n square
  // 2 x 2 holes in a row; bolt i has its shank in hole i through every plate into the base and a
  // 4 x 4 head on the top plate.
  Assembly a;
  const int length = 4 * n + 4;
  auto plate = [&](const std::string& name, int z) {
    std::vector<std::pair<Vec3, Vec3>> boxes = {{{0, 0, z}, {length, 2, z + 1}}, {{0, 4, z}, {length, 6, z + 1}}};
    int x = 0;
    for (int i = 0; i < n; ++i) {
      boxes.push_back({{x, 2, z}, {4 * i + 2, 4, z + 1}});
      x = 4 * i + 4;
    }
    boxes.push_back({{x, 2, z}, {length, 4, z + 1}});
    return box_part(name, boxes);
  };
  Part base = plate("base", 0);
  base.fixed = true;
  a.parts.push_back(base);
  for (int p = 0; p < n; ++p) a.parts.push_back(plate("plate" + std::to_string(p), p + 1));
  for (int i = 0; i < n; ++i) {
    Part bolt = box_part("bolt" + std::to_string(i),
                         {{{4 * i + 2, 2, 0}, {4 * i + 4, 4, n + 1}}, {{4 * i + 1, 1, n + 1}, {4 * i + 5, 5, n + 2}}});
    bolt.fastener = "bolt";
    a.parts.push_back(bolt);
  }
  return finish(a, "plate_stack(" + std::to_string(n) + ")");
}

Assembly woodpile(int n, int length) {
  Assembly a;
  for (int s = 0; s < n; ++s) {
    int layer = s / 3, slot = s % 3;
    std::vector<std::pair<Vec3, Vec3>> boxes;
    for (int k = 0; k < length; ++k) {
      // Sticks are 1 x 1 in section at positions 1, 3, 5 across; layers alternate axes.
      Vec3 lo = layer % 2 == 0 ? Vec3{k, 2 * slot, layer} : Vec3{2 * slot, k, layer};
      boxes.push_back({lo, {lo.x + 1, lo.y + 1, lo.z + 1}});
    }
    a.parts.push_back(box_part("stick" + std::to_string(s), boxes));
  }
  return finish(a, "woodpile(" + std::to_string(n) + ")");
}

Assembly log_cabin(int n, int length) {
  Assembly a;
  const int layers = (n + 2) / 3;
  for (int s = 0; s < n; ++s) {
    int layer = s / 3, slot = 2 * (s % 3) + 1;
    const Rational bottom = Rational(layer, 2), half = Rational(1, 2);
    std::vector<std::pair<Vec3, Vec3>> boxes;
    for (int k = 0; k < length; ++k) {
      // Crossings at odd cells: the overlap with the layer above belongs to that layer.
      bool crossing = k % 2 == 1 && k <= 5 && layer + 1 < layers;
      Rational top = bottom + (crossing ? half : Rational(1));
      Vec3 lo = layer % 2 == 0 ? Vec3{k, slot, bottom} : Vec3{slot, k, bottom};
      Vec3 hi = layer % 2 == 0 ? Vec3{k + 1, slot + 1, top} : Vec3{slot + 1, k + 1, top};
      boxes.push_back({lo, hi});
    }
    a.parts.push_back(box_part("stick" + std::to_string(s), boxes));
  }
  return finish(a, "log_cabin(" + std::to_string(n) + ")");
}

}  // namespace apart::datasets
