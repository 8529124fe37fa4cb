#include "core/escape.h"

namespace apart {

std::string html_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') out += "\xEF\xBF\xBD";
        else out += c;
    }
  }
  return out;
}

std::string script_json(std::string_view json) {
  std::string out;
  out.reserve(json.size());
  for (size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (c == '<') out += "\\u003c";
    else if (c == '>') out += "\\u003e";
    else if (c == '&') out += "\\u0026";
    else if (c == '\xE2' && i + 2 < json.size() && json[i + 1] == '\x80' && (json[i + 2] == '\xA8' || json[i + 2] == '\xA9'))
      out += json[i + 2] == '\xA8' ? "\\u2028" : "\\u2029", i += 2;
    else out += c;
  }
  return out;
}

std::string dot_string(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '\\') out += "\\\\";
    else if (c == '"') out += "\\\"";
    else if (c == '\n') out += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) out += ' ';
    else out += c;
  }
  return out;
}

std::string gnuplot_string(std::string_view text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += "''";
    else if (static_cast<unsigned char>(c) < 0x20 || c == '\x7f') out += ' ';
    else out += c;
  }
  return out + "'";
}

std::string markdown_cell(std::string_view text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '|' || c == '\\') out += '\\', out += c;
    else if (c == '<') out += "&lt;";
    else if (c == '&') out += "&amp;";
    else if (c == '\r') continue;
    else if (c == '\n') out += "<br>";
    else out += c;
  }
  return out;
}

std::string latex_text(std::string_view text) {
  std::string t;
  for (char ch : text) {
    switch (ch) {
      case '\\': t += "\\textbackslash{}"; break;
      case '~': t += "\\textasciitilde{}"; break;
      case '^': t += "\\textasciicircum{}"; break;
      case '<': t += "\\textless{}"; break;
      case '>': t += "\\textgreater{}"; break;
      case '&': case '%': case '$': case '#': case '_': case '{': case '}': t += std::string("\\") + ch; break;
      case '\n': case '\r': t += ' '; break;
      default: t += ch;
    }
  }
  return t;
}

}  // namespace apart
