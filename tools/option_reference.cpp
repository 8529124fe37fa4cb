// Writes the option reference of the docs (docs/reference/options.md) from the option schema, so
// the page cannot drift from what `apart`, configs and Python accept: every option once, with its
// config key, its flag, its value and the commands that take it. A test compares the page with
// this program's output (`docs.option_reference_is_current`); scripts/docs.sh rewrites it.
#include "pipeline/option_schema.h"

#include <iostream>
#include <string>

namespace {

std::string cell(std::string text) {  // one table cell: a '|' would end it
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

const char* commands(apart::OptionGroup group) {
  switch (group) {
    case apart::OptionGroup::input: return "loading";
    case apart::OptionGroup::table: return "table";
    case apart::OptionGroup::planning: return "planning";
  }
  return "";
}

}  // namespace

int main() {
  std::cout << "# Option reference\n\n"
               "Generated from the option schema (`lib/pipeline/option_schema.cpp`) by `build/tools/option-reference`;\n"
               "do not edit (`bash scripts/docs.sh` writes it again). One parser per option serves the command-line\n"
               "flag, the config key (experiment configs, `apart run`) and the Python keyword (the key), so they accept\n"
               "and refuse the same values with the same messages.\n\n"
               "Who takes which: **loading** options every command that reads an assembly (`inspect`, `import-step`,\n"
               "`ndbg`, `precedence`, `plan`, `explode`), **table** options those that build the blocking table\n"
               "(`ndbg`, `precedence`, `plan`), **planning** options `plan`; configs and Python take all of them.\n\n"
               "| config key / Python keyword | flag | value | stage | what it does |\n"
               "|---|---|---|---|---|\n";
  for (const apart::OptionSpec& o : apart::pipeline_option_schema()) {
    const std::string value = o.arity == apart::OptionArity::flag ? "(switch)" : "`" + o.value_name + "`";
    std::cout << "| `" << o.key << "` | `" << o.flag << "` | " << cell(value) << " | " << commands(o.group) << " | " << cell(o.help)
              << " |\n";
  }
  std::cout << "\n## Shorthands\n\n"
               "Command-line flags that stand for one option's value.\n\n"
               "| flag | stands for | what it does |\n"
               "|---|---|---|\n";
  for (const apart::OptionShorthand& s : apart::pipeline_option_shorthands())
    std::cout << "| `" << s.flag << "` | `" << s.key << ": " << s.value << "` | " << cell(s.help) << " |\n";
  return 0;
}
