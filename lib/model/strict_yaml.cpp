#include "model/strict_yaml.h"

#include "core/error.h"
#include "core/escape.h"
#include "core/input_file.h"

#include <cmath>
#include <filesystem>

namespace apart {

StrictYaml::StrictYaml(std::string path, const std::string& what) : path_(std::move(path)) {
  const std::string text = read_input_file(path_, what);
  try {
    root_ = YAML::Load(text);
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
  std::set<std::string> seen;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) fail(kv.first, "a key in " + what + " must be a plain name");
    std::string key = kv.first.as<std::string>();
    // YAML forbids it and yaml-cpp would keep the first silently: say so instead.
    if (!seen.insert(key).second) fail(kv.first, "duplicate key '" + key + "' in " + what);
    if (allowed.count(key)) continue;
    std::string valid;
    for (const std::string& k : allowed) valid += (valid.empty() ? "" : ", ") + k;
    fail(kv.first, "unknown key '" + key + "' in " + what + " (valid: " + valid + ")");
  }
}

std::string StrictYaml::text(const YAML::Node& n, const std::string& what) const {
  if (!n.IsScalar()) fail(n, what + " must be a value");
  if (const size_t at = invalid_utf8_at(n.Scalar()); at != std::string::npos)
    fail(n, what + " is not UTF-8 (byte " + std::to_string(at + 1) + " of it)");
  return n.as<std::string>();
}

double StrictYaml::number(const YAML::Node& n, const std::string& what) const {
  double v = 0;
  try {
    if (!n.IsScalar()) fail(n, what + " must be a number");
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(n, what + " must be a number");
  }
  // .nan, .inf and 1e400 parse as doubles but are no values to plan with.
  if (!std::isfinite(v)) fail(n, what + " must be a finite number, got '" + n.as<std::string>() + "'");
  return v;
}

YAML::Node StrictYaml::sequence(const YAML::Node& n, const std::string& what) const {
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
