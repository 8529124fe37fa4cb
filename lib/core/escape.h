// One escaping function per output language (issue 34): names are data, and every writer puts
// them through the function of its language, so that no part, tool, solver or file name can end
// a string, open a tag, start a script or a command. Each function keeps the text readable and,
// where the language allows, exact: read back by that language's parser, the text is the name
// (the exceptions are said at each one). CSV is experiments/csv_field.h (libcsv).
#pragma once

#include <string>
#include <string_view>

namespace apart {

// HTML and XML (SVG) text and attribute values: & < > " ' as entities; control characters other
// than tab and newline (not allowed in XML 1.0) as U+FFFD.
std::string html_text(std::string_view text);

// JSON text placed inside an HTML `<script>` element: '<', '>', '&' and U+2028/U+2029 written as
// `\u` escapes (JSON strings hold them so), so that no `</script>`, `<!--` or line separator ends
// or changes the script. `json` must be JSON (all of those characters are inside its strings).
std::string script_json(std::string_view json);

// A Graphviz DOT double-quoted string's contents: backslash and quote escaped, a line break as
// Graphviz's "\n", other control characters as spaces (Graphviz reads them back as such).
std::string dot_string(std::string_view text);

// A complete gnuplot single-quoted string: no backslash escapes, no backquote (shell) or macro
// substitution happen inside it; a quote is doubled; line breaks and other control characters
// (which would end the command line) become spaces.
std::string gnuplot_string(std::string_view text);

// A Markdown table cell: '|' and '\' escaped, '<' and '&' as entities (no HTML in a cell), a line
// break as "<br>" (a table row is one line). Emphasis characters stay: names like x_y0_z1 read
// as they are in the tables people diff.
std::string markdown_cell(std::string_view text);

// LaTeX text mode: every special character as its command; line breaks as spaces (two would end
// the paragraph, inside a tabular an error).
std::string latex_text(std::string_view text);

// A complete YAML double-quoted scalar: backslash and quote escaped, control characters and the
// YAML line breaks (U+0085, U+2028, U+2029) as escapes; read back by a YAML parser, the text.
std::string yaml_string(std::string_view text);

// The offset of the first byte that is not well-formed UTF-8 (an overlong form, a surrogate or
// past U+10FFFF counts as not), or npos. Names are refused at input where this finds one (issue
// 34): a name is shown and compared as text everywhere, and JSON can only hold UTF-8. Paths from
// the file system are not names: JSON output writes their stray bytes as U+FFFD.
size_t invalid_utf8_at(std::string_view text);

}  // namespace apart
