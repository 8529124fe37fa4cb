// apart import-step: STEP assembly to an assembly file with OFF meshes beside it, so that later
// stages and other machines never need OpenCASCADE.
#include "commands.h"

#include "model/assembly_io.h"
#ifdef APART_WITH_STEP
#include "step/step_import.h"
#endif

#include "core/error.h"

#include <iostream>

namespace apart::cli {

void add_import_step_command(CLI::App& app) {
  auto* command = app.add_subcommand("import-step", "convert a STEP assembly into an assembly file with meshes");
  static std::string input, output;
  static double deflection = 0.5, angular = 0.5;
  command->add_option("step", input, "STEP file")->required();
  command->add_option("output", output, "assembly file to write (.yaml); meshes go to <stem>-meshes/")->required();
  command->add_option("--deflection", deflection, "linear tessellation tolerance, mm")->capture_default_str();
  command->add_option("--angular", angular, "angular tessellation tolerance, radians")->capture_default_str();
  on_run(command, [] {
#ifdef APART_WITH_STEP
    StepImportOptions options;
    options.linear_deflection = deflection;
    options.angular_deflection = angular;
    options.progress = true;
    StepImportReport report;
    Assembly assembly = import_step(input, options, &report);
    save_assembly(assembly, output);
    std::cerr << "import-step: " << report.instances << " parts (" << report.products << " products), "
              << report.triangles << " triangles at deflection " << deflection << " mm / " << angular
              << " rad; read " << report.read_seconds << " s, tessellated " << report.tessellate_seconds << " s -> "
              << output << "\n";
    return 0;
#else
    throw_input_error(input, 0, "this build of apart has no STEP support");
#endif
  });
}

}  // namespace apart::cli
