// libFuzzer harness: the grasp-list reader (io/grasp_list.cpp). The input's closing check line is
// recomputed for half of the inputs (first byte odd), so the fuzzer also reaches the YAML part
// behind the digest.
#include "fuzz_common.hpp"
#include "graspgen/io/grasp_list.hpp"

namespace {
std::string fnvHex(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) { h ^= c; h *= 0x100000001b3ULL; }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] & 1) {
    // re-seal: drop any closing line, count the '  - rank:' items, append a valid one
    const std::size_t at = text.rfind("\ncheck: {grasps: ");
    if (at != std::string::npos) text.resize(at + 1);
    std::size_t n = 0;
    for (std::size_t k = text.find("\n  - rank:"); k != std::string::npos; k = text.find("\n  - rank:", k + 1)) ++n;
    text += "check: {grasps: " + std::to_string(n) + ", digest: \"" + fnvHex(text) + "\"}\n";
  }
  const std::string p = fuzz::writeFile("list.yaml", text.data(), text.size());
  fuzz::expectReturnOrBadInput([&] { graspgen::readGraspList(p); });
  return 0;
}
