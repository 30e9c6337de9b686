// graspgen: offline grasp-list planner (Saut & Sidobre 2012).
//   graspgen JOB.yaml [--threads N] [--seed S] [--out DIR] [--quiet]   run a job ("run" subcommand)
//   graspgen inspect MESH ...                                           object surface model
//   graspgen hand-info HAND.yaml ...                                    hand model and workspaces
#include <CLI/CLI.hpp>
#include <cstring>
#include <iostream>

#include "common/command.hpp"
#include "graspgen/core/output_set.hpp"

using graspgen::app::commands;

int main(int argc, char** argv) {
  graspgen::installSignalCleanup();  // SIGINT/SIGTERM remove staged outputs and temporaries
  // "graspgen JOB.yaml" is short for "graspgen run JOB.yaml"
  std::string name = "run";
  int first = 1;
  if (argc > 1) {
    for (const auto& c : commands())
      if (c.name == argv[1]) { name = c.name; first = 2; }
  }
  if (argc > 1 && std::strcmp(argv[1], "--version") == 0) {
    std::cout << "graspgen " << GRASPGEN_VERSION << "\n";
    return 0;
  }
  if (argc < 2 || std::strcmp(argv[1], "-h") == 0 || std::strcmp(argv[1], "--help") == 0) {
    std::cout << "graspgen " << GRASPGEN_VERSION << ": dense grasp lists for multi-fingered hands\n\n"
              << "usage: graspgen JOB.yaml [--threads N] [--seed S] [--out DIR] [--quiet]\n"
              << "       graspgen COMMAND --help\n       graspgen --version\n\ncommands:\n";
    for (const auto& c : commands()) std::cout << "  " << c.name << "\t" << c.help << "\n";
    return argc < 2 ? 2 : 0;
  }
  for (const auto& c : commands()) {
    if (c.name != name) continue;
    CLI::App app(c.help, "graspgen " + c.name);
    auto run = c.setup(app);
    std::vector<std::string> args;
    for (int i = argc - 1; i >= first; --i) args.emplace_back(argv[i]);
    try {
      app.parse(args);
    } catch (const CLI::ParseError& e) {
      const int code = app.exit(e);
      return code == 0 ? 0 : 2;
    }
    return graspgen::app::guarded(run);
  }
  std::cerr << "error: unknown command '" << argv[1] << "' (fix: see graspgen --help)\n";
  return 2;
}
