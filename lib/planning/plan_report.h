// A solve result for people (a table of steps) and for programs (JSON).
#pragma once

#include "planning/plan.h"

#include <nlohmann/json.hpp>

#include <ostream>

namespace apart {

void print_plan(std::ostream& out, const Problem& problem, const SolveResult& result);
nlohmann::json plan_json(const Problem& problem, const SolveResult& result);
nlohmann::json stats_json(const Stats& stats);
// The removal order as part names, "a, b, c".
std::string sequence_text(const Problem& problem, const Plan& plan);

}  // namespace apart
