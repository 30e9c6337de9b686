#pragma once
// Shortest text that reads back to the same double: outputs are exact and byte-stable.
#include <string>

namespace graspgen {

std::string formatDouble(double v);

}  // namespace graspgen
