#include "pipeline/option_spelling.h"

#include "pipeline/option_schema.h"

namespace apart {
namespace {

// One reference, "key" or "key: value", spelled; nothing when the key is no option's.
std::optional<std::string> spell_one(std::string_view reference, OptionSpelling spelling) {
  const size_t colon = reference.find(": ");
  const std::string key(reference.substr(0, colon));
  const std::string value(colon == std::string_view::npos ? std::string_view() : reference.substr(colon + 2));
  // `strict` is the front ends' own (no defaults fitted to the input), not the pipeline's.
  static const OptionSpec strict{"strict", "--strict", "", "", OptionGroup::input, OptionArity::flag, nullptr};
  const OptionSpec* spec = key == "strict" ? &strict : find_option_by_key(key);
  if (!spec) return std::nullopt;
  const bool flag = spec->arity == OptionArity::flag;
  switch (spelling) {
    case OptionSpelling::config: return "`" + std::string(reference) + "`";
    case OptionSpelling::command_line:
      for (const OptionShorthand& s : pipeline_option_shorthands())
        if (s.key == key && s.value == value) return s.flag;
      if (flag && (value.empty() || value == "true")) return spec->flag;
      if (flag) return spec->flag + "=" + value;  // a flag takes its value joined (CLI11): --subassemblies=false
      return value.empty() ? spec->flag : spec->flag + " " + value;
    case OptionSpelling::python:
      if (flag) return key + "=" + (value.empty() || value == "true" ? "True" : value == "false" ? "False" : value);
      return value.empty() ? key : key + "=" + value;
  }
  return std::nullopt;
}

}  // namespace

std::string spell_options(std::string_view text, OptionSpelling spelling) {
  std::string out;
  out.reserve(text.size());
  size_t at = 0;
  while (at < text.size()) {
    const size_t open = text.find('`', at);
    const size_t close = open == std::string_view::npos ? open : text.find('`', open + 1);
    if (close == std::string_view::npos) break;
    out.append(text.substr(at, open - at));
    const std::optional<std::string> spelled = spell_one(text.substr(open + 1, close - open - 1), spelling);
    // Not an option: the opening backtick stays and the search goes on after it, so a stray one
    // cannot hide the next reference.
    if (!spelled) {
      out += '`';
      at = open + 1;
      continue;
    }
    out += *spelled;
    at = close + 1;
  }
  out.append(text.substr(at));
  return out;
}

}  // namespace apart
