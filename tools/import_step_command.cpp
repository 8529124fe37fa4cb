// apart import-step: STEP assembly to an assembly file with OFF meshes beside it, so that later
// stages and other machines never need OpenCASCADE. Repairs asked for are applied to the saved
// meshes; a clearance is recorded in the file and applied whenever it is loaded.
#include "commands.h"
#include "input.h"

#include "model/assembly_io.h"

#include <iostream>

namespace apart::cli {

void add_import_step_command(CLI::App& app) {
  auto* command = app.add_subcommand("import-step", "convert a STEP assembly into an assembly file with meshes");
  static InputOptions input;
  static std::string output;
  add_input_options(*command, input);
  command->add_option("output", output, "assembly file to write (.yaml); meshes go to <stem>-meshes/")->required();
  on_run(command, [] {
    InputOptions keep_clearance = input;
    keep_clearance.clearance.clear();
    Assembly assembly = load_input(keep_clearance);
    assembly.clearance = input.clearance;
    save_assembly(assembly, output);
    size_t triangles = 0;
    for (const Part& p : assembly.parts) triangles += p.triangle_count();
    std::cerr << "import-step: " << assembly.parts.size() << " parts, " << triangles << " triangles at deflection "
              << input.deflection << " mm / " << input.angular << " rad -> " << output << "\n";
    return 0;
  });
}

}  // namespace apart::cli
