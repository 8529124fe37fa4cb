// Which parts can leave together along one cell (Wilson's method), written once for every set
// type: precedence reads it over PartSet (precedence/graphs.h), planning over its Mask
// (planning/problem.h). A part moving along the cell drags what blocks it; its reach set, the
// closure under "is blocked by", can translate away as a whole, and the minimal sets that can
// are minimal reach sets. (blocking/separation.h finds a sink component with Boost instead: the
// certificate's separate path.)
//
// A set type gives SetOps<Set>: first(s) and next(s, p) (npos at the end), empty(s),
// subset(a, b) and none_like(s), the empty set of s's size.
#pragma once

#include "blocking/part_set.h"

#include <algorithm>
#include <vector>

namespace apart {

template <class Set>
struct SetOps;

template <>
struct SetOps<PartSet> {
  static constexpr size_t npos = PartSet::npos;
  static size_t first(const PartSet& s) { return s.find_first(); }
  static size_t next(const PartSet& s, size_t p) { return s.find_next(p); }
  static bool empty(const PartSet& s) { return s.none(); }
  static bool subset(const PartSet& a, const PartSet& b) { return a.is_subset_of(b); }
  static PartSet none_like(const PartSet& s) { return PartSet(s.size()); }
};

// The reach set of the one part in `start`: `blockers_within(q)` gives the parts that block q
// along the cell among those still there.
template <class Set, class BlockersWithin>
Set reach_set(const Set& start, const BlockersWithin& blockers_within) {
  using Ops = SetOps<Set>;
  Set reach = start, frontier = start;
  while (!Ops::empty(frontier)) {
    Set next = Ops::none_like(reach);
    for (size_t q = Ops::first(frontier); q != Ops::npos; q = Ops::next(frontier, q)) next |= blockers_within(q);
    frontier = next - reach;
    reach |= next;
  }
  return reach;
}

// The positions in `sets` of those that hold no other of them (a set holding another is that
// one's step and then the rest's), in order.
template <class Set>
std::vector<size_t> minimal_set_indices(const std::vector<Set>& sets) {
  std::vector<size_t> minimal;
  for (size_t i = 0; i < sets.size(); ++i)
    if (std::none_of(sets.begin(), sets.end(), [&](const Set& t) { return t != sets[i] && SetOps<Set>::subset(t, sets[i]); }))
      minimal.push_back(i);
  return minimal;
}

}  // namespace apart
