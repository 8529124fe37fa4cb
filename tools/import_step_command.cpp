// apart import-step: STEP assembly to an assembly file with OFF meshes beside it, so that later
// stages and other machines never need OpenCASCADE. Repairs asked for are applied to the saved
// meshes; a clearance is recorded in the file and applied whenever it is loaded.
#include "commands.h"
#include "pipeline_flags.h"
#include "terminal_report.h"

#include "model/assembly_io.h"
#include "pipeline/pipeline.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <sstream>
#include <memory>

namespace apart::cli {

void add_import_step_command(CLI::App& app) {
  auto* command = app.add_subcommand("import-step", "convert a STEP assembly into an assembly file with meshes");
  struct Options {
    explicit Options(CLI::App& command) : flags(command, {OptionGroup::input}) {}
    PipelineFlags flags;
    std::string output;
  };
  auto o = std::make_shared<Options>(*command);
  command->add_option("output", o->output, "assembly file to write (.yaml); meshes go to <stem>-meshes/")->required();
  on_run(command, [o] {
    InputOptions input = o->flags.options().input;
    std::optional<Rational> clearance = input.clearance;
    input.clearance.reset();  // recorded, not applied: the saved meshes stay as tessellated
    Assembly assembly = load_input(input, terminal_reporter());
    assembly.clearance = clearance;
    save_assembly(assembly, o->output);
    size_t triangles = 0;
    for (const Part& p : assembly.parts) triangles += p.triangle_count();
    std::ostringstream line;
    line << assembly.parts.size() << " parts, " << triangles << " triangles at deflection " << input.deflection.value_or(InputOptions::kDefaultDeflection) << " mm / "
         << input.angular.value_or(InputOptions::kDefaultAngular) << " rad -> " << o->output;
    terminal_reporter().message("import-step", line.str());
    return 0;
  });
}

}  // namespace apart::cli
