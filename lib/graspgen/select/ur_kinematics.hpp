#pragma once
// Closed-form kinematics of the Universal Robots family (UR3/5/10/...: standard DH with
// alpha = [pi/2, 0, 0, pi/2, -pi/2, 0], a1 = d2 = d3 = a4 = a5 = a6 = 0, no theta offsets).
// The inverse follows the classic decomposition (shoulder from the wrist centre, wrist 2 from the
// flange z axis, wrist 3 from the flange x/y axes, then a planar 2-link problem), derived anew.
#include <array>

#include "graspgen/core/types.hpp"

namespace graspgen {

// the six non-zero DH numbers of a UR arm
struct UrDh {
  double d1 = 0.089159, a2 = -0.42500, a3 = -0.39225, d4 = 0.10915, d5 = 0.09465, d6 = 0.0823;
};

using UrJoints = std::array<double, 6>;

// flange pose in the DH base frame
Pose urForward(const UrDh& dh, const UrJoints& q);

struct UrIkRequest {
  double q6_when_singular = 0.0;  // wrist singularity (sin q5 ~ 0): q6 is free, this value is used
  double singular_sin = 1e-9;     // |sin q5| below this counts as singular
  double clamp = 1e-9;            // acos/asin arguments this far outside [-1, 1] are clamped
  double verify = 1e-9;           // solutions whose FK misses the target by more are dropped (m, rad)
};

struct UrIkResult {
  std::array<UrJoints, 8> q{};  // [count] solutions, angles in (-pi, pi]
  int count = 0;
  bool singular_wrist = false;  // some branch hit sin q5 ~ 0 (q6 was set to q6_when_singular)
};

// all closed-form solutions (up to 8) for the flange pose X_BF in the DH base frame
void urInverse(const UrDh& dh, const Pose& X_BF, const UrIkRequest& request, UrIkResult& result);

}  // namespace graspgen
