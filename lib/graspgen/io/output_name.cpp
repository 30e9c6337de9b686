#include "graspgen/io/output_name.hpp"

#include "graspgen/core/error.hpp"
#include "graspgen/core/input_file.hpp"

namespace graspgen {

void checkOutputName(const std::string& name, const std::string& file, const std::string& where) {
  bool plain = !name.empty() && name.size() <= 200 && name != "." && name != ".." && isValidUtf8(name);
  for (unsigned char c : name) plain = plain && c >= 0x20 && c != 0x7f && c != '/' && c != '\\';
  if (!plain)
    throw Error(file, where, "expected a plain file stem (valid UTF-8, at most 200 bytes, no '/', no control characters), got '" +
                                 (isValidUtf8(name) ? name : std::string("<invalid UTF-8>")) + "'",
                "write e.g. name: mug_sah");
}

}  // namespace graspgen
