#pragma once
// Grasp frames generated from the object surface instead of a grid in its bounding box: the grid
// puts the object where the fingers must cross it (most candidate collisions are proximal links
// through the object). Here every frame opposes the hand's thumb to its fingers across the object:
// a surface point p (thumb side), the ray from p into the object along -n to where it leaves
// (the far side q), the hand's thumb-to-fingers axis along that ray, the thumb's fingertip centre
// just outside p where the hand model says a thumb opposing fingers across that thickness reaches
// best (HandGraspAxis::thumbTip), rolled about the ray, the palm moved back along its approach by a
// stand-off.
//
// Each surface sample gives one or two chords: to the first face its inward ray meets (the local
// thickness: a wall, a handle, a leg) and, when farther, to the last (the whole width).
// Frame f = (chord i, roll j, stand-off k) with f = (i * rolls + j) * standoffs + k. Chords are
// in farthest-point order (distance over both ends) from a seeded start, so any prefix covers
// the surface evenly; roll angles 2 pi (j + phase_i) / rolls with a golden-ratio
// phase per point, so that neighbouring points do not repeat the same rolls.
#include <cstdint>
#include <vector>

#include "graspgen/grasp/frame_sampler.hpp"
#include "graspgen/grasp/planner_options.hpp"

namespace graspgen {

class SurfaceFrameSampler : public GraspFrameSampler {
 public:
  SurfaceFrameSampler(const ObjectModel& object, const HandModel& hand, const HandWorkspace& workspace,
                      const SurfaceFrameOptions& options);
  // the same along a given grasp axis (a gripper's closing axis: padGraspAxis, strategies/pad_contacts.hpp)
  SurfaceFrameSampler(const ObjectModel& object, const HandModel& hand, const HandGraspAxis& axis,
                      const SurfaceFrameOptions& options);
  std::uint64_t size() const override;
  Pose palmPose(std::uint64_t f) const override;
  std::string kind() const override { return "surface"; }
  std::vector<std::pair<std::string, double>> describe() const override;
  bool contactTargets(std::uint64_t f, Vec3& p_O, Vec3& q_O) const override;

  struct Chord {
    Vec3 p, q;       // thumb-side surface point and where the inward ray leaves, object frame
    Vec3 u;          // unit, p -> q (the inward normal at p)
    double phase;    // roll phase in [0, 1)
  };
  const std::vector<Chord>& chords() const { return chords_; }

 private:
  SurfaceFrameOptions options_;
  HandGraspAxis axis_;
  std::vector<Chord> chords_;   // [points] in farthest-point order
  std::uint64_t candidates_ = 0;          // chords of all samples (reported by describe)
  double tip_thumb_ = 0, tip_fingers_ = 0;  // fingertip radii: thumb, mean of the others
  // frame f = (chord, roll, standoff), standoff fastest: f's chord
  const Chord& chordOf(std::uint64_t f) const {
    return chords_[(f / (std::uint64_t(options_.rolls) * options_.standoffs.size())) % chords_.size()];
  }
  // the pass of frame f (SurfaceFrameOptions::passes)
  std::uint64_t passOf(std::uint64_t f) const {
    return f / (chords_.size() * std::uint64_t(options_.rolls) * options_.standoffs.size());
  }
};

}  // namespace graspgen
