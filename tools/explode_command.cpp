// apart explode: the exploded view of a plan (lib/reports/exploded_view.h) from the command line.
#include "commands.h"
#include "pipeline_flags.h"
#include "terminal_report.h"

#include "core/error.h"
#include "pipeline/option_schema.h"
#include "pipeline/pipeline.h"
#include "pipeline/plan_check.h"
#include "planning/plan_file.h"
#include "reports/exploded_view.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>

namespace apart::cli {

namespace {

// The input options the plan records (issue 35: inspect -> plan -> explode needs no option twice),
// applied under the ones given now: a given option wins, with a note where it differs.
PipelineOptions recorded_input_options(const PlanFile& plan, const PipelineFlags& flags, const std::string& plan_path,
                                       const Reporter& report) {
  PipelineOptions base;
  std::string applied, overridden;
  auto written = [](const std::vector<std::string>& values) {
    std::string text;
    for (const std::string& v : values) text += (text.empty() ? "" : ",") + v;
    return text;
  };
  for (const auto& [key, values] : plan.input_options) {
    const OptionSpec* spec = find_option_by_key(key);
    if (!spec || spec->group != OptionGroup::input) continue;  // the table's and the planner's are the plan's own business
    const std::string flag = spec->flag + (spec->arity == OptionArity::flag ? "" : " " + written(values));
    if (flags.given(key)) {
      for (const auto& [given_key, given_values] : flags.given_values())
        if (given_key == key && given_values != values) overridden += (overridden.empty() ? "" : ", ") + flag;
      continue;
    }
    spec->apply(base, values, plan_path + " (input options)");
    applied += (applied.empty() ? "" : " ") + flag;
  }
  if (!applied.empty()) report.message("explode", "the plan's input options: " + applied + " (given again, an option wins)");
  if (!overridden.empty()) report.message("explode", "the plan was made with " + overridden + "; the options given now win");
  return base;
}

}  // namespace

void add_explode_command(CLI::App& app) {
  auto* command = app.add_subcommand("explode", "the exploded view of a plan as a glTF 2.0 scene with its animation");
  struct Options {
    explicit Options(CLI::App& command) : flags(command, {OptionGroup::input}, true, false) {}
    PipelineFlags flags;
    std::string plan;
    ExplodedViewOptions view;
  };
  auto o = std::make_shared<Options>(*command);
  command->add_option("plan", o->plan, "the plan, from apart plan --json")->required();
  command->add_option("--out", o->view.out, "output folder (exploded.gltf, index.html)")->required();
  command->add_option("--png", o->view.png, "also a picture of the page through headless Chromium");
  command->add_option("--svg", o->view.svg, "2D assemblies: the exploded view as SVG, parts captioned with their step");
  CLI::Option* step = command->add_option("--step", o->view.step, "the step the pictures show (default: the last) [--png, --svg]");
  CLI::Option* frame = command->add_option("--frame", o->view.frame,
                                           "what the PNG frames: product (at least half the frame; parts out long before may "
                                           "go beyond its edge) or all (every part: an overview) [--png]")
                           ->check(CLI::IsMember({"product", "all"}));
  on_run(command, [o, step, frame] {
    if (frame->count() > 0 && o->view.png.empty())
      throw CLI::ValidationError("--frame", "chooses what a PNG frames: give --png (the page itself takes ?frame=all)");
    if (step->count() > 0 && o->view.png.empty() && o->view.svg.empty())
      throw CLI::ValidationError("--step", "chooses the step of a picture: give --png or --svg (the page itself has a step slider, and ?step=N)");
    if (!std::filesystem::exists(o->plan)) throw_input_error(o->plan, 0, "cannot open the plan (write one with apart plan --json)");
    const PlanFile plan = read_plan_file(o->plan);
    const Reporter report = terminal_reporter();
    Assembly assembly = load_input(o->flags.options(recorded_input_options(plan, o->flags, o->plan, report)).input, report);
    ExplodedViewOptions view = o->view;
    view.plan_path = o->plan;
    check_plan_file(assembly, plan, o->plan, terminal_reporter());  // refuses a plan made for other parts or options
    for (const std::string& line : write_exploded_view(assembly, plan, view)) std::cout << line << "\n";
    return 0;
  });
}

}  // namespace apart::cli
