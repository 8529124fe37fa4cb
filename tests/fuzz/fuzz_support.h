// libFuzzer targets for apart's parsers. A parser may refuse its input with an InputError (that
// is its job); any other exception, a crash, a leak or undefined behaviour is a finding.
#pragma once

#include "core/error.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

namespace apart::fuzz {

// For parsers that read a file: the input written to this process's own scratch file.
inline std::string scratch_file(const uint8_t* data, size_t size, const std::string& extension) {
  std::string path = "/tmp/apart-fuzz-" + std::to_string(::getpid()) + extension;
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

template <typename F>
int refuse_only_with_input_error(F&& parse) {
  try {
    parse();
  } catch (const apart::InputError&) {
  }
  return 0;
}

}  // namespace apart::fuzz
