#include "json_output.h"

#include "geometry/check_assembly.h"
#include "model/assembly.h"
#include "planning/json_values.h"

namespace apart::cli {

nlohmann::json contact_json(const Assembly& a, const Contact& c) {
  nlohmann::json contact{{"parts", {a.parts[c.first].name, a.parts[c.second].name}}, {"kind", to_string(c.kind)}, {"measure", c.measure}};
  put_vector(contact, "at", c.point, a.dimension);
  return contact;
}

}  // namespace apart::cli
