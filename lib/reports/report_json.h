// JSON pieces that several commands print the same way (schemas/common.schema.json).
#pragma once

#include <nlohmann/json.hpp>

namespace apart {
struct Assembly;
struct Contact;

// A contact between two parts: their names, the kind, its measure and an exact point on it.
nlohmann::json contact_json(const Assembly& assembly, const Contact& contact);

// The units of unexplained overlaps (pipeline/overlap_units.h): name, parts, exact overlap volume.
nlohmann::json overlap_units_json(const Assembly& assembly);

}  // namespace apart
