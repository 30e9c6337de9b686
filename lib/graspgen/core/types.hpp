#pragma once
// Eigen aliases used across the library. SI units: metres, radians.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace graspgen {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using Quat = Eigen::Quaterniond;
// a rigid transform; named X_AB = pose of frame B in frame A (Drake style)
using Pose = Eigen::Isometry3d;

// axis-aligned box
struct Aabb {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  void extend(const Vec3& p) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  void extend(const Aabb& b) { lo = lo.cwiseMin(b.lo); hi = hi.cwiseMax(b.hi); }
  Vec3 size() const { return hi - lo; }
  Vec3 centre() const { return 0.5 * (lo + hi); }
  bool empty() const { return !(lo.array() <= hi.array()).all(); }
  // squared distance from p to the box (0 inside)
  double squaredDistance(const Vec3& p) const {
    return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
  }
};

}  // namespace graspgen
