// The only file that includes the generated revision header: a new revision recompiles this
// file alone.
#include "experiments/build_info.h"

#include <unistd.h>

#include <CGAL/version.h>
#include <boost/version.hpp>
#include <gmp.h>

#include <ctime>

#ifdef APART_WITH_STEP
#include "step/step_import.h"
#endif
#include "git_revision.h"  // APART_GIT_REVISION, written at build time
#ifndef APART_GIT_REVISION
#define APART_GIT_REVISION "unknown"
#endif

namespace apart {

std::string build_revision() { return APART_GIT_REVISION; }

std::string commit_of(std::string revision) {
  const std::string dirty = "-dirty";
  if (revision.size() >= dirty.size() && revision.compare(revision.size() - dirty.size(), dirty.size(), dirty) == 0)
    revision.resize(revision.size() - dirty.size());
  return revision;
}

std::string build_commit() { return commit_of(build_revision()); }

std::string build_compiler() { return __VERSION__; }

nlohmann::json library_versions() {
  nlohmann::json v{{"cgal", CGAL_VERSION_STR}, {"boost", BOOST_LIB_VERSION}, {"gmp", gmp_version}};
#ifdef APART_WITH_STEP
  v["opencascade"] = opencascade_version();
#endif
  return v;
}

std::string host_name() {
  char name[256] = {0};
  return gethostname(name, sizeof name - 1) == 0 ? name : "unknown";
}

std::string utc_now() {
  std::time_t t = std::time(nullptr);
  char out[32];
  std::strftime(out, sizeof out, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return out;
}

}  // namespace apart
