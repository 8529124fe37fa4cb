// From an assembly and its blocking table to a planning Problem: which parts are fixed or
// targets, each part's tool and reference point (in metres).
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

// Tools: the tools file's entry for the part name, else for its product, else the assembly's
// `tool`, else the file's default, else the objective's start tool (a part that needs no special
// tool is taken with the one in hand). A tools-file name matching no part, and unknown fixed or
// target names, are input errors.
Problem make_problem(const Assembly& assembly, std::shared_ptr<const BlockingTable> table, const ProblemOptions& options);

// The part's reference point in metres: volume (2D: area) centroid of its placed geometry,
// centre of its bounding box, or its frame origin (the placement's translation).
std::array<double, 3> reference_point(const Assembly& assembly, const Part& part, ReferencePoint kind);

}  // namespace apart
