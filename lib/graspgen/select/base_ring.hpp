#pragma once
// Mobile-base poses sampled in a ring around the object (paper 3.7: "randomly sampling the robot
// base configuration in a ring centered on the object"). Sample i depends only on (seed, i), so
// any thread computes the same pose for the same index.
#include <cstdint>

#include "graspgen/select/select_job.hpp"

namespace graspgen {

struct BasePose {
  double x = 0, y = 0, yaw = 0;   // mobile base frame on the floor, world
  Pose X_WM() const;              // as a pose (z = ring base height is added by the caller)
};

// base pose i: radius uniform in area between the ring radii, angle uniform, yaw by policy
BasePose sampleBasePose(const RingSpec& ring, const Vec3& p_WO, std::uint64_t seed, std::uint64_t i);

}  // namespace graspgen
