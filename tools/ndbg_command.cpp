// apart ndbg: the non-directional blocking graph. Direction cells (or a finite direction set),
// each part's free directions, the distinct directional blocking graphs, and whether any
// subassembly can be separated by one translation.
#include "commands.h"
#include "option_spelling_stream.h"
#include "pipeline_flags.h"
#include "terminal_report.h"

#include "pipeline/pipeline.h"

#include "blocking/sphere_picture.h"
#include "core/error.h"
#include "core/output_file.h"
#include "reports/ndbg_report.h"

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <iostream>
#include <sstream>

namespace apart::cli {
namespace {

struct Options {
  explicit Options(CLI::App& command) : flags(command, {OptionGroup::input, OptionGroup::table}) {}
  PipelineFlags flags;
  bool json = false, strict = false;
  std::string svg, part;
};

int run(const Options& o) {
  const Reporter report = terminal_reporter();
  const PipelineOptions options = o.flags.options_with_input_defaults(o.strict, false, report);
  Assembly assembly = load_input(options.input, report);
  Engine engine_used = Engine::automatic;
  BlockingTable table = build_table(assembly, options.table, options.input.path, report, &engine_used);
  const PartSet everything = all_parts(table.part_count());
  const NdbgReport ndbg = ndbg_report(assembly, table, engine_used == Engine::meshes, engine_name(engine_used));
  if (!o.json) std::cout << to_text(ndbg);
  if (!o.svg.empty()) {
    if (o.part.empty()) throw_input_error(options.input.path, 0, "--svg draws one part's directions: give --part NAME");
    auto p = std::find(table.part_names().begin(), table.part_names().end(), o.part);
    if (p == table.part_names().end()) throw_input_error(options.input.path, 0, "unknown part '" + o.part + "'");
    std::ostringstream svg;
    write_sphere_svg(svg, table, static_cast<size_t>(p - table.part_names().begin()), everything, Scope::global,
                     o.part + " in " + assembly.source);
    write_output_file(o.svg, svg.str(), "picture");
  }
  if (o.json) print_json_document(to_json(ndbg));
  return 0;
}

}  // namespace

void add_ndbg_command(CLI::App& app) {
  auto* command = app.add_subcommand("ndbg", "exact blocking: direction cells, free directions, blocking graphs");
  auto o = std::make_shared<Options>(*command);
  command->add_flag("--json", o->json, "print the result as JSON");
  command->add_flag("--strict", o->strict,
                    "no defaults fitted to the input (a bare STEP file otherwise gets joints inferred, every repair, a clearance "
                    "from its chord error and the CAD and cube directions)");
  command->add_option("--svg", o->svg, "draw one part's free directions on the Gaussian sphere (with --part)");
  command->add_option("--part", o->part, "the part drawn by --svg [--svg]")->needs("--svg");
  on_run(command, [o] { return run(*o); });
}

}  // namespace apart::cli
