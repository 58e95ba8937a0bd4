// The command table of the `boresight` binary: one entry per command, each implemented in its own
// file as `int RunX(int argc, char** argv)` returning a process exit code (ExitCode below).
#pragma once

#include <span>
#include <string_view>

namespace boresight::apps {

// Process exit codes shared by every command.
enum ExitCode : int {
  kExitOk = 0,
  kExitUsage = 2,        // bad command line or configuration
  kExitInputError = 3,   // an input file could not be read or is invalid
  kExitSolveFailed = 4,  // the inputs were read but no result could be computed
  kExitInternal = 70,    // an unexpected error (a bug): please report it
};

struct Command {
  std::string_view name;
  std::string_view summary;
  int (*run)(int argc, char** argv);  // argv[0] is the command name
};

// All commands, in the order `boresight --help` lists them.
std::span<const Command> Commands();

// Dispatches `boresight <command> ...`; prints help for no or an unknown command.
int Dispatch(int argc, char** argv);

}  // namespace boresight::apps
