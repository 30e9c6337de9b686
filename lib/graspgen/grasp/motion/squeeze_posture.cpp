#include "graspgen/grasp/motion/squeeze_posture.hpp"

#include <algorithm>
#include <numeric>

namespace graspgen {

VecX squeezePosture(const HandModel& hand, const HandData& data, const VecX& q, const std::vector<SqueezeContact>& contacts,
                    double stiffness, double stiffness_linear) {
  const int nq = hand.nq();
  std::vector<int> columns(nq);
  std::iota(columns.begin(), columns.end(), 0);
  VecX tau = VecX::Zero(nq);
  for (const SqueezeContact& c : contacts) {
    std::vector<int> chain;  // palm -> link; chainJacobian reads it in any order
    for (int j = hand.links[c.link].parent_joint; j >= 0; j = hand.links[hand.joints[j].parent_link].parent_joint)
      chain.push_back(j);
    MatX J = MatX::Zero(3, nq);
    chainJacobian(hand, data, chain, columns, c.p_P, J);
    tau += J.transpose() * c.f_P;
  }
  VecX k = VecX::Constant(nq, stiffness);
  for (const HandJoint& J : hand.joints)
    if (J.actuated >= 0 && J.type == JointType::Prismatic) k[J.actuated] = stiffness_linear;
  return (q + tau.cwiseQuotient(k)).cwiseMax(hand.q_lower).cwiseMin(hand.q_upper);
}

}  // namespace graspgen
