#include "datasets/families.h"

#include <algorithm>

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

struct Rect {
  Rational x0, x1, y0, y1;
};

// The slab [x0, x1] x [y0, y1] x [z0, z1] less axis-aligned rectangular holes through it (holes
// inside the slab, not overlapping), as boxes: strips along y cut at every hole's edges, each
// strip split in x around the holes that cross it.
std::vector<std::pair<Vec3, Vec3>> slab_with_holes(const Rect& slab, Rational z0, Rational z1, const std::vector<Rect>& holes) {
  std::vector<Rational> ys{slab.y0, slab.y1};
  for (const Rect& h : holes) ys.push_back(h.y0), ys.push_back(h.y1);
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  std::vector<std::pair<Vec3, Vec3>> boxes;
  for (size_t i = 0; i + 1 < ys.size(); ++i) {
    std::vector<Rect> crossing;
    for (const Rect& h : holes)
      if (h.y0 <= ys[i] && ys[i + 1] <= h.y1) crossing.push_back(h);
    std::sort(crossing.begin(), crossing.end(), [](const Rect& a, const Rect& b) { return a.x0 < b.x0; });
    Rational x = slab.x0;
    for (const Rect& h : crossing) {
      if (x < h.x0) boxes.push_back({{x, ys[i], z0}, {h.x0, ys[i + 1], z1}});
      x = h.x1;
    }
    if (x < slab.x1) boxes.push_back({{x, ys[i], z0}, {slab.x1, ys[i + 1], z1}});
  }
  return boxes;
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

Assembly bolted_plates(int plates, int bolts) {
  // Bolt cells 6 x 6: shank [2, 4]^2, head [1, 5]^2 in its cell; plate z 2..3, base z 0..2 with
  // blind holes z 1..2, heads z 3..4.
  const int cols = (bolts + 1) / 2, rows = bolts > 1 ? 2 : 1, width = 6 * cols, depth = 6 * rows;
  auto shank = [&](int plate, int bolt) {
    const int x = plate * width + 6 * (bolt % cols), y = 6 * (bolt / cols);
    return Rect{x + 2, x + 4, y + 2, y + 4};
  };
  Assembly a;
  std::vector<Rect> all_holes;
  for (int p = 0; p < plates; ++p)
    for (int b = 0; b < bolts; ++b) all_holes.push_back(shank(p, b));
  std::vector<std::pair<Vec3, Vec3>> base_boxes = slab_with_holes({0, plates * width, 0, depth}, 1, 2, all_holes);
  base_boxes.insert(base_boxes.begin(), {{0, 0, 0}, {plates * width, depth, 1}});
  Part base = box_part("base", base_boxes);
  base.fixed = true;
  a.parts.push_back(base);
  for (int p = 0; p < plates; ++p) {
    std::vector<Rect> holes;
    for (int b = 0; b < bolts; ++b) holes.push_back(shank(p, b));
    Part plate = box_part("plate" + std::to_string(p), slab_with_holes({p * width, (p + 1) * width, 0, depth}, 2, 3, holes));
    plate.tool = "gripper";
    a.parts.push_back(plate);
    for (int b = 0; b < bolts; ++b) {
      const Rect s = shank(p, b);
      Part bolt = box_part("bolt" + std::to_string(p) + "_" + std::to_string(b),
                           {{{s.x0, s.y0, 1}, {s.x1, s.y1, 3}}, {{s.x0 - 1, s.y0 - 1, 3}, {s.x1 + 1, s.y1 + 1, 4}}});
      bolt.fastener = "bolt";
      bolt.tool = "hex key";
      a.parts.push_back(bolt);
    }
  }
  return finish(a, "bolted_plates(" + std::to_string(plates) + ", " + std::to_string(bolts) + ")");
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
