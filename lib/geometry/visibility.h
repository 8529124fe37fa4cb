// Which parts show in orthographic views along the axes (Giri 2019: "the inside part will not be
// found in the projected views and is considered as non-visible part"), decided exactly. A part is
// visible from a view when, over some region of positive area of the view plane, it is the
// frontmost part. The view plane is cut by every projected edge of every convex piece (a
// constrained triangulation with exact intersections); inside one triangle no piece's depth
// interval changes combinatorially, so its centroid decides for the whole triangle.
#pragma once

#include "model/assembly.h"

#include <array>
#include <string>
#include <vector>

namespace apart {

// Views from the x+, x-, y+, y-, z+, z- sides (the viewer on that side, looking back).
constexpr std::array<const char*, 6> kAxisViews = {"x+", "x-", "y+", "y-", "z+", "z-"};

struct AxisVisibility {
  std::vector<std::array<bool, 6>> visible;  // [part][view]
  bool hidden(size_t part) const;            // in none of the six views
};

AxisVisibility axis_visibility(const Assembly& assembly);  // 3D assemblies

}  // namespace apart
