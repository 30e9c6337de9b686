#include "graspgen/select/base_ring.hpp"

#include <cmath>

#include "graspgen/core/rng.hpp"

namespace graspgen {

Pose BasePose::X_WM() const {
  Pose X = Pose::Identity();
  X.translation() = Vec3(x, y, 0);
  X.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  return X;
}

BasePose sampleBasePose(const RingSpec& ring, const Vec3& p_WO, std::uint64_t seed, std::uint64_t i) {
  Rng rng = Rng(seed).split(i);
  const double r0 = ring.inner_radius, r1 = ring.outer_radius;
  const double r = std::sqrt(r0 * r0 + rng.uniform01() * (r1 * r1 - r0 * r0));  // uniform in area
  const double theta = rng.uniform(-M_PI, M_PI);
  BasePose b;
  b.x = p_WO.x() + r * std::cos(theta);
  b.y = p_WO.y() + r * std::sin(theta);
  if (ring.yaw == YawPolicy::FaceObject) {
    // base x axis towards the object: the direction from the base to the object is theta + pi
    const double jitter = ring.yaw_jitter > 0 ? rng.uniform(-ring.yaw_jitter, ring.yaw_jitter) : 0.0;
    b.yaw = std::remainder(theta + M_PI + jitter, 2 * M_PI);
  } else {
    b.yaw = rng.uniform(-M_PI, M_PI);
  }
  return b;
}

}  // namespace graspgen
