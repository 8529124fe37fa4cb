// Child processes without a shell (issue 34). A program is started with an argument vector
// (posix_spawnp), never a command line, so no file name, part name or other datum can become a
// command; its output goes to files, never through the terminal.
#pragma once

#include <string>
#include <vector>

namespace apart {

// Whether `name` is an executable regular file in a folder of PATH.
bool program_on_path(const std::string& name);

struct ProgramRun {
  bool started = false;  // false: not found or not startable
  int exit_code = -1;    // the program's exit status (128 + N when killed by signal N)
};

// Runs argv[0] (looked up on PATH) with the other arguments, stdin from /dev/null, stdout and
// stderr into the given files (empty: /dev/null), and waits for it.
ProgramRun run_program(const std::vector<std::string>& argv, const std::string& stdout_path = "", const std::string& stderr_path = "");

// A path as a program's argument: one starting with '-' would read as an option, so it gets "./".
std::string path_argument(const std::string& path);

}  // namespace apart
