#pragma once
// Shared by the hand and collision tests: the shipped hands and random in-limit configurations.
#include <string>

#include "graspgen/core/rng.hpp"
#include "graspgen/hand/hand_model.hpp"

namespace graspgen::test {

inline const std::string kSah = std::string(GRASPGEN_SOURCE_DIR) + "/hands/sah/hand.yaml";
inline const std::string kBarrett = std::string(GRASPGEN_SOURCE_DIR) + "/hands/barrett/hand.yaml";
inline const std::string kAllegro = std::string(GRASPGEN_SOURCE_DIR) + "/hands/allegro/hand.yaml";

// uniform in the actuated joint limits
inline VecX randomQ(const HandModel& H, Rng& rng) {
  VecX q(H.nq());
  for (int i = 0; i < H.nq(); ++i) q[i] = rng.uniform(H.q_lower[i], H.q_upper[i]);
  return q;
}

}  // namespace graspgen::test
