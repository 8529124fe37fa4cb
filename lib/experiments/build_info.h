// What built this apart and where it runs, for experiment records: the git revision the binary
// was built from ("-dirty" with local changes), the compiler, the libraries, the host, the time.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace apart {

std::string build_revision();
// The commit alone, without "-dirty": run keys use it, so that local changes (the main job's own
// outputs, an edited config) do not make every finished run look new.
std::string build_commit();
// A recorded revision's commit: "abc123-dirty" -> "abc123".
std::string commit_of(std::string revision);
std::string build_compiler();
nlohmann::json library_versions();  // cgal, boost, gmp, opencascade (when built with STEP)
std::string host_name();
std::string utc_now();  // "2026-12-15T14:00:00Z"

}  // namespace apart
