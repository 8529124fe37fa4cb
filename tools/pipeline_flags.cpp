#include "pipeline_flags.h"

#include <CLI/CLI.hpp>

#include <algorithm>

namespace apart::cli {

PipelineFlags::PipelineFlags(CLI::App& command, const std::vector<OptionGroup>& groups, bool input_file, bool precedence_file) {
  if (input_file)
    command.add_option("file", path_, std::string("assembly file (.yaml), STEP assembly (.step, .stp), folder of mesh files") +
                                          (precedence_file ? " or precedence file" : ""))->required();
  auto wanted = [&](OptionGroup g) { return std::find(groups.begin(), groups.end(), g) != groups.end(); };
  for (const OptionSpec& spec : pipeline_option_schema()) {
    if (spec.flag.empty() || !wanted(spec.group)) continue;
    Bound& b = bound_.emplace_back(Bound{&spec, {}, false, nullptr});
    switch (spec.arity) {
      case OptionArity::flag:
        b.option = command.add_flag(spec.flag, b.on, spec.help);
        break;
      case OptionArity::value:
        b.values.resize(1);
        b.option = command.add_option(spec.flag, b.values.front(), spec.help)->type_name(spec.value_name);
        break;
      case OptionArity::list:
      case OptionArity::pairs:
        b.option = command.add_option(spec.flag, b.values, spec.help)->delimiter(',')->type_name(spec.value_name);
        break;
    }
  }
  for (const OptionShorthand& s : pipeline_option_shorthands()) {
    auto target = std::find_if(bound_.begin(), bound_.end(), [&](const Bound& b) { return b.spec->key == s.key; });
    if (target == bound_.end()) continue;
    Shorthand& h = shorthands_.emplace_back(Shorthand{&s, false, nullptr});
    h.option = command.add_flag(s.flag, h.on, s.help);
    // One spelling of one option at a time: --axes, --cube, --cad-directions, --directions.
    h.option->excludes(target->option);
    for (Shorthand& other : shorthands_)
      if (&other != &h && other.shorthand->key == s.key) h.option->excludes(other.option);
  }
}

bool PipelineFlags::given(const std::string& key) const {
  for (const Bound& b : bound_)
    if (b.spec->key == key && b.option->count() > 0) return true;
  for (const Shorthand& h : shorthands_)
    if (h.shorthand->key == key && h.on) return true;
  return false;
}

std::vector<std::pair<std::string, std::vector<std::string>>> PipelineFlags::given_values() const {
  std::vector<std::pair<std::string, std::vector<std::string>>> out;
  for (const Bound& b : bound_) {
    std::vector<std::string> values;
    for (const Shorthand& h : shorthands_)
      if (h.on && h.shorthand->key == b.spec->key) values = {h.shorthand->value};
    // A switch as CLI11 read it: "--connected=0" and "--subassemblies=false" turn it off (they were read as on).
    if (b.option->count() > 0) values = b.spec->arity == OptionArity::flag ? std::vector<std::string>{b.on ? "true" : "false"} : b.values;
    if (!values.empty()) out.emplace_back(b.spec->key, std::move(values));
  }
  return out;
}

PipelineOptions PipelineFlags::options(PipelineOptions o) const {
  if (!path_.empty()) o.input.path = path_;
  for (const auto& [key, values] : given_values()) find_option_by_key(key)->apply(o, values, find_option_by_key(key)->flag);
  return o;
}

PipelineOptions PipelineFlags::options_with_input_defaults(bool strict, bool planning, const Reporter& report,
                                                          std::vector<InputDefault>* taken, bool keeps_connected) const {
  PipelineOptions defaults;
  const std::vector<InputDefault> fitted =
      strict ? std::vector<InputDefault>{}
             : bare_step_defaults(path_, [&](const std::string& key) { return given(key); }, planning, keeps_connected);
  apply_input_defaults(defaults, fitted);
  if (!fitted.empty()) report.message("defaults", describe_input_defaults(fitted));
  if (taken) *taken = fitted;
  return options(defaults);
}

}  // namespace apart::cli
