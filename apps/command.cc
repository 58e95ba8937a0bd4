#include "apps/command.h"

#include <array>
#include <iostream>
#include <string>

#include "apps/version.h"

namespace boresight::apps {

int RunAttitude(int argc, char** argv);
int RunResect(int argc, char** argv);
int RunSimulateFacade(int argc, char** argv);

namespace {

constexpr std::array<Command, 3> kCommands = {{
    {"attitude", "attitude of the box from its raw log (paper baseline or smoother)", RunAttitude},
    {"resect", "camera poses from control points (resection + bundle adjustment)", RunResect},
    {"simulate-facade", "write a simulated façade campaign with known truth", RunSimulateFacade},
}};

void PrintHelp(std::ostream& out) {
  out << "boresight " << kVersion
      << ": exterior orientation of photos from a GNSS/IMU box on the camera\n\n"
      << "usage: boresight <command> [options]   (boresight <command> --help for its options)\n\n"
      << "commands:\n";
  for (const Command& c : kCommands) {
    out << "  " << c.name << std::string(18 - c.name.size(), ' ') << c.summary << "\n";
  }
}

}  // namespace

std::span<const Command> Commands() { return kCommands; }

int Dispatch(int argc, char** argv) {
  if (argc < 2) {
    PrintHelp(std::cerr);
    return kExitUsage;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    PrintHelp(std::cout);
    return kExitOk;
  }
  if (name == "--version") {
    std::cout << "boresight " << kVersion << "\n";
    return kExitOk;
  }
  for (const Command& c : kCommands) {
    if (c.name == name) {
      try {
        return c.run(argc - 1, argv + 1);
      } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitInternal;
      }
    }
  }
  std::cerr << "boresight: unknown command '" << name << "'\n\n";
  PrintHelp(std::cerr);
  return kExitUsage;
}

}  // namespace boresight::apps
