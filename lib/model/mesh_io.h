// Reading and writing mesh files: OFF, OBJ, STL (ASCII and binary) and PLY (ASCII and binary).
//
// Text coordinates are parsed exactly ("0.1" is 1/10; apart's own OFF files may also hold
// fractions "p/q"); binary floats convert exactly. Polygon faces are split into triangles
// (planar simple faces only), and vertices with equal coordinates are merged. Every problem
// raises InputError naming the file, the line where it has one, and what is wrong.
#pragma once

#include "core/report.h"
#include "model/mesh.h"

#include <string>

namespace apart {

// Files hold at most kMaxMeshElements vertices and faces each (and at most kMaxInputBytes).
inline constexpr unsigned long kMaxMeshElements = 100000000;

// The format is chosen by the extension; `report` hears "reading FILE" progress (bytes or faces).
TriangleMesh read_mesh_file(const std::string& path, const Reporter& report = {});
// The same from a file's bytes; `format` is off, obj, stl or ply; `path` names it in errors.
TriangleMesh parse_mesh(const std::string& text, const std::string& format, const std::string& path, const Reporter& report = {});

// OFF with exact coordinates (decimals where finite, fractions otherwise).
void write_off(const TriangleMesh& mesh, const std::string& path);

}  // namespace apart
