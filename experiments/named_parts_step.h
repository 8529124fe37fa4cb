// The STEP writers of the datasets made for apart (make_toolhead_step, make_slanted_key_step):
// named parts, one product each, under a root assembly, as a CAD system exports them.
#pragma once

#include <TopoDS_Shape.hxx>

#include <string>
#include <utility>
#include <vector>

// Writes `path` (AP214, names kept; instance names "NAME-1"); false where OpenCASCADE fails.
bool write_named_parts(const char* path, const std::string& root_name, const std::vector<std::pair<std::string, TopoDS_Shape>>& parts);
