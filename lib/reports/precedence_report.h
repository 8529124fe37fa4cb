// The answer of `apart precedence`, built by the library (issue 38: the command assembled it in an
// eight-branch chain): one of the graphs between blocking and planning (the part contact graph, a
// directional blocking graph with its strong components and separable subassemblies, the NDBG,
// Srinivasan's removal influence, AND/OR precedence, Giri's interference matrix, the separable
// subassemblies of every cell, the visibility of the axis views), as its JSON (schema
// apart-precedence) and its text, with the graph to draw where the graph is one. Writing files
// (DOT, SVG, a precedence file) is the front end's business.
#pragma once

#include "blocking/blocking_table.h"
#include "model/assembly.h"
#include "precedence/graphs.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace apart {

struct PrecedenceRequest {
  std::string graph;  // contact, dbg, ndbg, influence, andor, interference, subassemblies, visibility
  std::string file;   // the input, named in the JSON and in errors
  Scope scope = Scope::global;
  std::string scope_name = "global";
  std::optional<size_t> cell;  // dbg: the table's cell
  PartSet remaining;           // the parts still present (dbg, influence, subassemblies)
};

struct PrecedenceReport {
  nlohmann::json json;
  std::string text;
  std::optional<PartGraph> drawing;  // contact, dbg, influence, andor: what DOT and SVG draw
  std::string drawing_title;
};

// `assembly` may be null (a precedence file: no geometry), `table` where the graph needs none
// (contact, visibility). Throws InputError naming the file for a graph the input cannot give.
PrecedenceReport precedence_report(const PrecedenceRequest& request, const Assembly* assembly, const BlockingTable* table);

}  // namespace apart
