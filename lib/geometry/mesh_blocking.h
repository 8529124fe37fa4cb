// The decomposition-free exact blocking test for one direction, straight from the meshes.
//
// Rule (NOTES-GEOMETRY.md, proved in tests/geometry/mesh_blocking_test.cpp): on a generic line
// parallel to d each part occupies disjoint open intervals, and translating part j along d hits
// part i exactly when some interval of i lies ahead of (or touches the front of) some interval of
// j. An interval of i starts on an entry face a of i (outward normal n_a.d < 0), an interval of j
// ends on an exit face b of j (n_b.d > 0). So j is blocked by i along d iff some entry triangle a
// of i and exit triangle b of j have projections along d whose interiors overlap, and the height
// (coordinate along d) of a minus that of b, an affine function on the overlap, is positive
// somewhere in it or zero all over it (coplanar faces in contact). Faces containing d (sliding
// contacts) never witness. Parts made of several solids are their union; nothing needs convexity.
// 2D: the same with polygon edges projected onto a line.
//
// Shares no code with the cone engine, so each checks the other.
#pragma once

#include "model/assembly.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace apart {

// Every part's boundary on integer coordinates (all vertices times one common denominator),
// prepared once and shared by the directions of a set.
class ExactBoundary {
 public:
  explicit ExactBoundary(const Assembly& assembly);
  ~ExactBoundary();

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

// Every pair of parts decided for one direction. Candidate face pairs come from a box
// intersection on their projections (extended along d), so the cost follows the number of
// face pairs that overlap in projection, not the product of face counts.
class DirectionProjection {
 public:
  // `small_integers`: decide on 128-bit integers where all projected coordinates are below 2^16.
  DirectionProjection(const ExactBoundary& boundary, const Vec3& direction, bool small_integers = true);
  DirectionProjection(const Assembly& assembly, const Vec3& direction);

  enum class Relation : uint8_t { free, global, local };  // local implies global
  // How `obstacle` blocks `moving` translating along the direction.
  Relation relation(size_t obstacle, size_t moving) const;

  // The pairs that block, (obstacle, moving) in order: the rest are free. Held sparse, so a
  // projection of 10^4 parts costs its contacts and near pairs, not the square of the parts.
  struct Blocking {
    uint32_t obstacle, moving;
    Relation relation;
  };
  const std::vector<Blocking>& blocking_pairs() const { return blocking_; }

  // Whether `moving` translating along the direction collides with `obstacle` (global blocking).
  bool blocks(size_t obstacle, size_t moving) const;
  // Whether it collides at once (local blocking): a witness pair with zero height difference at
  // some point of the overlap, i.e. the parts touch there.
  bool blocks_locally(size_t obstacle, size_t moving) const;

  // Face pairs examined, how many were decided on 128-bit integers (all, where every projected
  // coordinate is below 2^16), and how many on GMP integers after the interval filter failed.
  size_t witness_tests() const { return tests_; }
  size_t small_integer_tests() const { return small_; }
  size_t exact_tests() const { return exact_; }

 private:
  size_t parts_;
  std::vector<Blocking> blocking_;
  size_t tests_ = 0, small_ = 0, exact_ = 0;
};

}  // namespace apart
