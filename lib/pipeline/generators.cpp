#include "pipeline/generators.h"

#include "core/error.h"
#include "datasets/families.h"
#include "datasets/random_cells.h"
#include "datasets/random_precedence.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <set>

namespace apart {
namespace {

const std::map<std::string, std::map<std::string, std::string>>& families() {
  // family -> parameter -> default
  static const std::map<std::string, std::map<std::string, std::string>> all = {
      {"cube_grid", {{"k", "3"}}},
      {"cylinders", {{"n", "8"}, {"sides", "25"}, {"layout", "row"}}},
      {"plate_stack", {{"n", "2"}}},
      {"bolted_plates", {{"plates", "3"}, {"bolts", "8"}}},
      {"woodpile", {{"n", "6"}, {"length", "6"}}},
      {"log_cabin", {{"n", "6"}, {"length", "7"}}},
      {"stick_maze", {{"peg_sides", "4"}, {"interlocked", "true"}, {"pegs", "tight"}}},
      {"random_cells", {{"cells", "5"}, {"parts", "4"}, {"axis_aligned", "false"}, {"rotate", "false"}, {"seed", "1"}}},
      {"random_precedence", {{"parts", "10"}, {"directions", "6"}, {"density", "0.2"}, {"tools", "3"}, {"seed", "1"}, {"one_dependent", "false"}, {"targets", "0"}}},
  };
  return all;
}

class Values {
 public:
  Values(const GeneratorConfig& g, std::string where) : where_(std::move(where)) {
    auto f = families().find(g.family);
    if (f == families().end()) {
      std::string valid;
      for (const auto& [name, _] : families()) valid += (valid.empty() ? "" : ", ") + name;
      throw_input_error(where_, 0, "unknown generator family '" + g.family + "' (valid: " + valid + ")");
    }
    values_ = f->second;
    for (const auto& [k, v] : g.params) {
      if (!values_.count(k)) {
        std::string valid;
        for (const auto& [name, _] : f->second) valid += (valid.empty() ? "" : ", ") + name;
        throw_input_error(where_, 0, "generator " + g.family + " has no parameter '" + k + "' (valid: " + valid + ")");
      }
      values_[k] = v;
    }
  }
  long integer(const std::string& k, long min, long max) const {
    return static_cast<long>(parsed(k, static_cast<double>(min), static_cast<double>(max), true));
  }
  double real(const std::string& k, double min, double max) const { return parsed(k, min, max, false); }
  const std::string& choice(const std::string& k, const std::vector<std::string>& valid) const {
    const std::string& v = values_.at(k);
    if (std::find(valid.begin(), valid.end(), v) != valid.end()) return v;
    std::string list;
    for (const std::string& name : valid) list += (list.empty() ? "" : ", ") + name;
    throw_input_error(where_, 0, "generator parameter '" + k + "' needs one of " + list + ", got '" + v + "'");
  }
  bool boolean(const std::string& k) const {
    const std::string& v = values_.at(k);
    if (v == "true") return true;
    if (v == "false") return false;
    throw_input_error(where_, 0, "generator parameter '" + k + "' needs true or false, got '" + v + "'");
  }

 private:
  // The whole text as a number (an integer where asked) inside [min, max], or an error naming it.
  double parsed(const std::string& k, double min, double max, bool integral) const {
    const std::string& v = values_.at(k);
    size_t used = 0;
    double x = 0;
    try {
      x = std::stod(v, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != v.size() || x < min || x > max || (integral && x != std::floor(x))) {
      std::ostringstream range;
      range << "[" << min << ", " << max << "]";
      throw_input_error(where_, 0, "generator parameter '" + k + "' needs " + (integral ? "an integer" : "a number") + " in " +
                                       range.str() + ", got '" + v + "'");
    }
    return x;
  }

  std::string where_;
  std::map<std::string, std::string> values_;
};

}  // namespace

bool is_precedence_family(const std::string& family) { return family == "random_precedence"; }

std::string generator_name(const GeneratorConfig& g) {
  std::string out = g.family + "(";
  bool first = true;
  for (const auto& [k, v] : g.params) out += (first ? "" : ", ") + k + "=" + v, first = false;
  return out + ")";
}

Assembly generate_assembly(const GeneratorConfig& g, const std::string& where) {
  Values v(g, where);
  if (g.family == "cube_grid") return datasets::cube_grid(static_cast<int>(v.integer("k", 1, 47)));
  if (g.family == "cylinders") {
    Assembly a = datasets::cylinders(static_cast<int>(v.integer("n", 1, 200)), static_cast<int>(v.integer("sides", 3, 400)),
                                     v.choice("layout", {"row", "stack"}) == "row" ? datasets::CylinderLayout::row : datasets::CylinderLayout::stack);
    a.source = generator_name(g);
    return a;
  }
  if (g.family == "plate_stack") return datasets::plate_stack(static_cast<int>(v.integer("n", 1, 12)));
  if (g.family == "bolted_plates")
    return datasets::bolted_plates(static_cast<int>(v.integer("plates", 1, 200)), static_cast<int>(v.integer("bolts", 1, 32)));
  if (g.family == "woodpile") return datasets::woodpile(static_cast<int>(v.integer("n", 1, 60)), static_cast<int>(v.integer("length", 1, 40)));
  if (g.family == "log_cabin") return datasets::log_cabin(static_cast<int>(v.integer("n", 1, 60)), static_cast<int>(v.integer("length", 7, 40)));
  if (g.family == "stick_maze") {
    Assembly a = datasets::stick_maze(static_cast<int>(v.integer("peg_sides", 3, 32)), v.boolean("interlocked"),
                                      v.choice("pegs", {"tight", "loose_decimal"}) == "tight" ? datasets::PegFit::tight_integer
                                                                                             : datasets::PegFit::loose_decimal);
    a.source = generator_name(g);
    return a;
  }
  if (g.family == "random_cells") {
    std::mt19937 rng(static_cast<unsigned>(v.integer("seed", 0, 1L << 31)));
    Assembly a = datasets::random_assembly(rng, {static_cast<int>(v.integer("cells", 1, 40)), static_cast<int>(v.integer("parts", 1, 40)),
                                                 v.boolean("axis_aligned"), v.boolean("rotate")});
    a.source = generator_name(g);
    return a;
  }
  throw_input_error(where, 0, "generator family '" + g.family + "' gives a precedence model, not an assembly");
}

PrecedenceModel generate_precedence(const GeneratorConfig& g, const std::string& where) {
  Values v(g, where);
  datasets::RandomPrecedenceOptions o;
  o.parts = static_cast<size_t>(v.integer("parts", 1, 5000));
  o.directions = static_cast<size_t>(v.integer("directions", 1, 26));
  o.density = v.real("density", 0, 1);
  o.tools = static_cast<size_t>(v.integer("tools", 1, 64));
  o.seed = static_cast<unsigned>(v.integer("seed", 0, 1L << 31));
  o.one_dependent = v.boolean("one_dependent");
  o.targets = static_cast<size_t>(v.integer("targets", 0, 5000));
  if (o.targets > o.parts) throw_input_error(where, 0, "random_precedence: targets exceeds parts");
  return datasets::random_precedence(o);
}

void check_generator(const GeneratorConfig& g, const std::string& where) {
  if (is_precedence_family(g.family)) generate_precedence(g, where);
  else generate_assembly(g, where);  // cheap: the families are boxes
}

}  // namespace apart
