// The answer of `apart inspect`, built by the library (issue 38): each part's size and box, the
// contacts, the B-rep's coaxial fits, the joints inferred with their evidence, every overlap with
// its class (joint, tessellation sliver, unexplained), the defects and the annotations. One report
// of an assembly and its exact check; its JSON (schema apart-inspect) and its text are two
// renderings. The command line prints one, Python's apart.inspect returns the JSON's value.
#pragma once

#include "geometry/check_assembly.h"
#include "model/assembly.h"

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace apart {

struct InspectReport {
  const Assembly& assembly;
  const AssemblyCheck& check;
  double seconds = 0;  // what loading and checking took, said in the text's verdict line
};

nlohmann::json to_json(const InspectReport& report);
std::string to_text(const InspectReport& report);

}  // namespace apart
