// The mesh engine's face box trees (geometry/face_box_tree.h) against every pair, one by one.
#include "geometry/face_box_tree.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace apart {
namespace {

std::vector<FaceBox> random_boxes(std::mt19937& rng, size_t count, uint32_t first_face) {
  std::uniform_int_distribution<int> at(0, 40), size(0, 8), height(-20, 20);
  std::vector<FaceBox> boxes;
  for (size_t k = 0; k < count; ++k) {
    FaceBox b{};
    for (int axis = 0; axis < 2; ++axis) b.lo[axis] = at(rng), b.hi[axis] = b.lo[axis] + size(rng);  // some of zero width
    b.bottom = height(rng), b.top = b.bottom + size(rng);
    b.face = first_face + static_cast<uint32_t>(k);
    boxes.push_back(b);
  }
  return boxes;
}

// With a prune that only drops subtree pairs no pair below can pass (every entry face behind
// every exit face), the walk meets exactly the pairs that overlap and pass, each once.
TEST(FaceBoxTree, MeetsEveryOverlappingPairOnceAndPrunesOnlyWhatCannotPass) {
  std::mt19937 rng(36);
  size_t pairs = 0;
  for (int round = 0; round < 60; ++round) {
    const size_t n = 1 + rng() % 70, m = 1 + rng() % 70;
    const std::vector<FaceBox> a = random_boxes(rng, n, 0), b = random_boxes(rng, m, 1000);
    std::set<std::pair<uint32_t, uint32_t>> expected, met;
    for (const FaceBox& x : a)
      for (const FaceBox& y : b)
        if (boxes_overlap(x, y) && x.top >= y.bottom) expected.insert({x.face, y.face});
    const FaceBoxTree entries(a), exits(b);
    size_t visits = 0, passing = 0;
    walk_overlapping_pairs(
        entries, exits, [](const FaceBoxTree::Node& x, const FaceBoxTree::Node& y) { return x.max_top < y.min_bottom; },
        [&](const FaceBox& x, const FaceBox& y) {
          ++visits;
          if (x.top >= y.bottom) met.insert({x.face, y.face}), ++passing;
          return false;
        });
    EXPECT_EQ(met, expected) << "round " << round;
    EXPECT_EQ(passing, expected.size()) << "round " << round;  // none twice
    EXPECT_LE(visits, n * m);
    pairs += expected.size();
  }
  EXPECT_GT(pairs, 500u);
}

TEST(FaceBoxTree, StopsWhenTheVisitSaysSo) {
  std::mt19937 rng(37);
  const FaceBoxTree entries(random_boxes(rng, 200, 0)), exits(random_boxes(rng, 200, 1000));
  size_t visits = 0;
  walk_overlapping_pairs(entries, exits, [](const auto&, const auto&) { return false; }, [&](const FaceBox&, const FaceBox&) { return ++visits == 3; });
  EXPECT_EQ(visits, 3u);
  // Empty trees: nothing to walk.
  walk_overlapping_pairs(FaceBoxTree(), exits, [](const auto&, const auto&) { return false; }, [&](const FaceBox&, const FaceBox&) { return ++visits, false; });
  EXPECT_EQ(visits, 3u);
}

}  // namespace
}  // namespace apart
