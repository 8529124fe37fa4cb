// What a planning Problem is asked for (fixed parts, targets, objective, tools) and the rules for
// part names and tools files, for any source of parts: an assembly (pipeline/assembly_problem.h)
// or a precedence file (planning/precedence_problem.h). No geometry here.
#pragma once

#include "planning/problem.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace apart {

struct ProblemOptions {
  Scope scope = Scope::global;
  std::vector<std::string> fixed;    // in addition to the parts marked fixed in the assembly
  std::vector<std::string> targets;  // selective disassembly; empty: complete
  Objective objective;
  std::string tools_file;            // "Name -> Tool" lines (Costa's PartsTools format); see read_tools_file
  bool subassemblies = false;        // steps may remove a subassembly (two-handed), not just one part
  bool connected = false;            // every state stays connected (Problem::require_connected)
  std::vector<std::string> fasteners;  // parts planned around first, then inserted (mwp, pie)
  // Where no part is fixed, keep the largest one in place as the base (lib/pipeline decides and
  // says which); off, every part is taken off and the pipeline says which it would keep.
  bool auto_base = false;
};

// Tools by name from a file of "Name -> Tool" lines ('#' comments). A name is a part name or a
// product name (the part name without its "-N" instance suffix); "* -> Tool" sets the default.
// Throws InputError naming the file and line for malformed lines.
std::vector<std::pair<std::string, std::string>> read_tools_file(const std::string& path);

// The parts `names` of `parts` as a mask; an unknown name is an InputError naming `source` and
// what the list is ("fixed", "target").
Mask names_to_mask(const std::vector<std::string>& parts, const std::vector<std::string>& names, const std::string& what,
                   const std::string& source);

// A tools file's tool for a part: its own name's entry, else its product's, else (when asked) the
// file's default ("*").
std::optional<std::string> tool_from_file(const std::vector<std::pair<std::string, std::string>>& file, const std::string& part,
                                          bool with_default = true);

// A start tool other than the default must be one the parts use, unless some part has no tool of
// its own (it is then taken with the start tool): a misspelt tool would cost a tool change
// silently. `tools` are the removable parts' own tools (empty: none); InputError names `source`.
void check_start_tool(const std::vector<std::string>& tools, const Objective& objective, const std::string& source);

// A part name's product: the name without its "-N" instance suffix ("Bolt-2" -> "Bolt").
std::string product_of_part(const std::string& part);

}  // namespace apart
