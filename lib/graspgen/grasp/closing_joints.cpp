#include "graspgen/grasp/closing_joints.hpp"

#include <cmath>

#include "graspgen/hand/hand_model.hpp"

namespace graspgen {

void closingJoints(const HandModel& hand, const std::vector<bool>& locked, int finger, std::vector<int>& moving) {
  const Finger& F = hand.fingers[finger];
  moving.clear();
  for (int j : F.joints)
    if (!locked[j] && j != F.abduction) moving.push_back(j);
}

void farLimits(const HandModel& hand, const std::vector<int>& moving, const VecX& q0, VecX& q1) {
  q1 = q0;
  for (int j : moving)
    q1[j] = std::abs(hand.q_upper[j] - q0[j]) >= std::abs(q0[j] - hand.q_lower[j]) ? hand.q_upper[j] : hand.q_lower[j];
}

}  // namespace graspgen
