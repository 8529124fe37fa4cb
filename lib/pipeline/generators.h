// Generated datasets for experiment configs: `generate: {family: cube_grid, k: 3}` in place of a
// file. Families: cube_grid (k), plate_stack (n), bolted_plates (plates, bolts), woodpile (n,
// length), log_cabin (n, length), stick_maze (peg_sides,
// interlocked), random_cells (cells, parts, axis_aligned, rotate, seed) give assemblies; random_precedence
// (parts, directions, density, tools, seed) gives a precedence model.
#pragma once

#include "model/assembly.h"
#include "precedence/and_or.h"

#include <map>
#include <string>

namespace apart {

struct GeneratorConfig {
  std::string family;
  std::map<std::string, std::string> params;
};

bool is_precedence_family(const std::string& family);
// Throws InputError naming `where` for unknown families, parameters or bad values.
Assembly generate_assembly(const GeneratorConfig& g, const std::string& where);
PrecedenceModel generate_precedence(const GeneratorConfig& g, const std::string& where);
// Checks family and parameters without generating (config validation).
void check_generator(const GeneratorConfig& g, const std::string& where);
std::string generator_name(const GeneratorConfig& g);  // "cube_grid(k=3)"

}  // namespace apart
