#pragma once
// Finger workspace as a sphere set (paper 3.4, Algorithm 1), cached on disk, and the grasp centre.
//
// W: fingertip centres for a grid over the finger's actuated joints, strictly inside the
// margin-reduced limits (other joints at rest, couplings applied). E: the envelope, the same grid
// with one joint at a reduced limit (lower, then upper). Greedy: the W point farthest from E and
// from the earlier spheres is the next centre; radius = that distance, made conservative for the
// envelope sampling (r = sqrt(d^2 - h^2), h = covering radius of the envelope samples); until
// k_max spheres or a radius below r_min. Largest first. Redundant fingers (more than 3 joints)
// map limit faces inside their workspace: their E is the boundary of a voxelised W instead.
//
// Degenerate fingers (fewer than 3 DOF, e.g. Barrett: the tip reaches a surface or a curve) run
// the same algorithm without looping or crashing; their spheres are a neighbourhood of the
// surface, not a subset of it: soundness (fraction of points in the spheres that IK reaches within
// 0.1 mm) is then close to 0 by nature, and `dimension` says so.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/workspace_options.hpp"

namespace graspgen {

struct WorkspaceSphere {
  Vec3 centre_P;  // palm frame
  double radius;
};

struct FingerWorkspace {
  std::vector<WorkspaceSphere> spheres;  // largest first (paper order)
  double coverage = 0;   // fraction of W points inside some sphere
  double soundness = 0;  // fraction of uniform points in the union of spheres that IK reaches
  int interior_points = 0, envelope_points = 0;  // |W|, |E|
  int dimension = 3;             // rank of the fingertip map: 3 volume, 2 surface, 1 curve
  int samples_per_joint = 0;     // grid resolution used
  double envelope_spacing = 0;   // h: covering radius of the envelope samples (m)
  int soundness_samples = 0;     // points drawn for soundness
  double soundness_median_error = 0;  // median IK error of those points (m)
};

struct HandWorkspace {
  std::vector<FingerWorkspace> fingers;  // [fingers]
  // grasp frame origin in the palm frame: the point deepest inside all finger sphere sets, i.e.
  // argmax_x min_f depth_f(x), depth_f(x) = max_k (r_k - |x - c_k|) (Chebyshev-like centre of the
  // intersection); when the sets do not intersect, the point least outside them all
  Vec3 grasp_centre_P = Vec3::Zero();
  double grasp_centre_depth = 0;  // min_f depth_f at grasp_centre_P (< 0: no common point)
  bool from_cache = false;        // loaded from the cache file
  std::string cache_file;         // "" when no cache
  std::string cache_warning;      // why the cache could not be written ("" when it was, or no cache)
};

// the sampled workspace of one finger (W and E), for Algorithm 1 and for export
struct FingerSamples {
  std::vector<Vec3> interior;   // W, palm frame
  std::vector<Vec3> envelope;   // E, palm frame
  int samples_per_joint = 0;
  double envelope_spacing = 0;  // covering radius h of E (m): radius = sqrt(d^2 - h^2) - radial_margin
  double radial_margin = 0;     // redundant fingers: E is a voxel boundary, accurate to this (m)
};
FingerSamples sampleFinger(const HandModel& model, int finger, int samples_per_joint);

// Algorithm 1 and the figures of one finger (no cache)
FingerWorkspace buildFingerWorkspace(const HandModel& model, int finger, const WorkspaceOptions& options);

// all fingers + grasp centre; loads cache_dir/<digest>-<params>.txt when present and valid, else
// computes and writes it (hex floats: loaded == computed, bit for bit)
std::shared_ptr<const HandWorkspace> buildHandWorkspace(const HandModel& model, const WorkspaceOptions& options);

// a deterministic compass search for a maximum of phi from start (phi(start) = best_phi on
// entry): axis steps from 1 cm halving to 1 um; best_phi holds the maximum on exit
Vec3 compassMaximise(const std::function<double(const Vec3&)>& phi, Vec3 start, double& best_phi);

// depth of x in a sphere set: max_k (r_k - |x - c_k|) (-inf for an empty set)
double sphereSetDepth(const std::vector<WorkspaceSphere>& spheres, const Vec3& x);

}  // namespace graspgen
