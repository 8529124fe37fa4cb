// Strict reading of YAML files for apart's own formats (experiment configs, precedence files):
// every complaint names the file and line; unknown keys list the valid ones.
#pragma once

#include "core/error.h"

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

namespace apart {

// Runs a reader of `path`: yaml-cpp's own exceptions (shapes the reader did not foresee, a key
// that is a list, say) become InputErrors with the line, like every other complaint.
template <typename Read>
auto with_yaml_errors(const std::string& path, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const YAML::Exception& e) {
    throw_input_error(path, e.mark.is_null() ? 0 : e.mark.line + 1, "unexpected YAML here: " + e.msg);
  }
}

class StrictYaml {
 public:
  // Loads the file; a missing file or a YAML syntax error is an InputError naming `what`.
  StrictYaml(std::string path, const std::string& what);
  const YAML::Node& root() const { return root_; }
  const std::string& path() const { return path_; }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const;
  void keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& what) const;
  std::string text(const YAML::Node& n, const std::string& what) const;
  double number(const YAML::Node& n, const std::string& what) const;  // finite only
  // By value: callers pass temporaries (root["parts"]) and iterate the result.
  YAML::Node sequence(const YAML::Node& n, const std::string& what) const;
  std::vector<std::string> list(const YAML::Node& n, const std::string& what) const;
  // A file the document names, relative to the working directory; it must exist.
  std::string file(const YAML::Node& n, const std::string& what) const;

 private:
  std::string path_;
  YAML::Node root_;
};

}  // namespace apart
