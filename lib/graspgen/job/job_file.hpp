#pragma once
// The graspgen job file: what to plan (hand, object), how densely, the model parameters of the
// paper and where to write. Relative paths resolve against the job file. The keys, their members,
// ranges and defaults are the rows of jobKeys() (job_options.hpp).
#include <string>

#include "graspgen/io/output_name.hpp"
#include "graspgen/io/stability_keys.hpp"
#include "graspgen/job/job_options.hpp"

namespace graspgen {

// frames of a job at most (docs/robustness.md, 'Input limits')
constexpr long long kMaxFrames = 1'000'000'000;
// a gripper's grasp is its two pads: min_contacts' default with contacts: pads
constexpr int kPadMinContacts = 2;

// the planner's defaults of the stability keys (io/stability_keys.hpp)
inline StabilityKeys plannerStability() {
  const PlannerOptions d;
  return {d.friction, d.cone_edges, d.min_contacts, d.torsional_friction};
}

// reads and checks a job; throws Error naming the file, line and key
Job readJob(const std::string& path);
// the same for a job given as text (the Python module's Job(**keywords)); path names it in
// messages and relative paths resolve against its folder
Job readJobText(const std::string& text, const std::string& path);

}  // namespace graspgen
