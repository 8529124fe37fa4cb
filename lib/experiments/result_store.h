// The durable result store of `apart run`: one JSON record per line, appended and flushed to disk
// (fsync) as each run finishes, so a run killed at any moment loses no finished record; a line
// cut short by a kill is dropped on the next open. Records are keyed, so a rerun skips what is
// already there.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace apart {

// The complete records of a store file, in file order, without opening it for writing (a record
// cut short at the end is skipped). Throws InputError for a file that is no store.
std::vector<nlohmann::json> read_records(const std::string& path);

// A record's field by name, looked up in the record and then in its "stats"; null when absent.
const nlohmann::json* record_value(const nlohmann::json& record, const std::string& name);

class ResultStore {
 public:
  // Opens (creating) the store and locks it for this process (flock: a second writer is refused
  // with a message, never allowed to duplicate work); `fresh` empties it first.
  ResultStore(std::string path, bool fresh);
  ~ResultStore();
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;

  bool has(const std::string& key) const;
  const nlohmann::json& get(const std::string& key) const { return records_.at(key); }
  void append(const nlohmann::json& record);  // needs record["key"]; thread-safe
  // Many records in one write and one flush (merge: a flush per record made 5,000 records take
  // 17 s). A crash part-way leaves whole lines only up to the last complete one, like append.
  void append_all(const std::vector<nlohmann::json>& records);
  size_t size() const { return records_.size(); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  std::map<std::string, nlohmann::json> records_;
  mutable std::mutex mutex_;
};

}  // namespace apart
