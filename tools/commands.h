// The subcommands of the apart tool. Each registers itself on the app with its options as
// values owned by its action, and runs when selected. Flags and printing only: the work is
// the library's (lib/pipeline, lib/experiments).
#pragma once

#include <functional>

namespace CLI {
class App;
}  // namespace CLI

namespace apart {
struct Reporter;
}  // namespace apart

namespace apart::cli {

void add_inspect_command(CLI::App& app);
void add_import_step_command(CLI::App& app);
void add_ndbg_command(CLI::App& app);
void add_plan_command(CLI::App& app);
void add_solvers_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_precedence_command(CLI::App& app);
void add_store_commands(CLI::App& app);  // merge, table, plot
void add_explode_command(CLI::App& app);

// Registers the action of a subcommand; run_selected runs the one the user chose.
void on_run(CLI::App* command, std::function<int()> action);
int run_selected(CLI::App& app);

}  // namespace apart::cli
