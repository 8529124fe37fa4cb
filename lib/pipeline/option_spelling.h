// How a front end spells the options that library messages name (core/option_ref.h): a config
// as written ("`clearance: C`"), the command line by its flags ("--clearance C", "--axes",
// "--subassemblies"), Python by its keyword arguments ("clearance=C", "subassemblies=True").
#pragma once

#include <string>
#include <string_view>

namespace apart {

enum class OptionSpelling { config, command_line, python };

// `text` with every backticked option reference whose key is in the pipeline's option schema
// spelled the front end's way; other backticked text is left as it is.
std::string spell_options(std::string_view text, OptionSpelling spelling);

}  // namespace apart
