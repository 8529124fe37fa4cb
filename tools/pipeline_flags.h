// The pipeline's option schema (pipeline/option_schema.h) as command-line flags: each option's
// flag is bound to text, and after parsing the schema's own parser turns it into the typed
// PipelineOptions, so a flag and a config key accept exactly the same values. CLI11 stays in
// the .cpp files of the commands.
#pragma once

#include "core/report.h"
#include "pipeline/input_defaults.h"
#include "pipeline/option_schema.h"

#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace apart::cli {

class PipelineFlags {
 public:
  // Binds the positional input file and the flags of the given groups on `command`.
  // `precedence_file`: whether the command also takes a precedence file as its input (said in --help).
  PipelineFlags(CLI::App& command, const std::vector<OptionGroup>& groups, bool input_file = true, bool precedence_file = true);
  // The options the user gave, applied in schema order over `defaults`. Throws InputError naming
  // the flag for a bad value.
  PipelineOptions options(PipelineOptions defaults = {}) const;
  // The same over the defaults that fit a bare STEP input (pipeline/input_defaults.h), said in one
  // message, unless `strict`; `taken` gets them (for the plan JSON). `keeps_connected`: the
  // planning solver keeps states connected.
  PipelineOptions options_with_input_defaults(bool strict, bool planning, const Reporter& report,
                                              std::vector<InputDefault>* taken = nullptr, bool keeps_connected = true) const;
  // The options the user gave, by config key, in schema order, values as written (a shorthand
  // such as --axes as its key and value): what a plan records of how it was made.
  std::vector<std::pair<std::string, std::vector<std::string>>> given_values() const;
  // Whether the user gave this option (by its config key), in any spelling.
  bool given(const std::string& key) const;
  const std::string& path() const { return path_; }

 private:
  struct Bound {
    const OptionSpec* spec;
    std::vector<std::string> values;
    bool on = false;
    CLI::Option* option = nullptr;
  };
  struct Shorthand {
    const OptionShorthand* shorthand;
    bool on = false;
    CLI::Option* option = nullptr;
  };
  std::string path_;
  std::deque<Bound> bound_;  // stable addresses: CLI11 writes into them
  std::deque<Shorthand> shorthands_;
};

}  // namespace apart::cli
