// Reading an input file whole, with the checks every reader needs and the limits apart documents:
// the file must exist and be a regular file (not a folder, not /proc/self/mem), at most
// kMaxInputBytes long; a read error says the system's reason. Errors are InputErrors naming
// the file and `what` it is ("assembly file", "mesh file", ...).
#pragma once

#include <cstddef>
#include <string>

namespace apart {

inline constexpr size_t kMaxInputBytes = size_t(1) << 31;  // 2 GiB

std::string read_input_file(const std::string& path, const std::string& what);

// The system's reason for the last failed call ("No space left on device"), for messages.
std::string system_reason(int error_number);

}  // namespace apart
