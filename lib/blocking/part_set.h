// Sets of parts as bitsets (any number of parts): the currency of every blocking query.
#pragma once

#include <boost/dynamic_bitset.hpp>

#include <string>
#include <vector>

namespace apart {

using PartSet = boost::dynamic_bitset<>;

inline PartSet all_parts(size_t count) { return PartSet(count).set(); }
inline PartSet single_part(size_t count, size_t part) { return PartSet(count).set(part); }
std::string to_string(const PartSet& set, const std::vector<std::string>& names);  // "{a, b}"

}  // namespace apart
