#pragma once
// Balanced squeeze forces: one force per contact that presses it inward, the set summing to zero
// net force and torque on the object, so that a squeeze alone does not push the object away
// (the shake's squeeze torques, physics/shake.cpp, and the motion stage's squeeze posture,
// grasp/motion/plan_motion.cpp, both press with them).
//   First choice, inside the friction cones (polyhedral, 8 edges, mu_in = 0.8 mu): the LP
//     max sum lambda  s.t.  G E lambda = 0,  0.25 <= (normal part of contact i) <= 1,  lambda >= 0
//   scaled by force. When no such forces exist (the contacts cannot be squeezed without
//   slipping): the balanced forces closest (least squares) to force along every inward normal,
//     f = f0 - G^T (G G^T)^-1 G f0,
//   whose tangential parts then exceed friction somewhere (a lone contact gets no force at all).
// G is the 6 x 3k grasp matrix about `ref`; the balance does not depend on it, the LP's choice
// among equal optima may.
#include <vector>

#include "graspgen/core/types.hpp"

namespace graspgen {

struct SqueezeForces {
  VecX f;                // 3k: the force on the object at contact i is f.segment<3>(3 i)
  bool in_cones = false;  // the LP found forces inside the friction cones
};

// p: contact points, n_in: inward normals (any length > 0), one frame; force: N; mu: friction
SqueezeForces balancedSqueezeForces(const std::vector<Vec3>& p, const std::vector<Vec3>& n_in, const Vec3& ref, double force,
                                    double mu);

}  // namespace graspgen
