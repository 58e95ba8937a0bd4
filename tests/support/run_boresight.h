// Runs the `boresight` binary of the build (BORESIGHT_BINARY) for integration tests, capturing
// its exit code and everything it printed.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace boresight::testing {

struct CommandResult {
  int exit_code = -1;  // the process's exit code, -1 when it did not exit normally
  std::string output;  // standard output and standard error
};

// Runs `boresight <arguments>`, writing its output to `folder`/run.log.
inline CommandResult RunBoresight(const std::string& arguments,
                                  const std::filesystem::path& folder) {
  const std::filesystem::path log = folder / "run.log";
  const std::string command =
      std::string(BORESIGHT_BINARY) + " " + arguments + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

}  // namespace boresight::testing
