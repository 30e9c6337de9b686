// libFuzzer harness: the shard part reader (job/job_part.cpp). The closing check line is
// recomputed for half of the inputs (first byte odd), so the fuzzer also reaches the body behind
// the digest.
#include "fuzz_common.hpp"
#include "graspgen/job/job_part.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // re-seal: count the 'grasp ' lines, append a valid closing line
  const std::string text = fuzz::sealedInput(data, size, "check grasps ", fuzz::resealPart);
  const std::string p = fuzz::writeFile("list.part", text.data(), text.size());
  fuzz::expectReturnOrBadInput([&] { graspgen::readGraspPart(p); });
  return 0;
}
