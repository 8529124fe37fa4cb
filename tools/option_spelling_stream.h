// The command line's spelling of the options library messages name (pipeline/option_spelling.h):
// everything apart writes to stdout and stderr passes through it, a line at a time, so a message
// reads "--clearance C" whichever stage wrote it. `apart run` switches to a config's spelling.
#pragma once

#include "pipeline/option_spelling.h"

#include <nlohmann/json.hpp>

#include <string_view>

namespace apart::cli {

// Installs the spelling on std::cout and std::cerr (once; later calls change the spelling).
void spell_options_on_output(OptionSpelling spelling);
// Writes `text` to std::cout as it is: JSON documents keep the config spelling every front end
// gives them (Python returns the same JSON).
void write_unspelled(std::string_view text);
// A JSON document on std::cout (indented, invalid UTF-8 replaced), as it is.
void print_json_document(const nlohmann::json& document);

}  // namespace apart::cli
