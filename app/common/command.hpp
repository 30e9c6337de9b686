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

// a command-line value that must be a whole number in [lo, hi], written in decimal digits only
// (no sign, exponent or fraction: '-1', '1e20' and '3.5' are refused); throws graspgen::Error
// naming the flag, so the app exits 2
long long flagInteger(const std::string& flag, const std::string& value, long long lo, long long hi);

// runs f and turns graspgen::Error into a message on stderr and exit code 2 (bad input) or 1
int guarded(const std::function<int()>& f);

}  // namespace graspgen::app
