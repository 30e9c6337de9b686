#include "graspgen/grasp/frame_outcome.hpp"

#include <utility>

namespace graspgen {

const char* frameStageName(FrameStage s) {
  switch (s) {
    case FrameStage::SampleFrame: return "sample_frame";
    case FrameStage::PlacePalm: return "place_palm";
    case FrameStage::PlaceFingers: return "place_fingers";
    case FrameStage::ContactFilters: return "contact_filters";
    case FrameStage::Stability: return "stability";
    case FrameStage::Motion: return "motion";
  }
  return "unknown";
}

void FrameOutcome::begin() {
  std::vector<FingerStats> fingers = std::move(counts.fingers);
  fingers.clear();
  counts = PlannerStats();
  counts.fingers = std::move(fingers);
  counts.frames = 1;
  grasp = false;
  stage = FrameStage::SampleFrame;
}

bool FrameOutcome::end(FrameStage s, std::uint64_t PlannerStats::*counter) {
  stage = s;
  grasp = false;
  if (counter) ++(counts.*counter);
  return false;
}

bool FrameOutcome::accept(FrameStage s) {
  stage = s;
  grasp = true;
  ++counts.force_closure;
  return true;
}

}  // namespace graspgen
