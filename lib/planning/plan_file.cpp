#include "planning/plan_file.h"

#include "core/error.h"
#include "core/input_file.h"
#include "planning/json_values.h"

#include <nlohmann/json.hpp>

namespace apart {
namespace {

// A vector of a step: the exact rational strings of schema 2 (`direction_exact`), or the text
// "(x, y, z)" of plans written before it.
Vec3 vector_field(const nlohmann::json& step, const char* field, const std::string& where, const std::string& path) {
  const std::string exact = std::string(field) + "_exact";
  try {
    Vec3 v;
    if (step.contains(exact)) {
      v = vector_from_exact(step[exact]);
    } else {
      if (!step[field].is_string()) throw std::invalid_argument("expected \"" + exact + "\" (rational strings) or the text \"(x, y, z)\"");
      v = parse_vector_text(step[field].get<std::string>());
    }
    if (is_zero(v)) throw std::invalid_argument("the zero vector is not a direction");
    return v;
  } catch (const std::invalid_argument& e) {
    throw_input_error(path, 0, where + ": bad " + field + ": " + e.what());
  }
}

}  // namespace

PlanFile parse_plan_json(const std::string& text, const std::string& path) {
  nlohmann::json file = nlohmann::json::parse(text, nullptr, false);
  if (file.is_discarded() || !file.is_object() || !file.contains("plan")) throw_input_error(path, 0, "not a plan from apart plan --json");
  // A schema apart does not know is refused, not read as if it were one it knows (issue 34).
  if (file.contains("schema") && !(file["schema"].is_string() && (file["schema"] == "apart-plan/1" || file["schema"] == "apart-plan/2")))
    throw_input_error(path, 0, "plan schema " + file["schema"].dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) +
                                   " is not one this apart reads (apart-plan/1, apart-plan/2)");
  const nlohmann::json& plan = file["plan"];
  if (plan.is_null()) throw_input_error(path, 0, "the plan file holds no plan (the problem had none)");
  if (!plan.is_object() || !plan.contains("steps") || !plan["steps"].is_array())
    throw_input_error(path, 0, "the plan needs 'steps', a list (as apart plan --json writes)");
  PlanFile out;
  if (file.contains("fixed")) {
    if (!file["fixed"].is_array()) throw_input_error(path, 0, "'fixed' must be a list of part names");
    for (const auto& name : file["fixed"]) {
      if (!name.is_string()) throw_input_error(path, 0, "'fixed' must be a list of part names");
      out.fixed.push_back(name.get<std::string>());
    }
  }
  if (file.contains("input") && file["input"].is_object()) {
    for (const char* part : {"defaults", "options"}) {
      if (!file["input"].contains(part)) continue;
      const nlohmann::json& recorded = file["input"][part];
      const std::string what = std::string("input.") + part;
      if (!recorded.is_object()) throw_input_error(path, 0, "'" + what + "' must map option keys to lists of values");
      for (const auto& [key, values] : recorded.items()) {
        std::vector<std::string> list;
        if (!values.is_array()) throw_input_error(path, 0, "'" + what + "." + key + "' must be a list of values");
        for (const auto& v : values) {
          if (!v.is_string()) throw_input_error(path, 0, "'" + what + "." + key + "' must be a list of strings");
          list.push_back(v.get<std::string>());
        }
        out.input_options.emplace_back(key, std::move(list));
      }
    }
  }
  for (size_t k = 0; k < plan["steps"].size(); ++k) {
    const nlohmann::json& step = plan["steps"][k];
    const std::string where = "step " + std::to_string(k + 1);
    if (!step.is_object()) throw_input_error(path, 0, where + " is not an object");
    if (!step.contains("part") || !step["part"].is_string()) throw_input_error(path, 0, where + " needs 'part' as a string");
    if (!step.contains("direction") && !step.contains("direction_exact")) throw_input_error(path, 0, where + " needs 'direction'");
    for (const char* field : {"tool", "motion"})
      if (step.contains(field) && !step[field].is_string()) throw_input_error(path, 0, where + ": '" + field + "' must be a string");
    PlanFileStep s;
    s.part = step["part"].get<std::string>();
    if (step.contains("moving")) {
      if (!step["moving"].is_array() || step["moving"].empty()) throw_input_error(path, 0, where + ": 'moving' must be a list of part names");
      for (const auto& m : step["moving"]) {
        if (!m.is_string()) throw_input_error(path, 0, where + ": 'moving' must be a list of part names");
        s.moving.push_back(m.get<std::string>());
      }
    } else {
      s.moving = {s.part};
    }
    s.direction = vector_field(step, "direction", where, path);
    if (step.contains("first_move") || step.contains("first_move_exact")) s.first_move = vector_field(step, "first_move", where, path);
    s.tool = step.value("tool", "");
    s.motion = step.value("motion", to_string(s.direction));
    out.steps.push_back(std::move(s));
  }
  return out;
}

PlanFile read_plan_file(const std::string& path) { return parse_plan_json(read_input_file(path, "plan file"), path); }

}  // namespace apart
