#include "core/output_file.h"

#include "core/error.h"
#include "core/input_file.h"

#include <cerrno>
#include <fcntl.h>
#include <filesystem>
#include <unistd.h>

namespace apart {
namespace {

// Writes all of TEXT to FD; false with errno set on the first failed call.
bool write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    text.remove_prefix(static_cast<size_t>(n));
  }
  return true;
}

}  // namespace

void make_output_folder(const std::string& dir, const std::string& what) {
  if (dir.empty()) return;
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw_input_error(dir, 0, "cannot create the folder for the " + what + ": " + error.message());
  if (!std::filesystem::is_directory(dir, error)) throw_input_error(dir, 0, "cannot write the " + what + " here: not a folder");
}

void write_output_file(const std::string& path, std::string_view text, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (fs::is_directory(status)) throw_input_error(path, 0, "cannot write the " + what + ": this is a folder");
  const bool in_place = fs::exists(status) && !fs::is_regular_file(status);
  if (!in_place) make_output_folder(fs::path(path).parent_path().string(), what);
  const std::string target = in_place ? path : path + ".part";
  int fd = ::open(target.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw_input_error(path, 0, "cannot write the " + what + ": " + system_reason(errno));
  bool ok = write_all(fd, text) && (in_place || ::fsync(fd) == 0);
  int reason = errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    reason = errno;
  }
  if (ok && !in_place && ::rename(target.c_str(), path.c_str()) != 0) {
    ok = false;
    reason = errno;
  }
  if (!ok) {
    if (!in_place) ::unlink(target.c_str());
    throw_input_error(path, 0, "cannot write the " + what + ": " + system_reason(reason));
  }
}

std::string unsafe_folder_name(std::string_view name) {
  if (name.empty()) return "is empty";
  if (name == "." || name == "..") return "is '" + std::string(name) + "'";
  for (char c : name) {
    if (c == '/' || c == '\\') return std::string("holds a path separator '") + c + "'";
    if (static_cast<unsigned char>(c) < 0x20 || c == '\x7f') return "holds a control character";
  }
  return "";
}

std::string safe_file_name(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (c == '/' || c == '\\' || static_cast<unsigned char>(c) < 0x20 || c == '\x7f') c = '_';
  if (!out.empty() && out[0] == '.') out[0] = '_';
  return out.empty() ? "-" : out;
}

}  // namespace apart
