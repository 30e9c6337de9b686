#pragma once
// Subcommands of an app register themselves (one file per subcommand, no central list to edit).
#include <functional>
#include <string>
#include <vector>

namespace CLI { class App; }

namespace graspgen::app {

struct Command {
  std::string name;
  std::string help;
  // adds the subcommand's options to sub; returns the function that runs it (exit code)
  std::function<std::function<int()>(CLI::App& sub)> setup;
};

std::vector<Command>& commands();

struct Register {
  explicit Register(Command c) { commands().push_back(std::move(c)); }
};

// runs f and turns graspgen::Error into a message on stderr and exit code 2 (bad input) or 1
int guarded(const std::function<int()>& f);

}  // namespace graspgen::app
