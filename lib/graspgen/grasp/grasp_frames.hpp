#pragma once
// Grasp frame sampling (paper 3.1): positions on a grid in the object's bounding box with the step
// that fits the asked count, times orientations from the incremental SO(3) grid. Frame f is
// position f / orientations, orientation f % orientations.
#include <cstdint>
#include <vector>

#include "graspgen/core/types.hpp"

namespace graspgen {

struct GraspFrameGrid {
  std::vector<Vec3> positions_O;   // [np] grid points in the object frame (cell centres)
  std::vector<Quat> orientations;  // [no] prefix of the incremental SO(3) grid
  Eigen::Vector3i counts = Eigen::Vector3i::Ones();  // grid points along x, y, z
  double step = 0.0;                                 // grid step in metres
  std::uint64_t size() const { return positions_O.size() * orientations.size(); }
  // the grasp frame G in the object frame
  Pose frame(std::uint64_t f) const;
};

// positions: a regular grid of cell centres in box with about `positions` points (the closest
// product of per-axis counts found); orientations: the first `orientations` grid rotations
GraspFrameGrid makeGraspFrameGrid(const Aabb& box, std::uint64_t positions, std::uint64_t orientations);

// the palm pose for grasp frame X_OG when the grasp frame sits at c_P in the palm frame (the
// centre of the finger workspaces) with the palm's orientation: X_OP = X_OG * Translation(-c_P)
Pose palmPose(const Pose& X_OG, const Vec3& c_P);

}  // namespace graspgen

#include "graspgen/grasp/frame_sampler.hpp"

namespace graspgen {

// the paper's grid (3.1) as a frame sampler: the grasp frame origin at the hand's grasp centre
class GridFrameSampler : public GraspFrameSampler {
 public:
  GridFrameSampler(GraspFrameGrid grid, const Vec3& grasp_centre_P) : grid_(std::move(grid)), c_P_(grasp_centre_P) {}
  std::uint64_t size() const override { return grid_.size(); }
  Pose palmPose(std::uint64_t f) const override { return graspgen::palmPose(grid_.frame(f), c_P_); }
  std::string kind() const override { return "grid"; }
  std::vector<std::pair<std::string, double>> describe() const override {
    return {{"positions", double(grid_.positions_O.size())},
            {"orientations", double(grid_.orientations.size())},
            {"position_step", grid_.step}};
  }
  const GraspFrameGrid& grid() const { return grid_; }

 private:
  GraspFrameGrid grid_;
  Vec3 c_P_;
};

}  // namespace graspgen
