#pragma once
// Shortest text that reads back to the same double: outputs are exact and byte-stable.
#include <string>

namespace graspgen {

std::string formatDouble(double v);

// C99 hex float (printf "%a"): every bit of v, for files read back by graspgen (workspace cache,
// shard parts), where a merge or a cache hit must see the very doubles that were written
std::string formatHexDouble(double v);

}  // namespace graspgen
