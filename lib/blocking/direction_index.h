// Directions (the cells' representatives) in a kd-tree of their unit vectors, so that a narrow
// cone is tested exactly against the cells near it only, not against every cell of the sphere.
// Floating point only chooses the candidates, with a margin (a superset of the directions in
// the cap); membership is decided exactly by the caller.
#pragma once

#include "blocking/direction_cap.h"

#include <array>
#include <cstdint>
#include <vector>

namespace apart {

class DirectionIndex {
 public:
  explicit DirectionIndex(std::vector<std::array<double, 3>> units);
  // Appends every index whose unit vector may lie in `cap` (all of them, ascending, for a
  // whole-sphere cap), in the tree's order: a caller sorts what it keeps of them (fewer).
  void candidates(const Cap& cap, std::vector<uint32_t>& out) const;

 private:
  struct Node {
    std::array<double, 3> lo, hi;  // bounds of the unit vectors below
    uint32_t begin, end;           // their range in order_
    uint32_t left = 0, right = 0;  // children (0: a leaf)
  };
  uint32_t build(uint32_t begin, uint32_t end);
  std::vector<std::array<double, 3>> units_;
  std::vector<uint32_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace apart
