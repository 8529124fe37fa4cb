// apart inspect: what an assembly holds and whether it is valid, decided exactly.
#include "commands.h"
#include "option_spelling_stream.h"
#include "pipeline_flags.h"
#include "terminal_report.h"

#include "geometry/check_assembly.h"
#include "pipeline/pipeline.h"
#include "reports/inspect_report.h"

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>

namespace apart::cli {

void add_inspect_command(CLI::App& app) {
  auto* command = app.add_subcommand("inspect", "load an assembly, check it exactly and say what it holds");
  struct Options {
    explicit Options(CLI::App& command) : flags(command, {OptionGroup::input}, true, false) {}
    PipelineFlags flags;
    bool json = false, no_contacts = false, strict = false;
  };
  auto o = std::make_shared<Options>(*command);
  command->add_flag("--json", o->json, "print the report as JSON");
  command->add_flag("--no-contacts", o->no_contacts, "skip contact classification (faster on large CAD)");
  command->add_flag("--strict", o->strict, "no defaults for a bare STEP input: the file as it is (joints, repairs, clearance, overlaps as given)");
  on_run(command, [o] {
    const bool json = o->json;
    auto start = std::chrono::steady_clock::now();
    const Reporter report = terminal_reporter();
    // A bare STEP file is inspected as plan takes it (pipeline/input_defaults.h) unless --strict.
    InputOptions input = o->flags.options_with_input_defaults(o->strict, false, report).input;
    input.overlap_memo = std::make_shared<OverlapMemo>();  // the joints' check, then this one
    Assembly assembly = load_input(input, report);
    CheckOptions options;
    options.contacts = !o->no_contacts;
    options.report = report;
    options.memo = input.overlap_memo.get();
    AssemblyCheck check = check_assembly(assembly, options);
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const InspectReport inspected{assembly, check, seconds};
    if (json) print_json_document(to_json(inspected));
    else std::cout << to_text(inspected);
    if (!check.valid()) std::cerr << "apart: error: " << assembly.source << ": " << check.findings.size() << " defects\n";
    return check.valid() ? 0 : 1;
  });
}

}  // namespace apart::cli
