// Library messages name a pipeline option by its config key, in backticks: "`clearance: C`",
// "`exclude: NAME`", "`directions: axes`", "`subassemblies`". Each front end spells them its own
// way (pipeline/option_spelling.h): the command line "--clearance C", "--axes", Python
// "clearance=C"; a config user reads them as written. So no library message names a flag that a
// Python or config user does not have.
#pragma once

#include <string>
#include <string_view>

namespace apart {

inline std::string option_ref(std::string_view key, std::string_view value = {}) {
  std::string out = "`";
  out += key;
  if (!value.empty()) out += ": ", out += value;
  return out + "`";
}

}  // namespace apart
