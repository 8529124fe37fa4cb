// Sets of parts for planning, for any number of parts. The searches hash, compare and combine
// them by the billion, so parts 0-63 live in one inline machine word and a set of up to 64 parts
// never allocates; parts from 64 on take further words. One type for every size, no second path.
#pragma once

#include <algorithm>
#include <bit>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace apart {

class Mask {
 public:
  static constexpr size_t npos = static_cast<size_t>(-1);

  Mask() = default;
  Mask(const Mask& other) : low_(other.low_), high_(copy_of(other.high_)) {}
  Mask(Mask&& other) noexcept : low_(other.low_), high_(other.high_) { other.high_ = nullptr; }
  Mask& operator=(const Mask& other) {
    if (this != &other) {
      low_ = other.low_;
      if (high_ && other.high_ && high_[0] == other.high_[0]) std::copy(other.high_, other.high_ + other.high_[0] + 1, high_);
      else release(), high_ = copy_of(other.high_);
    }
    return *this;
  }
  Mask& operator=(Mask&& other) noexcept {
    if (this != &other) release(), low_ = other.low_, high_ = other.high_, other.high_ = nullptr;
    return *this;
  }
  ~Mask() { release(); }

  static Mask single(size_t part) { return Mask().insert(part); }
  static Mask first_n(size_t count);  // {0, ..., count - 1}
  static Mask from_word(uint64_t bits) {  // the parts of the set bits
    Mask m;
    m.low_ = bits;
    return m;
  }

  bool empty() const { return low_ == 0 && !high_; }
  explicit operator bool() const { return !empty(); }
  bool has(size_t part) const { return part < 64 ? (low_ >> part & 1) : (word(part / 64) >> (part % 64) & 1); }
  size_t count() const;
  size_t first() const { return low_ ? static_cast<size_t>(std::countr_zero(low_)) : next(63); }  // npos when empty
  size_t next(size_t after) const;  // the least part above `after`
  bool intersects(const Mask& other) const;
  bool subset_of(const Mask& other) const;

  Mask& insert(size_t part);
  Mask& erase(size_t part);
  Mask& operator|=(const Mask& other);
  Mask& operator&=(const Mask& other);
  Mask& operator-=(const Mask& other);  // set difference
  friend Mask operator|(Mask a, const Mask& b) { return a |= b; }
  friend Mask operator&(Mask a, const Mask& b) { return a &= b; }
  friend Mask operator-(Mask a, const Mask& b) { return a -= b; }

  // The words above the first are kept without trailing zeros (none at all: no block), so equal
  // sets have equal words. The order is that of the sets read as binary numbers: the order
  // machine-word masks had, so maps keyed by masks still iterate as they did.
  friend bool operator==(const Mask& a, const Mask& b) {
    if (a.low_ != b.low_ || a.high_count() != b.high_count()) return false;
    return !a.high_ || std::equal(a.high_ + 1, a.high_ + 1 + a.high_[0], b.high_ + 1);
  }
  friend std::strong_ordering operator<=>(const Mask& a, const Mask& b);

  size_t hash() const;
  size_t word_count() const { return high_ ? 1 + high_count() : (low_ ? 1 : 0); }
  uint64_t word(size_t i) const { return i == 0 ? low_ : i <= high_count() ? high_[i] : 0; }

 private:
  // Parts 0-63 in one inline word: sets of up to 64 parts never allocate. Parts from 64 on in
  // a block only when there are any: high_[0] holds the number of words, high_[i] parts
  // 64 i to 64 i + 63. Sixteen bytes a set, so the searches' tables stay small.
  size_t high_count() const { return high_ ? static_cast<size_t>(high_[0]) : 0; }
  static uint64_t* copy_of(const uint64_t* block) {
    if (!block) return nullptr;
    uint64_t* out = new uint64_t[block[0] + 1];
    std::copy(block, block + block[0] + 1, out);
    return out;
  }
  void release() {
    delete[] high_;
    high_ = nullptr;
  }
  void grow(size_t words) {  // to at least `words` high words, the new ones zero
    if (words <= high_count()) return;
    uint64_t* block = new uint64_t[words + 1]();
    block[0] = words;
    if (high_) std::copy(high_ + 1, high_ + 1 + high_[0], block + 1);
    release();
    high_ = block;
  }
  void trim() {
    size_t n = high_count();
    while (n > 0 && high_[n] == 0) --n;
    if (n == 0) release();
    else high_[0] = n;
  }
  uint64_t low_ = 0;
  uint64_t* high_ = nullptr;
};

inline Mask Mask::first_n(size_t count) {
  Mask m;
  m.low_ = count >= 64 ? ~uint64_t(0) : (uint64_t(1) << count) - 1;
  if (count > 64) {
    const size_t words = (count - 1) / 64;  // high words
    m.grow(words);
    for (size_t i = 1; i <= words; ++i) m.high_[i] = ~uint64_t(0);
    if (count % 64) m.high_[words] = (uint64_t(1) << (count % 64)) - 1;
  }
  return m;
}

inline size_t Mask::count() const {
  size_t n = static_cast<size_t>(std::popcount(low_));
  for (size_t i = 1; i <= high_count(); ++i) n += static_cast<size_t>(std::popcount(high_[i]));
  return n;
}

inline size_t Mask::next(size_t after) const {
  const size_t from = after + 1;  // npos + 1 is 0: from the start
  if (from < 64) {
    const uint64_t w = low_ & (~uint64_t(0) << from);
    if (w) return static_cast<size_t>(std::countr_zero(w));
  }
  for (size_t i = from < 64 ? 1 : from / 64; i <= high_count(); ++i) {
    uint64_t w = high_[i];
    if (from >= 64 && i == from / 64) w &= ~uint64_t(0) << (from % 64);
    if (w) return i * 64 + static_cast<size_t>(std::countr_zero(w));
  }
  return npos;
}

inline bool Mask::intersects(const Mask& other) const {
  if (low_ & other.low_) return true;
  const size_t n = std::min(high_count(), other.high_count());
  for (size_t i = 1; i <= n; ++i)
    if (high_[i] & other.high_[i]) return true;
  return false;
}

inline bool Mask::subset_of(const Mask& other) const {
  if ((low_ & ~other.low_) || high_count() > other.high_count()) return false;
  for (size_t i = 1; i <= high_count(); ++i)
    if (high_[i] & ~other.high_[i]) return false;
  return true;
}

inline Mask& Mask::insert(size_t part) {
  if (part < 64) {
    low_ |= uint64_t(1) << part;
  } else {
    grow(part / 64);
    high_[part / 64] |= uint64_t(1) << (part % 64);
  }
  return *this;
}

inline Mask& Mask::erase(size_t part) {
  if (part < 64) {
    low_ &= ~(uint64_t(1) << part);
  } else if (part / 64 <= high_count()) {
    high_[part / 64] &= ~(uint64_t(1) << (part % 64));
    trim();
  }
  return *this;
}

inline Mask& Mask::operator|=(const Mask& other) {
  low_ |= other.low_;
  if (!other.high_) return *this;
  grow(other.high_count());
  for (size_t i = 1; i <= other.high_count(); ++i) high_[i] |= other.high_[i];
  return *this;
}

inline Mask& Mask::operator&=(const Mask& other) {
  low_ &= other.low_;
  if (!high_) return *this;
  for (size_t i = 1; i <= high_count(); ++i) high_[i] &= other.word(i);
  trim();
  return *this;
}

inline Mask& Mask::operator-=(const Mask& other) {
  low_ &= ~other.low_;
  if (!high_ || !other.high_) return *this;
  const size_t n = std::min(high_count(), other.high_count());
  for (size_t i = 1; i <= n; ++i) high_[i] &= ~other.high_[i];
  trim();
  return *this;
}

inline std::strong_ordering operator<=>(const Mask& a, const Mask& b) {
  if (a.high_count() != b.high_count()) return a.high_count() <=> b.high_count();
  for (size_t i = a.high_count(); i > 0; --i)
    if (a.high_[i] != b.high_[i]) return a.high_[i] <=> b.high_[i];
  return a.low_ <=> b.low_;
}

// A set within one word hashes as std::hash<uint64_t> hashes that word, so hash tables keyed
// by the sets of up to 64 parts iterate (and break ties between equal plans) as they did when
// the sets were machine words.
inline size_t Mask::hash() const {
  size_t h = std::hash<uint64_t>()(low_);
  for (size_t i = 1; i <= high_count(); ++i) h ^= std::hash<uint64_t>()(high_[i]) + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
  return h;
}

}  // namespace apart

// \cond hash (for unordered containers: not part of the API reference)
template <>
struct std::hash<apart::Mask> {
  size_t operator()(const apart::Mask& m) const { return m.hash(); }
};
// \endcond
