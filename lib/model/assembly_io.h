// The assembly file: YAML, human-writable, read strictly (unknown keys are errors with their line).
// The format is described in docs/assembly-files.md. Mesh paths are relative to the file.
#pragma once

#include "core/report.h"
#include "model/assembly.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace apart {

// Reads, parses and places an assembly. Throws InputError ("file:line: problem") on any
// syntax or reference error. Geometric validity is checked separately (model/validate.h and
// geometry/check_assembly.h) so that every defect can be reported at once.
// `report` hears the mesh files' reading progress.
Assembly load_assembly(const std::string& path, const Reporter& report = {});
// The same from the text of such a file; `path` names it in errors and anchors relative mesh paths.
Assembly parse_assembly(const std::string& text, const std::string& path, const Reporter& report = {});

// A folder of mesh files as an assembly (the layout of public assembly datasets such as MIT's
// ASAP): one part per .obj/.stl/.ply/.off file, named by the file name without its extension,
// in name order. An optional sidecar `apart.yaml` in the folder holds what an assembly file would
// besides its parts (units, default mm; annotations; clearance; repair; directions) and, under
// `parts:`, per-part keys by name (tool, fixed, fastener, placement).
inline constexpr const char* kMeshFolderSidecar = "apart.yaml";
Assembly load_mesh_folder(const std::string& dir, const Reporter& report = {});

// An assembly file may take its geometry from a STEP file: `step: FILE` (relative to the file),
// optional `deflection` and `angular` (its tessellation, overridden by the flags), `codepage`
// (of its names, as --codepage), `exclude`
// (parts left out) and `joints` (inferred or none), and the keys of an assembly file but `units` and `dimension` (a STEP
// assembly is 3D, in mm) and `parts`, which maps the STEP's part names to part keys (tool, fixed,
// fastener). The pipeline imports the STEP file and applies the rest (lib/pipeline).
struct StepGeometry {
  std::string file;
  std::optional<double> deflection, angular;
  std::optional<std::string> codepage;  // of the STEP's names (model/step_code_page.h), as --codepage
  std::vector<std::string> exclude;
  bool infer_joints = false;  // `joints: inferred`: add the joints apart infers (geometry/joints.h), as --joints inferred
  std::vector<std::string> keep_together;  // subassemblies of the STEP imported as one part each, as --keep-together
};
// The STEP geometry an assembly file names, if it names one (InputError for a malformed file).
std::optional<StepGeometry> step_geometry(const std::string& path);
// Applies such a file's keys to the assembly imported from its STEP file: InputError with the
// file and line for a part the STEP does not have (an annotation file for another STEP).
void annotate_step_assembly(Assembly& assembly, const std::string& path, const Reporter& report = {});

// An assembly file may stand for a generated family instead (the datasets of experiment configs):
// `generate: {family: stick_maze, peg_sides: 8}` and no other key. The pipeline generates it
// (lib/pipeline/generators.h), which checks the family and its parameters.
struct GeneratedGeometry {
  std::string family;
  std::map<std::string, std::string> params;
};
// The family an assembly file names, if it names one (InputError with the line for other keys).
std::optional<GeneratedGeometry> generated_geometry(const std::string& path);

// Writes the assembly file and its meshes (OFF, exact coordinates) into `<stem>-meshes/` beside it.
// load_assembly(path) gives back an equal assembly.
void save_assembly(const Assembly& assembly, const std::string& path);

}  // namespace apart
