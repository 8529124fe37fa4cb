// apart explode: the exploded view of a plan (lib/reports/exploded_view.h) from the command line.
#include "commands.h"
#include "pipeline_flags.h"
#include "terminal_report.h"

#include "core/error.h"
#include "pipeline/pipeline.h"
#include "pipeline/plan_check.h"
#include "planning/plan_file.h"
#include "reports/exploded_view.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>

namespace apart::cli {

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
  on_run(command, [o, step] {
    if (step->count() > 0 && o->view.png.empty() && o->view.svg.empty())
      throw CLI::ValidationError("--step", "chooses the step of a picture: give --png or --svg (the page itself has a step slider, and ?step=N)");
    Assembly assembly = load_input(o->flags.options().input, terminal_reporter());
    if (!std::filesystem::exists(o->plan)) throw_input_error(o->plan, 0, "cannot open the plan (write one with apart plan --json)");
    ExplodedViewOptions view = o->view;
    view.plan_path = o->plan;
    const PlanFile plan = read_plan_file(o->plan);
    check_plan_file(assembly, plan, o->plan, terminal_reporter());  // refuses a plan made for other parts or options
    for (const std::string& line : write_exploded_view(assembly, plan, view)) std::cout << line << "\n";
    return 0;
  });
}

}  // namespace apart::cli
