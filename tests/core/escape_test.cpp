// Issue 34: hostile names through every output language's escaping (core/escape.h, csv_field),
// each read back by a reader of that language to the same name: nlohmann's JSON parser for the
// script data, libcsv for CSV, an HTML entity decoder, the gnuplot and DOT string rules (and
// Graphviz itself on a whole file, where it is installed); and nothing that ends a string, a tag
// or a script survives.
#include "core/escape.h"
#include "core/subprocess.h"
#include "experiments/csv_field.h"
#include "support/test_support.h"

#include <csv.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <random>

namespace apart {
namespace {

std::vector<std::string> hostile_names() {
  std::vector<std::string> out = {"plain", "quote\"d", "it's", "back\\slash\\", "<!--", "</script>", "<script>alert(1)</script>",
                                  "javascript:alert(1)", "a&amp;b", "line\nbreak", "cr\rlf\r\n", "tab\there", "\u2028sep\u2029",
                                  "`touch x`", "@macro", "=SUM(A1)", "+1", "-x", "-3", "pipe|cell", "$x_{1}^%#&~", "\x01\x7f",
                                  "\xff\xfe invalid UTF-8", "", " lead and trail ", std::string(100000, 'n')};
  std::mt19937 rng(34);
  std::uniform_int_distribution<int> byte(1, 255), length(1, 40);
  for (int k = 0; k < 200; ++k) {
    std::string s;
    for (int n = length(rng); n > 0; --n) s += static_cast<char>(byte(rng));
    out.push_back(s);
  }
  return out;
}

// Decodes the five entities html_text writes (and U+FFFD stays).
std::string html_decoded(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size();) {
    bool matched = false;
    for (auto [entity, c] : std::vector<std::pair<std::string, char>>{{"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&#39;", '\''}})
      if (s.compare(i, entity.size(), entity) == 0) {
        out += c, i += entity.size(), matched = true;
        break;
      }
    if (!matched) out += s[i++];
  }
  return out;
}

// What html_text keeps of a name: control characters but tab and newline as U+FFFD.
std::string xml_safe(const std::string& s) {
  std::string out;
  for (char c : s) out += static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' ? std::string("\xEF\xBF\xBD") : std::string(1, c);
  return out;
}

TEST(Escape, HtmlTextReadsBackAndOpensNoTag) {
  for (const std::string& name : hostile_names()) {
    const std::string e = html_text(name);
    EXPECT_EQ(e.find_first_of("<>\"'"), std::string::npos) << name.substr(0, 40);
    EXPECT_EQ(html_decoded(e), xml_safe(name)) << name.substr(0, 40);
  }
}

TEST(Escape, ScriptJsonParsesBackAndCannotEndTheScript) {
  for (const std::string& name : hostile_names()) {
    const nlohmann::json data{{"part", name}, {"names", {name, name}}};
    const std::string dumped = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    const std::string e = script_json(dumped);
    EXPECT_EQ(e.find('<'), std::string::npos);
    EXPECT_EQ(e.find("\u2028"), std::string::npos);
    EXPECT_EQ(e.find("\u2029"), std::string::npos);
    EXPECT_EQ(nlohmann::json::parse(e), nlohmann::json::parse(dumped)) << name.substr(0, 40);
  }
}

// The gnuplot single-quoted string rule: '' is a quote, nothing else is special.
std::string gnuplot_read(const std::string& s) {
  EXPECT_TRUE(s.size() >= 2 && s.front() == '\'' && s.back() == '\'');
  std::string out;
  for (size_t i = 1; i + 1 < s.size(); ++i) {
    if (s[i] == '\'') {
      EXPECT_EQ(s[i + 1], '\'') << "a lone quote ends the string early";
      ++i;
    }
    out += s[i];
  }
  return out;
}

TEST(Escape, GnuplotStringsStayOneStringOnOneLine) {
  for (const std::string& name : hostile_names()) {
    const std::string e = gnuplot_string(name);
    EXPECT_EQ(e.find_first_of("\n\r"), std::string::npos) << name.substr(0, 40);
    std::string expected;
    for (char c : name) expected += static_cast<unsigned char>(c) < 0x20 || c == '\x7f' ? ' ' : c;
    EXPECT_EQ(gnuplot_read(e), expected) << name.substr(0, 40);
  }
}

// DOT's double-quoted string: \" is a quote, \\ a backslash (in a label), \n a line break.
std::string dot_read(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    EXPECT_NE(s[i], '"') << "an unescaped quote ends the string";
    if (s[i] != '\\') {
      out += s[i];
      continue;
    }
    ++i;
    out += s[i] == 'n' ? '\n' : s[i];
  }
  return out;
}

TEST(Escape, DotStringsReadBackAndGraphvizTakesThem) {
  std::string file = "digraph g {\n";
  size_t n = 0;
  for (const std::string& name : hostile_names()) {
    const std::string e = dot_string(name);
    std::string expected;
    for (char c : name) expected += static_cast<unsigned char>(c) < 0x20 && c != '\n' ? ' ' : c;
    EXPECT_EQ(dot_read(e), expected) << name.substr(0, 40);
    if (name.size() < 1000) file += "  n" + std::to_string(n++) + " [label=\"" + e + "\"];\n";
  }
  file += "}\n";
  ASSERT_TRUE(program_on_path("dot")) << "Graphviz is a test dependency (scripts/install-deps.sh installs it)";
  const std::string path = test::write_file("hostile.dot", file), out = test::scratch_dir() + "/hostile.svg";
  const ProgramRun run = run_program({"dot", "-Tsvg", path, "-o", out}, "", test::scratch_dir() + "/dot.log");
  ASSERT_TRUE(run.started);
  EXPECT_EQ(run.exit_code, 0) << "Graphviz refused the escaped names";
  std::ifstream in(out);
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(svg.find("<a "), std::string::npos);
  EXPECT_EQ(svg.find("<script"), std::string::npos);
}

TEST(Escape, CsvCellsReadBackByLibcsvFormulasNeutralised) {
  for (const std::string& name : hostile_names()) {
    const std::string line = csv_field(name) + "," + csv_field("next") + "\n";
    std::vector<std::string> fields;
    struct csv_parser p;
    ASSERT_EQ(csv_init(&p, CSV_APPEND_NULL), 0);
    auto on_field = [](void* s, size_t len, void* data) { static_cast<std::vector<std::string>*>(data)->emplace_back(static_cast<char*>(s), len); };
    csv_parse(&p, line.data(), line.size(), on_field, nullptr, &fields);
    csv_fini(&p, on_field, nullptr, &fields);
    csv_free(&p);
    ASSERT_EQ(fields.size(), 2u) << name.substr(0, 40);
    const char c = name.empty() ? 0 : name[0];
    const bool formula = c == '=' || c == '+' || c == '@' || c == '\t' || c == '\r' ||
                         (c == '-' && !(name.size() > 1 && (std::isdigit(static_cast<unsigned char>(name[1])) || name[1] == '.')));
    EXPECT_EQ(fields[0], formula ? "'" + name : name) << name.substr(0, 40);
    EXPECT_EQ(fields[1], "next");
  }
}

TEST(Escape, MarkdownCellsStayOneCellOnOneLine) {
  for (const std::string& name : hostile_names()) {
    const std::string e = markdown_cell(name);
    EXPECT_EQ(e.find_first_of("\n\r"), std::string::npos) << name.substr(0, 40);
    for (size_t at = e.find('<'); at != std::string::npos; at = e.find('<', at + 1))
      EXPECT_EQ(e.compare(at, 4, "<br>"), 0) << "markup in a cell: " << name.substr(0, 40);
    for (size_t i = 0; i < e.size(); ++i)
      if (e[i] == '|') EXPECT_TRUE(i > 0 && e[i - 1] == '\\') << "an unescaped '|' splits the cell: " << name.substr(0, 40);
  }
}

TEST(Escape, YamlStringsReadBackByYamlCpp) {
  for (const std::string& name : hostile_names()) {
    if (invalid_utf8_at(name) != std::string::npos) continue;  // names are refused at input then
    EXPECT_EQ(YAML::Load("key: " + yaml_string(name))["key"].as<std::string>(), name) << name.substr(0, 40);
  }
}

TEST(Escape, LatexTextHasNoActiveCharacter) {
  for (const std::string& name : hostile_names()) {
    const std::string e = latex_text(name);
    EXPECT_EQ(e.find_first_of("\n\r"), std::string::npos);
    for (size_t i = 0; i < e.size(); ++i)
      if (std::string("&%$#_{}").find(e[i]) != std::string::npos && e[i] != '{' && e[i] != '}')
        EXPECT_TRUE(i > 0 && e[i - 1] == '\\') << name.substr(0, 40);
  }
}

}  // namespace
}  // namespace apart
