// Loading an assembly for any command: an assembly file (YAML) or a STEP file, then the
// user's exclusions and clearance. Shared options are declared once here.
#pragma once

#include "generated_input.h"
#include "model/assembly.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace apart::cli {

struct InputOptions {
  std::string path;
  std::string clearance;                  // overrides the file's clearance when given
  std::vector<std::string> exclude;
  std::vector<std::string> repair;       // added to the file's repairs
  double deflection = 0.5, angular = 0.5;  // STEP tessellation
  bool progress = true;
  GeneratorConfig generator;  // experiment configs: a generated dataset instead of `path`
};

void add_input_options(CLI::App& command, InputOptions& options);

// Throws InputError on anything wrong with the input.
Assembly load_input(const InputOptions& options);

}  // namespace apart::cli
