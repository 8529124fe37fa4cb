// STEP assemblies through OpenCASCADE: the assembly tree with composed placements, one part per
// leaf instance, named "Product-N" (N counts that product's instances in order of occurrence),
// every solid of a product kept in the one rigid part, tessellated with a stated tolerance.
//
// Coordinates are in millimetres (OpenCASCADE's STEP unit). Placements are applied to the
// tessellated points in double precision (the tessellation is approximate anyway) and each
// coordinate becomes the exact rational of its shortest round-trip decimal, so a saved file
// (save_assembly) reloads to exactly the same assembly.
//
// Candidate directions (the analogue of Costa 2018's mate directions): the axes of cylindrical
// and conical faces of every instance, and the normals of planar faces that planar faces of at
// least two instances share (a coincident mate), placed, both senses, each component rounded to 12 significant digits (0 below
// 1e-12: the floating-point noise of composed placements) and the vector made primitive (exact
// duplicates merged). They go to Assembly::candidate_directions.
#pragma once

#include "core/report.h"
#include "model/assembly.h"

#include <string>
#include <vector>

namespace apart {

struct StepImportOptions {
  double linear_deflection = 0.5;   // chordal tolerance, mm
  double angular_deflection = 0.5;  // radians
  Reporter report;                  // stage "step": read and tessellation times
  // Subassemblies imported as one rigid part each (named as the instance, "Product-N", its
  // leaves' solids together): a product name keeps every instance, "Product-N" one. A name the
  // file does not have is an InputError listing its subassemblies.
  std::vector<std::string> keep_together;
  // The code page of names written outside STEP's escapes (model/step_code_page.h): "utf8" (the
  // standard's, default), "gb", "sjis", "cp1252", ... An unknown one is an InputError.
  std::string code_page = "utf8";
};

struct StepImportReport {
  double read_seconds = 0, tessellate_seconds = 0;
  size_t products = 0, instances = 0, triangles = 0;
};

// Throws InputError naming the file when it cannot be read or holds no solids.
Assembly import_step(const std::string& path, const StepImportOptions& options, StepImportReport* report = nullptr);

// The OpenCASCADE version apart was built with ("7.6.3"), for experiment records.
std::string opencascade_version();

}  // namespace apart
