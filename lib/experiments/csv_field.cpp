#include "experiments/csv_field.h"

#include <csv.h>

#include <cctype>

namespace apart {

std::string csv_field(std::string_view text) {
  // A text a spreadsheet would run as a formula (=, +, @, a tab or carriage return, or '-' not
  // starting a number) gets a leading apostrophe, which spreadsheets show as text (issue 34).
  std::string neutral;
  if (!text.empty()) {
    const char c = text.front();
    const bool number_after = text.size() > 1 && (std::isdigit(static_cast<unsigned char>(text[1])) || text[1] == '.');
    if (c == '=' || c == '+' || c == '@' || c == '\t' || c == '\r' || (c == '-' && !number_after)) {
      neutral = "'" + std::string(text);
      text = neutral;
    }
  }
  const bool plain = text.find_first_of(",\"\r\n") == std::string_view::npos &&
                     (text.empty() || (text.front() != ' ' && text.back() != ' '));
  if (plain) return std::string(text);
  std::string out(csv_write(nullptr, 0, text.data(), text.size()), '\0');
  csv_write(out.data(), out.size(), text.data(), text.size());
  return out;
}

}  // namespace apart
