#include "model/strict_yaml.h"

#include "core/error.h"

#include <filesystem>

namespace apart {

StrictYaml::StrictYaml(std::string path, const std::string& what) : path_(std::move(path)) {
  if (!std::filesystem::exists(path_)) throw_input_error(path_, 0, what + " not found");
  try {
    root_ = YAML::LoadFile(path_);
  } catch (const YAML::ParserException& e) {
    throw_input_error(path_, e.mark.line + 1, "YAML syntax error: " + e.msg);
  }
  if (!root_.IsMap()) throw_input_error(path_, 0, what + " must be a YAML mapping");
}

void StrictYaml::fail(const YAML::Node& at, const std::string& what) const {
  throw_input_error(path_, at.Mark().line >= 0 ? at.Mark().line + 1 : 0, what);
}

void StrictYaml::keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& what) const {
  if (!map.IsMap()) fail(map, what + " must be a mapping");
  for (const auto& kv : map) {
    std::string key = kv.first.as<std::string>();
    if (allowed.count(key)) continue;
    std::string valid;
    for (const std::string& k : allowed) valid += (valid.empty() ? "" : ", ") + k;
    fail(kv.first, "unknown key '" + key + "' in " + what + " (valid: " + valid + ")");
  }
}

std::string StrictYaml::text(const YAML::Node& n, const std::string& what) const {
  if (!n.IsScalar()) fail(n, what + " must be a value");
  return n.as<std::string>();
}

double StrictYaml::number(const YAML::Node& n, const std::string& what) const {
  try {
    if (n.IsScalar()) return n.as<double>();
  } catch (const YAML::Exception&) {
  }
  fail(n, what + " must be a number");
}

const YAML::Node& StrictYaml::sequence(const YAML::Node& n, const std::string& what) const {
  if (!n.IsSequence()) fail(n, what + " must be a list");
  return n;
}

std::vector<std::string> StrictYaml::list(const YAML::Node& n, const std::string& what) const {
  std::vector<std::string> out;
  for (const auto& item : sequence(n, what)) out.push_back(text(item, what + " entry"));
  return out;
}

std::string StrictYaml::file(const YAML::Node& n, const std::string& what) const {
  std::string p = text(n, what);
  if (!std::filesystem::exists(p)) fail(n, what + " '" + p + "' not found");
  return p;
}

}  // namespace apart
