// Exploded views of a plan: a glTF 2.0 scene (one named, coloured node per part and an animation
// that moves each part in plan order along its exact direction, one second per step), the web
// page beside it (three.js inline, opens from disk), a PNG of the page through headless
// Chromium, and for 2D assemblies an SVG with each part captioned by its step. Costa 2018
// section IV-C animates its best plan the same way.
#pragma once

#include "model/assembly.h"
#include "planning/plan_file.h"

#include <string>
#include <vector>

namespace apart {

struct ExplodedViewOptions {
  std::string out;         // folder: exploded.gltf, index.html, three.js-LICENSE
  std::string png, svg;    // optional pictures
  int step = -1;           // the step the pictures show (-1: the last, everything apart)
  // What the PNG frames: "product" (the product at least half the frame, parts out long before
  // may go beyond its edge) or "all" (every part in view: an overview of the plan).
  std::string frame = "product";
  std::string plan_path;   // names the plan in errors
};

// Writes the files and returns a line per file written, for people. InputError when the plan
// does not fit the assembly, a picture cannot be made (no Chromium, no viewer script, --svg of
// a 3D assembly), or a file cannot be written.
std::vector<std::string> write_exploded_view(const Assembly& assembly, const PlanFile& plan, const ExplodedViewOptions& options);

}  // namespace apart
