#include "common/command.hpp"

#include <iostream>

#include "graspgen/core/error.hpp"

namespace graspgen::app {

std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}

int guarded(const std::function<int()>& f) {
  try {
    return f();
  } catch (const graspgen::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return e.kind() == graspgen::ErrorKind::BadInput ? 2 : 1;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace graspgen::app
