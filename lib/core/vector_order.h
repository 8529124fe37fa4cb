// A strict order on exact vectors (lexicographic by x, y, z), for ordered sets and maps of
// directions: equal vectors, not equal directions (make them primitive first to merge those).
#pragma once

#include "core/vector.h"

namespace apart {

struct Vec3Less {
  bool operator()(const Vec3& a, const Vec3& b) const {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
  }
};

}  // namespace apart
