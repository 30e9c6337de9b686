#include "common/command.hpp"

#include <iostream>

#include "graspgen/core/error.hpp"

namespace graspgen::app {

std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}

long long flagInteger(const std::string& flag, const std::string& s, long long lo, long long hi) {
  bool digits = !s.empty() && s.size() <= 18;
  for (char c : s) digits = digits && c >= '0' && c <= '9';
  const long long v = digits ? std::stoll(s) : -1;
  if (!digits || v < lo || v > hi)
    throw graspgen::Error("", flag, "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + s + "'",
                          "choose a value in that range");
  return v;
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
