#pragma once
// The stability keys (3.6.2) a job reads and a list header records: graspgen verify re-checks a
// list's grasps with them. One reader for both, so a list header is held to the job's ranges: a
// value the job reader refuses is an Error naming the file, line and key (exit 2), never a bare
// stoi or a 2 GB cone. The defaults are the planner's (job/job_options.hpp gives them).
#include <string>

namespace graspgen {

struct GraspListHeader;
class YamlMap;

// the ranges, written once: the job's table (job/job_options.cpp) reads the same keys with them
constexpr double kFrictionMax = 10.0;
constexpr int kConeEdgesMin = 3, kConeEdgesMax = 64;
constexpr int kMinContactsMin = 2, kMinContactsMax = 20;
constexpr double kTorsionalFrictionMax = 0.1;  // m

struct StabilityKeys {
  double friction = 0.0;
  int cone_edges = 0;
  int min_contacts = 0;
  double torsional_friction = 0.0;  // m, soft-finger contacts
};
// reads the four keys of m (each absent one keeps fallback's value)
StabilityKeys readStabilityKeys(YamlMap& m, const StabilityKeys& fallback);
// the stability keys of a list header (readGraspList has checked them; absent: fallback's)
StabilityKeys listStability(const GraspListHeader& header, const std::string& file, const StabilityKeys& fallback);

}  // namespace graspgen
