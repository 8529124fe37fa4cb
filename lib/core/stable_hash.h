// 64-bit FNV-1a as 16 hex digits: stable across runs, machines and compilers (std::hash is not).
// It names a config's grid (experiments) and tells a changed input file (a plan's provenance).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace apart {

inline std::string stable_hash(std::string_view text) {
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

}  // namespace apart
