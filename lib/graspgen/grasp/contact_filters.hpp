#pragma once
// Contact filters (paper 3.6.1). A filtered contact no longer counts, but the finger keeps its
// configuration.
#include "graspgen/core/types.hpp"

namespace graspgen {

// the major axis of the finger's force ellipsoid: the left singular vector of the fingertip
// Jacobian J (3 x k, abduction column removed) with the largest singular value, signed so that it
// points where the fingertip moves when every joint closes at the same speed (J * 1), the
// direction the finger pushes when closed that way. Zero when J is zero.
Vec3 forceEllipsoidAxis(const Eigen::Matrix3Xd& J);

// angle between the inverted contact normal -n and the force ellipsoid axis (radians)
double forceEllipsoidAngle(const Eigen::Matrix3Xd& J, const Vec3& n_outward);

// the Jacobian without the column of actuated joint `abduction_column` (-1: keep all)
Eigen::Matrix3Xd withoutColumn(const Eigen::Matrix3Xd& J, int abduction_column);

}  // namespace graspgen
