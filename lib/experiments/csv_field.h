// One CSV field (RFC 4180) for apart's tables: as it is when it needs no quotes, otherwise
// quoted by libcsv (commas, quotes, line breaks, leading or trailing spaces). A text that
// starts like a spreadsheet formula (=, +, @, tab, CR, '-' not before a digit) is written with a
// leading apostrophe (read back, the field is "'" + text).
#pragma once

#include <string>
#include <string_view>

namespace apart {

std::string csv_field(std::string_view text);

}  // namespace apart
