#include "core/input_file.h"

#include "core/error.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace apart {

std::string system_reason(int error_number) { return std::strerror(error_number); }

std::string read_input_file(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) throw_input_error(path, 0, what + " not found");
  if (fs::is_directory(status)) throw_input_error(path, 0, what + " is a folder, not a file");
  if (!fs::is_regular_file(status)) throw_input_error(path, 0, what + " is not a regular file");
  uintmax_t size = fs::file_size(path, error);
  if (error) throw_input_error(path, 0, "cannot read the " + what + ": " + error.message());
  if (size > kMaxInputBytes)
    throw_input_error(path, 0, what + " is " + std::to_string(size) + " bytes; apart reads at most " + std::to_string(kMaxInputBytes));
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, 0, "cannot open the " + what + ": " + system_reason(errno ? errno : EACCES));
  std::string text(static_cast<size_t>(size), '\0');
  if (size > 0 && !in.read(text.data(), static_cast<std::streamsize>(size)))
    throw_input_error(path, 0, "cannot read the " + what + ": " + system_reason(errno ? errno : EIO));
  return text;
}

}  // namespace apart
