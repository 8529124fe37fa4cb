#include "reports/report_json.h"

#include "geometry/check_assembly.h"
#include "model/assembly.h"
#include "planning/json_values.h"

namespace apart {

nlohmann::json overlap_units_json(const Assembly& a) {
  nlohmann::json units = nlohmann::json::array();
  for (const Assembly::OverlapUnit& u : a.overlap_units)
    units.push_back({{"name", u.name}, {"parts", u.parts}, {"overlap_volume", to_double(u.volume())},
                     {"overlap_volume_exact", format_rational(u.volume())}});
  return units;
}

nlohmann::json contact_json(const Assembly& a, const Contact& c) {
  nlohmann::json contact{{"parts", {a.parts[c.first].name, a.parts[c.second].name}}, {"kind", to_string(c.kind)}, {"measure", c.measure}};
  put_vector(contact, "at", c.point, a.dimension);
  return contact;
}

}  // namespace apart
