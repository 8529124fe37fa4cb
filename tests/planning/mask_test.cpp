// Mask against a std::set of parts on random operations, small and large sets; and the order and
// hash that keep results of up to 64 parts what they were with machine words.
#include "planning/mask.h"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <vector>

namespace apart {
namespace {

Mask mask_of(const std::set<size_t>& parts) {
  Mask m;
  for (size_t p : parts) m.insert(p);
  return m;
}

std::set<size_t> set_of(const Mask& m) {
  std::set<size_t> out;
  for (size_t p = m.first(); p != Mask::npos; p = m.next(p)) out.insert(p);
  return out;
}

std::set<size_t> random_set(std::mt19937& rng, size_t universe) {
  std::set<size_t> s;
  std::uniform_int_distribution<size_t> part(0, universe - 1);
  const size_t n = std::uniform_int_distribution<size_t>(0, universe / 3)(rng);
  for (size_t i = 0; i < n; ++i) s.insert(part(rng));
  return s;
}

TEST(Mask, AgreesWithASetOfPartsOnRandomOperations) {
  std::mt19937 rng(7);
  for (size_t universe : {5, 63, 64, 65, 130, 1000}) {
    for (int trial = 0; trial < 200; ++trial) {
      const std::set<size_t> a = random_set(rng, universe), b = random_set(rng, universe);
      const Mask ma = mask_of(a), mb = mask_of(b);
      std::set<size_t> both, either, minus;
      std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::inserter(both, both.end()));
      std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::inserter(either, either.end()));
      std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::inserter(minus, minus.end()));
      EXPECT_EQ(set_of(ma & mb), both);
      EXPECT_EQ(set_of(ma | mb), either);
      EXPECT_EQ(set_of(ma - mb), minus);
      // Trailing words are trimmed: equal sets compare and hash equal however they were made.
      EXPECT_EQ(ma & mb, mask_of(both));
      EXPECT_EQ((ma & mb).hash(), mask_of(both).hash());
      EXPECT_EQ(ma - mb, mask_of(minus));
      EXPECT_EQ(ma.intersects(mb), !both.empty());
      EXPECT_EQ(ma.subset_of(mb), minus.empty());
      EXPECT_EQ(ma.count(), a.size());
      EXPECT_EQ(ma.empty(), a.empty());
      EXPECT_EQ(ma.first(), a.empty() ? Mask::npos : *a.begin());
      for (size_t p : {size_t(0), size_t(63), size_t(64), universe - 1}) EXPECT_EQ(ma.has(p), a.count(p) > 0);
      Mask erased = ma;
      for (size_t p : b) erased.erase(p);
      EXPECT_EQ(erased, ma - mb);
    }
  }
  EXPECT_EQ(set_of(Mask::first_n(130)).size(), 130u);
  EXPECT_EQ(Mask::first_n(64).count(), 64u);
  EXPECT_TRUE(Mask::first_n(0).empty());
}

// The words above the first live on the heap: copies, moves and assignments between sets of
// different sizes keep their own parts (the sanitizer run checks that nothing leaks).
TEST(Mask, CopiesMovesAndAssignmentsKeepTheirParts) {
  const Mask big = Mask::first_n(300), small = Mask::from_word(0b101), mid = Mask::single(70) | Mask::single(3);
  Mask a = big;
  EXPECT_EQ(a, big);
  a = small;
  EXPECT_EQ(a, small);
  a = mid;
  EXPECT_EQ(a.count(), 2u);
  a = big;
  Mask& alias = a;
  a = alias;  // self-assignment
  EXPECT_EQ(a.count(), 300u);
  Mask moved = std::move(a);
  EXPECT_EQ(moved, big);
  a = mid;  // a moved-from set can be assigned again
  EXPECT_EQ(a, mid);
  a = std::move(moved);
  EXPECT_EQ(a, big);
  a -= Mask::first_n(299);
  EXPECT_EQ(a, Mask::single(299));
  a.erase(299);
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(a, Mask());
  std::vector<Mask> many(100, big);
  many.resize(1000, mid);
  EXPECT_EQ(many[50], big);
  EXPECT_EQ(many[500], mid);
}

TEST(Mask, OrdersAndHashesSmallSetsAsTheirMachineWords) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 1000; ++trial) {
    const uint64_t x = rng() >> (rng() % 64), y = rng() >> (rng() % 64);
    const Mask a = Mask::from_word(x), b = Mask::from_word(y);
    EXPECT_EQ(a < b, x < y);
    EXPECT_EQ(a == b, x == y);
    EXPECT_EQ(a.hash(), std::hash<uint64_t>()(x));
  }
  // Beyond one word: a set with a higher part is the larger number.
  EXPECT_LT(Mask::first_n(64), Mask::single(64));
  EXPECT_LT(Mask::single(64), Mask::single(64) | Mask::single(0));
  EXPECT_GT(Mask::single(200), Mask::first_n(199));
}

}  // namespace
}  // namespace apart
