#include "commands.h"

#include <CLI/CLI.hpp>

#include <map>

namespace apart::cli {
namespace {
std::map<const CLI::App*, std::function<int()>>& actions() {
  static std::map<const CLI::App*, std::function<int()>> table;
  return table;
}
}  // namespace

void on_run(CLI::App* command, std::function<int()> action) { actions()[command] = std::move(action); }

int run_selected(CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands())
    if (auto it = actions().find(sub); it != actions().end()) return it->second();
  return 1;
}

}  // namespace apart::cli
