#include "experiments/result_store.h"

#include "core/error.h"

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace apart {

const nlohmann::json* record_value(const nlohmann::json& r, const std::string& name) {
  if (r.contains(name)) return &r[name];
  if (r.contains("stats") && r["stats"].contains(name)) return &r["stats"][name];
  return nullptr;
}

std::vector<nlohmann::json> read_records(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, 0, "cannot read the result store");
  std::vector<nlohmann::json> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    nlohmann::json record = nlohmann::json::parse(line, nullptr, false);
    if (record.is_discarded() || !record.contains("key")) {
      if (in.eof()) break;  // the last record, cut short by a kill
      throw_input_error(path, number, "not an apart result record");
    }
    out.push_back(std::move(record));
  }
  return out;
}

ResultStore::ResultStore(std::string path, bool fresh) : path_(std::move(path)) {
  std::filesystem::create_directories(std::filesystem::path(path_).parent_path());
  if (fresh) std::filesystem::remove(path_);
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
    if (record.is_discarded() || !record.contains("key")) throw_input_error(path_, 0, "not an apart result store (a line is no record); --fresh starts a new one");
    records_[record["key"].get<std::string>()] = record;
  }
  if (complete < text.size()) std::filesystem::resize_file(path_, complete);  // a record cut short by a kill
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd_ < 0) throw_input_error(path_, 0, "cannot open the result store for writing");
}

ResultStore::~ResultStore() {
  if (fd_ >= 0) ::close(fd_);
}

bool ResultStore::has(const std::string& key) const {
  std::lock_guard lock(mutex_);
  return records_.count(key) > 0;
}

void ResultStore::append(const nlohmann::json& record) {
  std::string line = record.dump() + "\n";
  std::lock_guard lock(mutex_);
  for (size_t written = 0; written < line.size();) {
    ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
    if (n < 0) throw_input_error(path_, 0, "cannot append to the result store");
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd_) != 0) throw_input_error(path_, 0, "cannot flush the result store to disk");
  records_[record["key"].get<std::string>()] = record;
}

}  // namespace apart
