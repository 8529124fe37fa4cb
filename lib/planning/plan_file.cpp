#include "planning/plan_file.h"

#include "core/error.h"
#include "core/input_file.h"

#include <nlohmann/json.hpp>

namespace apart {
namespace {

Vec3 vector_field(const nlohmann::json& step, const char* field, const std::string& where, const std::string& path) {
  const std::string text = step[field].get<std::string>();
  try {
    Vec3 v = parse_vector_text(text);
    if (is_zero(v)) throw std::invalid_argument("the zero vector is not a direction");
    return v;
  } catch (const std::invalid_argument& e) {
    throw_input_error(path, 0, where + ": bad " + field + " '" + text + "': " + e.what());
  }
}

}  // namespace

PlanFile parse_plan_json(const std::string& text, const std::string& path) {
  nlohmann::json file = nlohmann::json::parse(text, nullptr, false);
  if (file.is_discarded() || !file.is_object() || !file.contains("plan")) throw_input_error(path, 0, "not a plan from apart plan --json");
  const nlohmann::json& plan = file["plan"];
  if (plan.is_null()) throw_input_error(path, 0, "the plan file holds no plan (the problem had none)");
  if (!plan.is_object() || !plan.contains("steps") || !plan["steps"].is_array())
    throw_input_error(path, 0, "the plan needs 'steps', a list (as apart plan --json writes)");
  PlanFile out;
  for (size_t k = 0; k < plan["steps"].size(); ++k) {
    const nlohmann::json& step = plan["steps"][k];
    const std::string where = "step " + std::to_string(k + 1);
    if (!step.is_object()) throw_input_error(path, 0, where + " is not an object");
    for (const char* field : {"part", "direction"})
      if (!step.contains(field) || !step[field].is_string()) throw_input_error(path, 0, where + " needs '" + field + "' as a string");
    for (const char* field : {"first_move", "tool", "motion"})
      if (step.contains(field) && !step[field].is_string()) throw_input_error(path, 0, where + ": '" + field + "' must be a string");
    PlanFileStep s;
    s.part = step["part"].get<std::string>();
    s.direction = vector_field(step, "direction", where, path);
    if (step.contains("first_move")) s.first_move = vector_field(step, "first_move", where, path);
    s.tool = step.value("tool", "");
    s.motion = step.value("motion", step["direction"].get<std::string>());
    out.steps.push_back(std::move(s));
  }
  return out;
}

PlanFile read_plan_file(const std::string& path) { return parse_plan_json(read_input_file(path, "plan file"), path); }

}  // namespace apart
