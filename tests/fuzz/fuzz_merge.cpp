// libFuzzer harness: merging shard parts (job/job_part.cpp mergeJobParts: part checks, the
// job re-read and its digest, then every stage after planning and the writers of the lists).
// The job is tests/fuzz/fixture/job.yaml (the shipped SAH on the fixture ball), written once
// beside ball.obj. The input (after its first byte) is one or more parts separated by lines
// '%%PART%%'; in each, @DIR@ becomes the temporary folder and @DIGEST@ the job's digest, so the
// seeds (real parts of that job, tests/fuzz/make_seeds.sh) pass the job checks wherever the
// harness runs. When the first byte is odd every part's closing line is recomputed, so the
// fuzzer also reaches the body behind the digest.
#include <cstdlib>
#include <vector>

#include "fuzz_common.hpp"
#include "graspgen/job/job_runner.hpp"
#include "graspgen/job/job_part.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/job/job_file.hpp"

namespace {
const std::string& jobDigest() {
  static const std::string digest = [] {
    // the workspace spheres are computed once, into GRASPGEN_CACHE (scripts/fuzz.sh keeps one in
    // build-fuzz/ across runs) or a cache of this process
    if (!std::getenv("GRASPGEN_CACHE")) ::setenv("GRASPGEN_CACHE", (fuzz::tempDir() + "/cache").c_str(), 1);
    fuzz::copyFromSource("tests/fuzz/fixture/ball.obj", "ball.obj");
    const std::string job_text = fuzz::replaceAll(fuzz::readFile(std::string(GRASPGEN_FUZZ_SOURCE_DIR) + "/tests/fuzz/fixture/job.yaml"),
                                                  "@SOURCE@", GRASPGEN_FUZZ_SOURCE_DIR);
    const std::string path = fuzz::writeFile("job.yaml", job_text.data(), job_text.size());
    graspgen::Job job = graspgen::readJob(path);
    job.path = path;
    const graspgen::JobModels models = graspgen::loadJobModels(job);  // fills the workspace cache
    return graspgen::jobDigest(job, models.hand->digest);
  }();
  return digest;
}
}  // namespace

// libFuzzer calls this before fuzzing, outside the per-input timeout: the first workspace
// computation of the SAH takes longer than that under ASan (fuzz_replay.cpp's main does not call
// it; its first input pays the set-up instead)
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  jobDigest();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string& digest = jobDigest();
  const std::string body(reinterpret_cast<const char*>(data) + 1, size - 1);
  const std::string sep = "%%PART%%\n";
  std::vector<std::string> paths;
  for (std::size_t from = 0; paths.size() < 8;) {
    const std::size_t at = body.find(sep, from);
    std::string part = body.substr(from, at == std::string::npos ? std::string::npos : at - from);
    part = fuzz::replaceAll(fuzz::replaceAll(part, "@DIR@", fuzz::tempDir()), "@DIGEST@", digest);
    if (data[0] & 1) {
      const std::size_t c = part.rfind("\ncheck grasps ");
      if (c != std::string::npos) part.resize(c + 1);
      fuzz::resealPart(part);
    }
    paths.push_back(fuzz::writeFile("p" + std::to_string(paths.size()) + ".part", part.data(), part.size()));
    if (at == std::string::npos) break;
    from = at + sep.size();
  }
  fuzz::expectReturnOrBadInput([&] { graspgen::mergeJobParts(paths, fuzz::tempDir() + "/merged", 1); });
  return 0;
}
