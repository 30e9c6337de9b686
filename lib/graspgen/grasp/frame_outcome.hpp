#pragma once
// What one frame came to (FCL's Result, per frame): the verdict, the stage that ended it and the
// counts its stages added. The stages write it in their PlannerData; the thread loop adds the
// counts into its PlannerStats, so summaries and shard parts keep their counters and meaning.
#include <cstddef>
#include <cstdint>

#include "graspgen/grasp/grasp_planner.hpp"

namespace graspgen {

// the planner's stages in the order a frame passes them (paper Fig. 1)
enum class FrameStage {
  SampleFrame,     // the frame's pose; 3.2's early rejection (no thumb contact in reach)
  PlacePalm,       // the palm (and links no finger moves) free of the object, or retreated until free
  PlaceFingers,    // the contact strategy: fingertips (Alg. 2), closing links, or pads
  ContactFilters,  // enough contacts left after the 3.6.1 filters (min_contacts)
  Stability,       // force closure and epsilon (3.6.2): where every kept grasp ends without motion planning
  Motion,          // the way in and out (grasp/motion/): where every kept grasp ends with it
};
const char* frameStageName(FrameStage s);

struct FrameOutcome {
  bool grasp = false;                      // the frame gave a grasp
  FrameStage stage = FrameStage::SampleFrame;  // the stage that ended it (Stability or Motion for a grasp)
  PlannerStats counts;                     // this frame's counts (frames = 1)

  // a new frame: counts zeroed (the finger list keeps its capacity), frames = 1
  void begin();
  // the frame ends at stage s without a grasp; counter (may be null) is the reason counted
  bool end(FrameStage s, std::uint64_t PlannerStats::*counter);
  // the frame gave a grasp at stage s (counts force_closure)
  bool accept(FrameStage s = FrameStage::Stability);
  // counts.fingers holds at least n entries (the planner counts per finger once a frame reaches them)
  void sizeFingers(std::size_t n) {
    if (counts.fingers.size() < n) counts.fingers.resize(n);
  }
};

}  // namespace graspgen
