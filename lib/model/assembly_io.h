// The assembly file: YAML, human-writable, read strictly (unknown keys are errors with their line).
// The format is described in README.md ("Assembly files"). Mesh paths are relative to the file.
#pragma once

#include "core/report.h"
#include "model/assembly.h"

#include <string>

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

// Writes the assembly file and its meshes (OFF, exact coordinates) into `<stem>-meshes/` beside it.
// load_assembly(path) gives back an equal assembly.
void save_assembly(const Assembly& assembly, const std::string& path);

}  // namespace apart
