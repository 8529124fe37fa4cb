// Library messages name options by their config keys; each front end spells them its own way.
#include "pipeline/option_schema.h"
#include "pipeline/option_spelling.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace apart {
namespace {

TEST(OptionSpelling, EachFrontEndSpellsTheKeysItsOwnWay) {
  const std::string text = "give `clearance: C`, `directions: axes`, `directions: FILE` or `subassemblies`; `exclude: bolt-1`";
  EXPECT_EQ(spell_options(text, OptionSpelling::command_line),
            "give --clearance C, --axes, --directions FILE or --subassemblies; --exclude bolt-1");
  EXPECT_EQ(spell_options(text, OptionSpelling::python),
            "give clearance=C, directions=axes, directions=FILE or subassemblies=True; exclude=bolt-1");
  EXPECT_EQ(spell_options(text, OptionSpelling::config), text);
  // The front ends' own `strict`, and flags given a value.
  EXPECT_EQ(spell_options("`strict` turns them off; `connected: false`", OptionSpelling::command_line), "--strict turns them off; --connected=false");  // CLI11 takes a flag's value joined
  EXPECT_EQ(spell_options("`strict`", OptionSpelling::python), "strict=True");
}

TEST(OptionSpelling, OtherBacktickedTextStaysAsItIs) {
  // Not an option's key, an unclosed backtick, a part name with backticks: untouched, and a stray
  // backtick does not hide the reference after it.
  EXPECT_EQ(spell_options("part `a` and `clearance: C`", OptionSpelling::command_line), "part `a` and --clearance C");
  EXPECT_EQ(spell_options("one ` alone", OptionSpelling::command_line), "one ` alone");
  EXPECT_EQ(spell_options("`` and `base: auto`", OptionSpelling::command_line), "`` and --base auto");
  EXPECT_EQ(spell_options("", OptionSpelling::python), "");
}

// The rule kept: no string in the library names a pipeline option by its flag (only the schema and
// the spelling, which declare them). A flag in a library message is one a Python or config user lacks.
TEST(OptionSpelling, NoLibraryStringNamesAFlag) {
  std::vector<std::string> flags;
  for (const OptionSpec& s : pipeline_option_schema()) flags.push_back(s.flag);
  for (const OptionShorthand& s : pipeline_option_shorthands()) flags.push_back(s.flag);
  flags.push_back("--strict");
  const std::regex literal(R"("(?:[^"\\]|\\.)*")");
  size_t files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(APART_SOURCE_DIR) + "/lib")) {
    const std::string path = entry.path().string();
    if (!entry.is_regular_file() || path.ends_with("option_schema.cpp") || path.ends_with("option_spelling.cpp") || !(path.ends_with(".cpp") || path.ends_with(".h"))) continue;
    ++files;
    std::ifstream in(path);
    std::string line;
    for (size_t number = 1; std::getline(in, line); ++number) {
      const size_t comment = line.find("//");
      for (std::sregex_iterator it(line.begin(), line.end(), literal), end; it != end; ++it) {
        if (comment != std::string::npos && static_cast<size_t>(it->position()) > comment) break;
        const std::string s = it->str();
        for (const std::string& flag : flags) {
          const size_t at = s.find(flag);
          if (at == std::string::npos) continue;
          const char after = at + flag.size() < s.size() ? s[at + flag.size()] : '"';
          if (std::isalnum(static_cast<unsigned char>(after)) || after == '-') continue;  // a longer flag
          ADD_FAILURE() << path << ":" << number << " names " << flag << " in " << s << " (write `key` or `key: VALUE`)";
        }
      }
    }
  }
  EXPECT_GT(files, 100u);
}

}  // namespace
}  // namespace apart
