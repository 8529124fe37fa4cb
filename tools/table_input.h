// The options that choose how the blocking table is built (engine, direction set), shared by the
// commands that need one (ndbg, plan, run).
#pragma once

#include "blocking/blocking_table.h"

#include <CLI/CLI.hpp>

#include <string>

namespace apart::cli {

struct TableOptions {
  bool axes = false, cube = false, cad = false;
  std::string directions_file, engine = "auto";
  std::vector<Vec3> directions;  // given by a command itself (e.g. precedence --direction)
  bool two_step = false;         // add two-step moves (Giri 2019 rules 1 and 4)
};

void add_table_options(CLI::App& command, TableOptions& options);

// A direction written "x,y,z" or as apart prints it, "(x, y, z)": exact rationals, not all zero.
// Errors name `where`.
Vec3 parse_direction_text(const std::string& text, const std::string& where);

// Refuses assemblies with defective solids (blocking needs closed, manifold, outward ones) and
// builds the table: continuous cells (cone engine) when no direction set is given.
BlockingTable build_table(const Assembly& assembly, const TableOptions& options, const std::string& path,
                          std::string* engine_used = nullptr);

}  // namespace apart::cli
