#pragma once
// Shards of a job. Shard K of N (K = 1..N) plans the frames f with f mod N == K - 1
// (a fixed split by frame index) and writes a part file: the shard's planned grasps exactly as
// the planner returns them (before the ranking stages, every double bit-exact) with their
// per-grasp robust measures (computeJobQuality: they depend on each grasp alone), its stage
// counts, and the job digest (job_runner.hpp). A merge reads the N parts, checks that they are the N
// shards of one job whose inputs are unchanged, puts the union in the planner's order and runs
// the same stages after planning (finishJob): its outputs are byte-identical to the unsharded run.
// A part file is sealed like a grasp list: its last line carries the grasp count and a digest of
// every byte before it, so a part cut short or edited is refused.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "graspgen/job/job_runner.hpp"

namespace graspgen {

struct GraspPart {
  std::string job_path;          // the job file as given (the lists' header records it)
  std::string job_file;          // the same, absolute (the merge reads it)
  std::string job_digest;        // jobDigest of the job as run
  std::uint64_t seed = 0;        // the seed of the run (a --seed override included)
  std::uint64_t shard = 1, shards = 1;  // K of N, K = 1..N
  std::uint64_t frames = 0;      // frames of the whole job (all shards)
  double seconds = 0;            // wall clock of the shard's planning
  PlannerStats stats;            // of the shard's frames
  std::vector<Grasp> grasps;     // the shard's planned grasps, planner order, with robust measures
};

// file name suffix of part K of N: NAME.part-K-of-N
std::string partSuffix(std::uint64_t shard, std::uint64_t shards);

std::string graspPartText(const GraspPart& part);
// throws Error(path) when the file is not a sealed part file
GraspPart readGraspPart(const std::string& path);

struct ShardReport {
  std::string part_path;
  bool skipped = false;  // an existing part of the same job digest was complete and valid (resume)
  GraspPart part;
  double seconds_total = 0;
};

// plans shard K of N of a job and writes job.out_dir/NAME.part-K-of-N atomically; an existing
// part with the same job digest is kept as it is (resume: a complete, valid part is not redone)
ShardReport runJobShard(const Job& job, std::uint64_t shard, std::uint64_t shards,
                        const std::function<void(std::uint64_t, std::uint64_t, std::uint64_t)>& progress = {});

// merges the parts of one job into out_dir (the job's outputs, as the unsharded run writes them).
// Refused with Error (exit 2) naming the part: a part that cannot be read, parts of different
// jobs (digest, shard count, seed), a shard given twice, a shard missing, or a job whose inputs
// changed since the parts were planned. threads: for the ranking stages (0 = all cores).
JobReport mergeJobParts(const std::vector<std::string>& part_paths, const std::string& out_dir, int threads);

}  // namespace graspgen
