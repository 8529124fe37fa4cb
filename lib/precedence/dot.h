// Graphviz DOT for the part graphs, and SVG through Graphviz's `dot` when it is installed.
#pragma once

#include "precedence/graphs.h"

#include <ostream>
#include <string>

namespace apart {

void write_dot(std::ostream& out, const PartGraph& graph, const std::string& title);
// Runs Graphviz's `dot -Tsvg dot_path -o svg_path` (an argument vector, no shell). Empty when the
// SVG is written, else why not (not installed; failed, with its first message), nothing written.
std::string render_svg(const std::string& dot_path, const std::string& svg_path);

}  // namespace apart
