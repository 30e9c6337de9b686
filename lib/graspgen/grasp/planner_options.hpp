#pragma once
// The planner's options (planGrasps, grasp_planner.hpp) and the surface frame sampler's
// (surface_frames.hpp): plain values, so that the job (job/job_options.hpp) takes its defaults from
// here and nowhere else.
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "graspgen/grasp/motion/motion_options.hpp"

namespace graspgen {

struct SurfaceFrameOptions {
  std::uint64_t points = 640;          // chords used (fewer if the object has fewer)
  int rolls = 8;                       // rotations about the thumb-to-fingers axis
  std::vector<double> standoffs{0.0};  // palm moved back along its approach (m)
  std::uint64_t seed = 1;              // start of the farthest-point order
  // the chords x rolls x standoffs frames again, each pass with its rolls turned on by a further
  // van der Corput fraction of a roll step (pass 1: half a step, 2: a quarter, 3: three quarters):
  // more frames, the earlier ones unchanged (a densifying job's later rounds, job/dense_rounds.hpp)
  std::uint64_t passes = 1;
  // true: the thumb's fingertip just outside p at HandGraspAxis::thumbTip (fingertip contacts);
  // false: the hand's centre at the chord's midpoint (link contacts, whose palm then retreats)
  bool thumb_at_surface = true;
};

enum class FrameKind { Grid, Surface };
enum class ContactKind { Fingertips, Links, Pads };
// the names the job file writes (frames:, contacts:)
inline const char* frameKindName(FrameKind k) { return k == FrameKind::Grid ? "grid" : "surface"; }
inline const char* contactKindName(ContactKind k) {
  return k == ContactKind::Links ? "links" : k == ContactKind::Pads ? "pads" : "fingertips";
}

struct PlannerOptions {
  FrameKind frames = FrameKind::Surface;
  std::uint64_t positions = 64, orientations = 72;  // FrameKind::Grid
  SurfaceFrameOptions surface;                       // FrameKind::Surface
  ContactKind contacts = ContactKind::Fingertips;
  double force_ellipsoid_angle = 70.0 * M_PI / 180.0;  // contacts beyond it are filtered
  // contacts closer to a sharp edge (on their patch) are filtered: the contact patch radius of a
  // 13 mm fingertip (SAH) at contact_tolerance, rounded; a job derives it from its hand instead
  // (contactPatchRadius, job/job_runner.hpp)
  double sharp_edge_distance = 0.0036;
  double friction = 0.5;
  int cone_edges = 8;
  // soft-finger contacts (WrenchOptions::torsion, m): the largest moment about a contact's normal
  // per newton of normal force; 0: point contacts (fingertips and links by default; a job derives
  // it for pads: jobTorsionalFriction, job/job_runner.hpp)
  double torsional_friction = 0.0;
  int min_contacts = 3;
  // fingers after the thumb only try surface points whose normal faces away from the thumb's
  // contact (n . n_thumb <= 0): a cheap pre-test for forces that oppose through the object
  bool require_opposition = true;
  // a frame whose thumb (planning order 0) gets no contact passing the filters is dropped (3.5)
  bool require_thumb = true;
  // frames with chord targets (surface frames, fingertip contacts): candidates tried per finger,
  // nearest the target first (0: every candidate in the spheres)
  int thumb_candidates = 8, finger_candidates = 16;
  bool use_hierarchy = true;     // false: IK on every surface point, no early rejection (benchmark)
  double contact_tolerance = 5e-4;  // fingertip sphere may sink this far into the surface (m)
  // the way in and out of every kept grasp (grasp/motion/plan_motion.hpp)
  MotionOptions motion;
  int threads = 1;
  // shards: plan only the frames f with f % shards == shard (a fixed split by frame
  // index, so the shards' grasps together are exactly the unsharded run's)
  std::uint64_t shard = 0, shards = 1;
  // plan only the frames f >= frame_begin (a densifying job's later rounds plan only the frames
  // the earlier ones did not)
  std::uint64_t frame_begin = 0;
  // called now and then from a worker thread (serialised): frames done, frames in all, grasps so far
  std::function<void(std::uint64_t, std::uint64_t, std::uint64_t)> progress;
  // set by another thread: planGrasps throws Cancelled within a frame (core/error.hpp)
  const std::atomic<bool>* cancel = nullptr;
};

}  // namespace graspgen
