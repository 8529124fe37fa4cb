// apart's JSON outputs as data: a vector is an array of numbers (doubles, for plotting and
// arithmetic) with its exact value beside it as an array of rational strings ("1/3", "-0.125"),
// under the same name with "_exact". Every output carries `schema`, the name and version of its
// JSON Schema in schemas/ (a field added keeps the version; one changed or removed bumps it).
#pragma once

#include "core/vector.h"

#include <nlohmann/json.hpp>

#include <string>

namespace apart {

inline constexpr const char* kPlanSchema = "apart-plan/2";
inline constexpr const char* kInspectSchema = "apart-inspect/2";
inline constexpr const char* kNdbgSchema = "apart-ndbg/3";
inline constexpr const char* kPrecedenceSchema = "apart-precedence/1";
inline constexpr const char* kTableSchema = "apart-table/1";
inline constexpr const char* kRunSchema = "apart-run/1";

// [x, y, z] (or [x, y] for a 2D assembly) as doubles, and as exact rational strings.
nlohmann::json vector_numbers(const Vec3& v, int dimension = 3);
nlohmann::json vector_exact(const Vec3& v, int dimension = 3);

// Puts `name` and `name_exact` into `object`.
void put_vector(nlohmann::json& object, const std::string& name, const Vec3& v, int dimension = 3);

// An exact vector back from its rational strings; std::invalid_argument when it is none.
Vec3 vector_from_exact(const nlohmann::json& exact);

}  // namespace apart
