// why a written list is short (the run summary's short_list_reason): the funnel's losses in words
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "graspgen/job/job_runner.hpp"

namespace graspgen {

std::string shortListReason(const JobReport& r, std::uint64_t wanted) {
  const std::uint64_t written = r.list.grasps.size();
  if (written == 0) return emptyListReason(r);
  if (written >= wanted) return "";
  const PlannerStats& s = r.result.stats;
  const auto n = [](std::uint64_t v) { return std::to_string(v); };
  // each stage's loss, in funnel order; the planner's stages count frames, the later ones grasps
  const std::uint64_t past_early = s.frames - s.rejected_early, palm_free = past_early - s.palm_collisions;
  const std::uint64_t planned = r.result.grasps.size(), listed_out = r.duplicates_removed + r.thinned + r.capped;
  const std::uint64_t to_shake = planned - std::min(planned, r.below_min_epsilon + listed_out);
  std::vector<std::pair<std::uint64_t, std::string>> losses = {
      {s.rejected_early, "early rejection (no surface point in the thumb's workspace)"},
      {s.palm_collisions, "palm collision"},
      {palm_free - std::min(palm_free, s.with_min_contacts),
       "too few contacts (IK, collision and the contact filters: " + n(s.filtered_sharp_edge) + " sharp-edge and " +
           n(s.filtered_force_ellipsoid) + " force-ellipsoid fallbacks, " + n(s.rest_finger_collisions) + " stretched fingers in the object)"},
      {s.not_force_closure, "not force closure"},
      {s.no_way_in, "no free way in and out (motion stage)"},
      {r.below_min_epsilon, "below min_epsilon"},
      {listed_out, "duplicates, thinning and the cap"}};
  if (r.shaken) {
    losses.push_back({to_shake - std::min(to_shake, r.shake.shaken), "not shaken (beyond shake.candidates)"});
    losses.push_back({r.shake.failed, "the shake (" + n(r.shake.pushed) + " pushed on the way in)"});
  }
  // the planner's stages are the first five (frames), the list's and the shake's follow (grasps)
  constexpr size_t kPlannerStages = 5;
  std::string detail;
  size_t most = kPlannerStages;
  for (size_t i = 0; i < losses.size(); ++i) {
    detail += (i ? "; " : "") + losses[i].second + " " + n(losses[i].first);
    if (i > kPlannerStages && losses[i].first > losses[most].first) most = i;
  }
  // fewer force-closure grasps than wanted: the planner's frames are the cause, the stage that
  // removed the most frames is named; otherwise the stage after planning that removed the most grasps
  std::string cause;
  if (planned < wanted) {
    size_t f = 0;
    for (size_t i = 1; i < kPlannerStages; ++i)
      if (losses[i].first > losses[f].first) f = i;
    cause = "the planner found only " + n(planned) + " force-closure grasps in " + n(s.frames) + " frames; most frames were lost to " +
            losses[f].second.substr(0, losses[f].second.find(" (")) + " (" + n(losses[f].first) + ")";
  } else {
    cause = n(planned) + " force-closure grasps; most were lost to " + losses[most].second.substr(0, losses[most].second.find(" (")) +
            " (" + n(losses[most].first) + ")";
  }
  if (r.shaken && !(planned >= wanted && most == losses.size() - 1))
    cause += ", and the shake failed " + n(r.shake.failed) + " of " + n(r.shake.shaken) + " shaken";
  return "short list (" + n(written) + " written, fewer than " + n(wanted) + "): " + cause + ". Per stage: " + detail;
}

}  // namespace graspgen
