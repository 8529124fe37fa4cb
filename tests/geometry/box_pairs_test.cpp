// The checks' broad phase (geometry/box_pairs.h): the candidate pairs hold every pair whose exact
// boxes meet, touching included, down to gaps and overlaps far below a double's resolution; and
// check_assembly with it gives exactly what walking every pair gives, on random assemblies.
#include "geometry/box_pairs.h"

#include "geometry/check_assembly.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace apart {
namespace {

bool exact_meet(const Box3& a, const Box3& b) {
  for (int k = 0; k < 3; ++k)
    if (a.max[k] < b.min[k] || b.max[k] < a.min[k]) return false;
  return true;
}

TEST(BoxPairs, EveryPairWhoseExactBoxesMeetIsACandidate) {
  std::mt19937 random(7);
  const Rational tiny(1, mpz_class("1000000000000000000000000000000"));  // 1e-30: no double tells it from 0
  for (int round = 0; round < 40; ++round) {
    std::vector<std::optional<Box3>> boxes;
    std::uniform_int_distribution<int> coordinate(0, 12), size(1, 4), nudge(-1, 1), skip(0, 9);
    for (int i = 0; i < 60; ++i) {
      if (skip(random) == 0) {
        boxes.push_back(std::nullopt);  // a part without solids
        continue;
      }
      Box3 b;
      for (int k = 0; k < 3; ++k) {
        b.min[k] = Rational(coordinate(random)) + nudge(random) * tiny;  // touching, barely apart or barely in
        b.max[k] = b.min[k] + size(random);
      }
      boxes.push_back(b);
    }
    std::vector<std::pair<size_t, size_t>> expected;
    for (size_t i = 0; i < boxes.size(); ++i)
      for (size_t j = i + 1; j < boxes.size(); ++j)
        if (boxes[i] && boxes[j] && exact_meet(*boxes[i], *boxes[j])) expected.emplace_back(i, j);
    const std::vector<std::pair<size_t, size_t>> got = meeting_box_pairs(boxes);
    EXPECT_TRUE(std::is_sorted(got.begin(), got.end()));
    for (const auto& pair : expected) EXPECT_TRUE(std::binary_search(got.begin(), got.end(), pair)) << pair.first << " " << pair.second;
    for (const auto& [i, j] : got) EXPECT_TRUE(i < j && boxes[i] && boxes[j]);
    // Conservative, not wasteful: a candidate's boxes are within a double's rounding of meeting.
    EXPECT_LE(got.size(), expected.size() + expected.size() / 2 + 10);
  }
}

TEST(BoxPairs, TheCheckWithItIsTheCheckOfEveryPair) {
  std::mt19937 random(11);
  std::uniform_int_distribution<int> coordinate(0, 8), size(1, 3);
  for (int round = 0; round < 8; ++round) {
    Assembly a;
    for (int i = 0; i < 25; ++i) {
      Part p;
      p.name = "p" + std::to_string(i);
      Vec3 lo{Rational(coordinate(random)), Rational(coordinate(random)), Rational(coordinate(random))};
      Vec3 hi{lo.x + size(random), lo.y + size(random), lo.z + size(random)};
      p.solids.push_back(box_mesh(lo, hi));
      a.parts.push_back(p);
    }
    place_geometry(a);
    CheckOptions broad, every;
    every.broad_phase = false;
    const AssemblyCheck x = check_assembly(a, broad), y = check_assembly(a, every);
    ASSERT_EQ(x.overlaps.size(), y.overlaps.size()) << round;
    for (size_t k = 0; k < x.overlaps.size(); ++k) {
      EXPECT_EQ(x.overlaps[k].first, y.overlaps[k].first);
      EXPECT_EQ(x.overlaps[k].second, y.overlaps[k].second);
      EXPECT_EQ(x.overlaps[k].measure, y.overlaps[k].measure);
    }
    ASSERT_EQ(x.contacts.size(), y.contacts.size()) << round;
    for (size_t k = 0; k < x.contacts.size(); ++k) {
      EXPECT_EQ(x.contacts[k].first, y.contacts[k].first);
      EXPECT_EQ(x.contacts[k].second, y.contacts[k].second);
      EXPECT_EQ(x.contacts[k].kind, y.contacts[k].kind);
    }
    ASSERT_EQ(x.findings.size(), y.findings.size());
    for (size_t k = 0; k < x.findings.size(); ++k) EXPECT_EQ(x.findings[k].describe(), y.findings[k].describe());
    EXPECT_GT(x.overlaps.size() + x.contacts.size(), 0u) << "the boxes meet somewhere";
  }
}

}  // namespace
}  // namespace apart
