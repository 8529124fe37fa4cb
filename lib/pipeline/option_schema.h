// The pipeline's options, each declared once: its config key, its command-line flag, its help
// and its one parser. `apart plan --clearance 0.2` and a config's `clearance: 0.2` go through
// the same function, so they accept and refuse the same values with the same messages.
//
// Values arrive as text (a flag's as "true"/"false", a list's as its items, `threaded` pairs
// flattened); a parser checks them, converts them exactly and stores them in PipelineOptions,
// or throws InputError naming `where` (a config's "file:line", or the flag).
#pragma once

#include "pipeline/options.h"

#include <functional>
#include <string>
#include <vector>

namespace apart {

enum class OptionGroup {
  input,     // loading: every command that reads an assembly
  table,     // the blocking table: ndbg, plan, precedence, run
  planning,  // the Problem: plan, run
};

enum class OptionArity {
  flag,   // on or off
  value,  // one value
  list,   // values (comma separated on the command line)
  pairs,  // pairs of values, flattened (on the command line "a,b", repeatable)
};

struct OptionSpec {
  std::string key;         // config key, e.g. "start_tool"
  std::string flag;        // command-line flag, e.g. "--start-tool"
  std::string value_name;  // for help texts, e.g. "TOOL"
  std::string help;
  OptionGroup group;
  OptionArity arity;
  std::function<void(PipelineOptions& options, const std::vector<std::string>& values, const std::string& where)> apply;
};

// Every option, in the order they are applied (so later ones may rely on earlier ones).
const std::vector<OptionSpec>& pipeline_option_schema();
// nullptr when no option has that config key.
const OptionSpec* find_option_by_key(const std::string& key);

// Command-line shorthands for one option's value: --axes is `directions: axes`.
struct OptionShorthand {
  std::string flag, key, value, help;
};
const std::vector<OptionShorthand>& pipeline_option_shorthands();

// The parsers the schema uses, for callers that hold one value.
Rational parse_clearance(const std::string& text, const std::string& where);
DirectionSet parse_direction_set(const std::string& text, std::string& file, const std::string& where);
Engine parse_engine(const std::string& text, const std::string& where);
// A direction written "x,y,z" or as apart prints it, "(x, y, z)": exact rationals, not all zero.
Vec3 parse_direction_text(const std::string& text, const std::string& where);
// "true"/"false" (also yes/no, on/off, 1/0).
bool parse_switch(const std::string& text, const std::string& what, const std::string& where);
// A finite decimal number; `what` names it in the error.
double parse_finite(const std::string& text, const std::string& what, const std::string& where);
// Solver budgets (a run's, not the pipeline's, but read the same way by `apart plan` and configs):
// seconds >= 0 and a whole number of nodes >= 0; 0 means none.
double parse_time_budget(const std::string& text, const std::string& where);
size_t parse_node_budget(const std::string& text, const std::string& where);

}  // namespace apart
