// libFuzzer harness: the job reader (job/job_file.cpp through the strict YAML reader)
#include "fuzz_common.hpp"
#include "graspgen/job/job_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string p = fuzz::writeFile("job.yaml", reinterpret_cast<const char*>(data), size);
  fuzz::expectReturnOrBadInput([&] { graspgen::readJob(p); });
  return 0;
}
