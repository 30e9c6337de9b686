#pragma once
// The squeeze posture: the joint targets that make position-controlled fingers press each contact
// with about a given force. A joint servo of stiffness K commanded to q_s pushes with torque
// K (q_s - q), and a contact force F at a point whose Jacobian is J_c takes the torques J_c^T F:
//   q_squeeze = q + K^-1 sum_c J_c^T F_c,  F_c = -force x n_c (n_c outward: the link pushes in)
// clamped to the joint limits (mimic joints follow their masters through FK).
#include <vector>

#include "graspgen/core/types.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"

namespace graspgen {

// a contact of a hand link with the object, palm frame
struct SqueezeContact {
  int link = -1;
  Vec3 p_P = Vec3::Zero(), n_P = Vec3::Zero();  // point, outward normal of the object
};

// data: FK at q. stiffness: N m/rad (revolute), stiffness_linear: N/m (prismatic)
VecX squeezePosture(const HandModel& hand, const HandData& data, const VecX& q, const std::vector<SqueezeContact>& contacts,
                    double force, double stiffness, double stiffness_linear);

}  // namespace graspgen
