// One CSV field (RFC 4180) for apart's tables: as it is when it needs no quotes, otherwise
// quoted by libcsv (commas, quotes, line breaks, leading or trailing spaces).
#pragma once

#include <string>
#include <string_view>

namespace apart {

std::string csv_field(std::string_view text);

}  // namespace apart
