#include "precedence/dot.h"

#include "core/escape.h"
#include "core/subprocess.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace apart {

void write_dot(std::ostream& out, const PartGraph& g, const std::string& title) {
  out << (g.directed ? "digraph" : "graph") << " parts {\n  label=\"" << dot_string(title)
      << "\";\n  node [shape=box, style=rounded, fontname=\"Helvetica\"];\n  edge [fontname=\"Helvetica\", fontsize=9];\n";
  for (size_t p = 0; p < g.names.size(); ++p) out << "  p" << p << " [label=\"" << dot_string(g.names[p]) << "\"];\n";
  for (const PartGraph::Arc& a : g.arcs)
    out << "  p" << a.from << (g.directed ? " -> " : " -- ") << "p" << a.to
        << (a.label.empty() ? "" : " [label=\"" + dot_string(a.label) + "\"]") << ";\n";
  out << "}\n";
}

std::string render_svg(const std::string& dot_path, const std::string& svg_path) {
  if (!program_on_path("dot")) return "Graphviz's dot is not installed (apt-get install graphviz)";
  const std::string log = svg_path + ".log";
  const ProgramRun run = run_program({"dot", "-Tsvg", path_argument(dot_path), "-o", path_argument(svg_path)}, "", log);
  std::string first_line;
  {
    std::ifstream in(log);
    std::getline(in, first_line);
  }
  std::remove(log.c_str());
  if (run.started && run.exit_code == 0) return "";
  std::remove(svg_path.c_str());
  return "Graphviz's dot failed" + (run.started ? " (exit " + std::to_string(run.exit_code) + ")" : std::string()) +
         (first_line.empty() ? "" : ": " + first_line.substr(0, 300));
}

}  // namespace apart
