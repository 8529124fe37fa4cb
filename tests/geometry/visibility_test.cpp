// Visibility from the axis views (Giri 2019's visible / non-visible parts): golden on the
// double-acting cylinder, and against an independent check for boxes on random scenes.
#include "geometry/visibility.h"
#include "model/assembly_io.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace apart {
namespace {

TEST(Visibility, CylinderPistonAndGlandAreHidden) {
  Assembly a = load_assembly(test::dataset("giri2019-cylinder/assembly.yaml"));
  AxisVisibility v = axis_visibility(a);
  std::vector<std::string> hidden;
  for (size_t p = 0; p < a.parts.size(); ++p)
    if (v.hidden(p)) hidden.push_back(a.parts[p].name);
  // The piston (the paper's inside part 4) and, in our reconstruction, the gland in its recess.
  EXPECT_EQ(hidden, (std::vector<std::string>{"p4", "p6"}));
  // The circlip shows from below only; the rod from every side.
  EXPECT_EQ(v.visible[6], (std::array<bool, 6>{false, false, false, false, false, true}));
  EXPECT_EQ(v.visible[2], (std::array<bool, 6>{true, true, true, true, true, true}));
}

// Boxes: P shows from the + side of axis k where some cell of the view plane's grid (all boxes'
// coordinates) inside P's projection is covered by no box reaching further along +k.
bool box_visible(const std::vector<std::pair<Vec3, Vec3>>& boxes, size_t p, int axis, bool plus) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  std::set<Rational> us, vs;
  for (const auto& [lo, hi] : boxes) us.insert(lo[u]), us.insert(hi[u]), vs.insert(lo[v]), vs.insert(hi[v]);
  std::vector<Rational> U(us.begin(), us.end()), V(vs.begin(), vs.end());
  const auto& [plo, phi] = boxes[p];
  for (size_t i = 0; i + 1 < U.size(); ++i)
    for (size_t j = 0; j + 1 < V.size(); ++j) {
      Rational cu = (U[i] + U[i + 1]) / 2, cv = (V[j] + V[j + 1]) / 2;
      auto inside = [&](const Vec3& lo, const Vec3& hi) { return lo[u] < cu && cu < hi[u] && lo[v] < cv && cv < hi[v]; };
      if (!inside(plo, phi)) continue;
      bool covered = false;
      for (size_t q = 0; q < boxes.size() && !covered; ++q)
        if (q != p && inside(boxes[q].first, boxes[q].second))
          covered = plus ? boxes[q].second[axis] > phi[axis] : boxes[q].first[axis] < plo[axis];
      if (!covered) return true;
    }
  return false;
}

TEST(Visibility, AgreesWithAGridCheckOnRandomBoxes) {
  std::mt19937 rng(2019);
  size_t checked = 0, hidden = 0;
  for (int trial = 0; trial < 25; ++trial) {
    std::vector<std::pair<Vec3, Vec3>> boxes;
    Assembly a = test::random_boxes(rng, 8, 6, boxes);
    a.source = "random boxes " + std::to_string(trial);
    AxisVisibility v = axis_visibility(a);
    for (size_t p = 0; p < boxes.size(); ++p)
      for (int view = 0; view < 6; ++view) {
        bool expected = box_visible(boxes, p, view / 2, view % 2 == 0);
        ++checked, hidden += !expected;
        EXPECT_EQ(v.visible[p][static_cast<size_t>(view)], expected) << a.source << " part " << p << " view " << kAxisViews[static_cast<size_t>(view)];
      }
  }
  EXPECT_GT(hidden, checked / 20);  // the scenes do hide parts (and show most)
  EXPECT_LT(hidden, checked / 2);
}

}  // namespace
}  // namespace apart
