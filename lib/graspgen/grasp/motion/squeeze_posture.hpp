#pragma once
// The squeeze posture: the joint targets that make position-controlled fingers press each contact
// with a given force. A joint servo of stiffness K commanded to q_s pushes with torque
// K (q_s - q), and a contact force F at a point whose Jacobian is J_c takes the torques J_c^T F:
//   q_squeeze = q + K^-1 sum_c J_c^T F_c
// clamped to the joint limits (mimic joints follow their masters through FK). The forces F_c
// are balanced (statics/squeeze_forces.hpp): pressed along the bare normals, contacts unequal in
// number or lever push the object away before it is lifted (the LEAP Hand's link grasps were
// knocked 8-60 mm by their squeeze, and 4-32 of 100 held).
#include <vector>

#include "graspgen/core/types.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"

namespace graspgen {

// a contact of a hand link with the object, palm frame
struct SqueezeContact {
  int link = -1;
  Vec3 p_P = Vec3::Zero();  // point
  Vec3 f_P = Vec3::Zero();  // N: the force the link presses the object with there
};

// data: FK at q. stiffness: N m/rad (revolute), stiffness_linear: N/m (prismatic)
VecX squeezePosture(const HandModel& hand, const HandData& data, const VecX& q, const std::vector<SqueezeContact>& contacts,
                    double stiffness, double stiffness_linear);

}  // namespace graspgen
