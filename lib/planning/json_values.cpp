#include "planning/json_values.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace apart {

nlohmann::json vector_numbers(const Vec3& v, int dimension) {
  nlohmann::json out = nlohmann::json::array();
  bool finite = true;
  for (int k = 0; k < dimension; ++k) finite = finite && std::isfinite(to_double(v[k]));
  // Past a double's range (a direction "1e900 1 0"; JSON has no inf) the vector is scaled by its
  // largest component, exactly, before it is rounded: the same direction (the exact values beside).
  Rational largest = 1;
  if (!finite)
    for (int k = 0; k < dimension; ++k) largest = std::max<Rational>(largest, abs(v[k]));
  for (int k = 0; k < dimension; ++k) out.push_back(to_double(v[k] / largest));
  return out;
}

nlohmann::json vector_exact(const Vec3& v, int dimension) {
  nlohmann::json out = nlohmann::json::array();
  for (int k = 0; k < dimension; ++k) out.push_back(format_rational(v[k]));
  return out;
}

void put_vector(nlohmann::json& object, const std::string& name, const Vec3& v, int dimension) {
  object[name] = vector_numbers(v, dimension);
  object[name + "_exact"] = vector_exact(v, dimension);
}

Vec3 vector_from_exact(const nlohmann::json& exact) {
  if (!exact.is_array() || exact.size() < 2 || exact.size() > 3) throw std::invalid_argument("an exact vector is 2 or 3 rational strings");
  Vec3 v{0, 0, 0};
  for (size_t k = 0; k < exact.size(); ++k) {
    if (!exact[k].is_string()) throw std::invalid_argument("an exact coordinate is a string such as \"1/3\"");
    v[static_cast<int>(k)] = parse_rational(exact[k].get<std::string>());
  }
  return v;
}

}  // namespace apart
