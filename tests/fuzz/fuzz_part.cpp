// libFuzzer harness: the shard part reader (grasp/grasp_part.cpp). The closing check line is
// recomputed for half of the inputs (first byte odd), so the fuzzer also reaches the body behind
// the digest.
#include "fuzz_common.hpp"
#include "graspgen/core/digest.hpp"
#include "graspgen/grasp/grasp_part.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] & 1) {
    // re-seal: drop any closing line, count the 'grasp ' lines, append a valid one
    const std::size_t at = text.rfind("\ncheck grasps ");
    if (at != std::string::npos) text.resize(at + 1);
    if (!text.empty() && text.back() != '\n') text += '\n';
    std::size_t n = text.compare(0, 6, "grasp ") == 0;
    for (std::size_t k = text.find("\ngrasp "); k != std::string::npos; k = text.find("\ngrasp ", k + 1)) ++n;
    text += "check grasps " + std::to_string(n) + " digest " + graspgen::hex16(graspgen::fnv1a64(text)) + "\n";
  }
  const std::string p = fuzz::writeFile("list.part", text.data(), text.size());
  fuzz::expectReturnOrBadInput([&] { graspgen::readGraspPart(p); });
  return 0;
}
