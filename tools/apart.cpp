// apart: exact disassembly planning from geometry. Subcommands live in their own files.
#include "commands.h"
#include "option_spelling_stream.h"
#include "terminal_report.h"

#include "core/error.h"

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
  // Library messages name options by their config keys; here they read as flags.
  apart::cli::spell_options_on_output(apart::OptionSpelling::command_line);
  CLI::App app{"apart: plans how to take a mechanical product apart from its exact geometry"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "apart 0.1.0");
  bool quiet = false;
  app.add_flag("--quiet,-q", quiet, "no progress and no messages on stderr (errors still are); before or after the subcommand");
  app.fallthrough();  // so that `apart plan FILE --quiet` reaches the flag above
  apart::cli::add_inspect_command(app);
  apart::cli::add_import_step_command(app);
  apart::cli::add_ndbg_command(app);
  apart::cli::add_plan_command(app);
  apart::cli::add_solvers_command(app);
  apart::cli::add_run_command(app);
  apart::cli::add_precedence_command(app);
  apart::cli::add_store_commands(app);
  apart::cli::add_explode_command(app);
  try {
    app.parse(argc, argv);
    apart::cli::set_quiet(quiet);
    const int code = apart::cli::run_selected(app);
    // A full disk or a closed pipe on stdout: the output is not there, so neither is success.
    errno = 0;
    std::cout.flush();
    if (!std::cout) {
      std::cerr << "apart: error: cannot write the output: " << std::strerror(errno ? errno : EIO) << "\n";
      return 2;
    }
    return code;
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error exits 2, as the exit-code table of docs/commands.md says
    // (CLI11's own codes, 104-109, would read as something else).
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const apart::InputError& e) {
    std::cerr << "apart: error: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user gave that the system cannot follow (a symbolic-link loop, a folder without
    // permission): their file, not a bug (issue 34).
    std::cerr << "apart: error: " << e.path1().string() << ": " << e.code().message() << "\n";
    return 2;
  } catch (const apart::LimitError& e) {
    std::cerr << "apart: stopped: " << e.what() << "\n";
    return 5;
  } catch (const std::exception& e) {
    std::cerr << "apart: internal error: " << e.what() << "\n";
    return 3;
  }
}
