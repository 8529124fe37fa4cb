// The one exception type for bad input. Its message always names where the problem is
// (file, line, part) and what it is; the command line prints it and exits non-zero.
#pragma once

#include <stdexcept>
#include <string>

namespace apart {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A limit the user set or can raise (the memory limit) stopped the work before it ran out of
// machine: neither bad input nor a bug. The command line prints it and exits 5.
class LimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "file:line: message" (line omitted when 0).
[[noreturn]] void throw_input_error(const std::string& file, int line, const std::string& message);

}  // namespace apart
