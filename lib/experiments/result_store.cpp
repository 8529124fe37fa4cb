#include "experiments/result_store.h"

#include "core/error.h"
#include "core/input_file.h"

#include <cerrno>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace apart {

const nlohmann::json* record_value(const nlohmann::json& r, const std::string& name) {
  if (r.contains(name)) return &r[name];
  if (r.contains("stats") && r["stats"].contains(name)) return &r["stats"][name];
  return nullptr;
}

std::vector<nlohmann::json> read_records(const std::string& path) {
  std::istringstream in(read_input_file(path, "result store"));
  std::vector<nlohmann::json> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    nlohmann::json record = nlohmann::json::parse(line, nullptr, false);
    if (record.is_discarded() || !record.is_object() || !record.contains("key") || !record["key"].is_string()) {
      if (in.eof()) break;  // the last record, cut short by a kill
      throw_input_error(path, number, "not an apart result record");
    }
    out.push_back(std::move(record));
  }
  return out;
}

ResultStore::ResultStore(std::string path, bool fresh) : path_(std::move(path)) {
  const std::filesystem::path folder = std::filesystem::path(path_).parent_path();
  std::error_code error;
  if (!folder.empty()) std::filesystem::create_directories(folder, error);
  if (error) throw_input_error(path_, 0, "cannot create the folder " + folder.string() + ": " + error.message());
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw_input_error(path_, 0, "cannot open the result store: " + system_reason(errno));
  // One writer at a time: a second `apart run` on this store would do the same work again.
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    int reason = errno;
    ::close(fd_), fd_ = -1;
    if (reason == EWOULDBLOCK)
      throw_input_error(path_, 0, "the result store is in use by another apart process (run or merge); wait for it to finish, or "
                                  "give this run another output");
    throw_input_error(path_, 0, "cannot lock the result store: " + system_reason(reason));
  }
  if (fresh && ::ftruncate(fd_, 0) != 0) throw_input_error(path_, 0, "cannot empty the result store: " + system_reason(errno));
  // Read the finished records; keep the file up to its last complete line.
  std::ifstream in(path_, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t complete = text.rfind('\n');
  complete = complete == std::string::npos ? 0 : complete + 1;
  size_t start = 0;
  for (size_t end; start < complete && (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
    std::string line = text.substr(start, end - start);
    if (line.empty()) continue;
    nlohmann::json record = nlohmann::json::parse(line, nullptr, false);
    if (record.is_discarded() || !record.contains("key") || !record["key"].is_string())
      throw_input_error(path_, 0, "not an apart result store (a line is no record); --fresh starts a new one");
    records_[record["key"].get<std::string>()] = record;
  }
  // A record cut short by a kill.
  if (complete < text.size() && ::ftruncate(fd_, static_cast<off_t>(complete)) != 0)
    throw_input_error(path_, 0, "cannot cut the unfinished record: " + system_reason(errno));
}

ResultStore::~ResultStore() {
  if (fd_ >= 0) ::close(fd_);
}

bool ResultStore::has(const std::string& key) const {
  std::lock_guard lock(mutex_);
  return records_.count(key) > 0;
}

void ResultStore::append(const nlohmann::json& record) { append_all({record}); }

void ResultStore::append_all(const std::vector<nlohmann::json>& records) {
  if (records.empty()) return;
  std::string lines;
  for (const nlohmann::json& record : records) lines += record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  std::lock_guard lock(mutex_);
  for (size_t written = 0; written < lines.size();) {
    ssize_t n = ::write(fd_, lines.data() + written, lines.size() - written);
    if (n < 0) throw_input_error(path_, 0, "cannot append to the result store: " + system_reason(errno));
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd_) != 0) throw_input_error(path_, 0, "cannot flush the result store to disk: " + system_reason(errno));
  for (const nlohmann::json& record : records) records_[record["key"].get<std::string>()] = record;
}

}  // namespace apart
