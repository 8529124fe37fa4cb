// The broad phase of the checks (issue 37): which part pairs' bounding boxes may meet, found by
// CGAL's box intersection (a sweep and segment tree, O(n log^d n + k)) instead of walking all
// n (n - 1) / 2 pairs: on a grid of 10,648 boxes that walk was 56 million pairs and 1.2 GB.
// Conservative: each exact box is widened to the nearest doubles outward, closed boxes (touching
// counts), so every pair whose exact boxes meet is among the candidates; the exact tests decide.
#pragma once

#include "model/mesh.h"

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace apart {

// Pairs (i, j), i < j, sorted, of the boxes present that may meet.
std::vector<std::pair<size_t, size_t>> meeting_box_pairs(const std::vector<std::optional<Box3>>& boxes);

}  // namespace apart
