#include "precedence/dot.h"

#include <cstdlib>

namespace apart {
namespace {

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '"' ? std::string("\\\"") : std::string(1, c);
  return out;
}

// Quotes a path for the shell: single quotes, with embedded ones closed and reopened.
std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

void write_dot(std::ostream& out, const PartGraph& g, const std::string& title) {
  out << (g.directed ? "digraph" : "graph") << " parts {\n  label=\"" << escaped(title)
      << "\";\n  node [shape=box, style=rounded, fontname=\"Helvetica\"];\n  edge [fontname=\"Helvetica\", fontsize=9];\n";
  for (size_t p = 0; p < g.names.size(); ++p) out << "  p" << p << " [label=\"" << escaped(g.names[p]) << "\"];\n";
  for (const PartGraph::Arc& a : g.arcs)
    out << "  p" << a.from << (g.directed ? " -> " : " -- ") << "p" << a.to
        << (a.label.empty() ? "" : " [label=\"" + escaped(a.label) + "\"]") << ";\n";
  out << "}\n";
}

bool render_svg(const std::string& dot_path, const std::string& svg_path) {
  if (std::system("command -v dot >/dev/null 2>&1") != 0) return false;
  std::string command = "dot -Tsvg " + shell_quoted(dot_path) + " -o " + shell_quoted(svg_path);
  return std::system(command.c_str()) == 0;
}

}  // namespace apart
