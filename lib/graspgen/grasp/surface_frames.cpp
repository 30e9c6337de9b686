#include "graspgen/grasp/surface_frames.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "graspgen/core/error.hpp"
#include "graspgen/core/rng.hpp"
#include "graspgen/hand/finger_workspace.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/object_queries.hpp"

namespace graspgen {
namespace {

// a far side closer than this is the ray grazing its own triangle, not the object's thickness
constexpr double kMinThickness = 1e-5;

// the base-2 radical inverse of k: 0, 1/2, 1/4, 3/4, 1/8, ... (each pass's rolls fall between
// those of the passes before)
double vanDerCorput(std::uint64_t k) {
  double v = 0, scale = 0.5;
  for (; k > 0; k >>= 1, scale *= 0.5)
    if (k & 1) v += scale;
  return v;
}

}  // namespace

SurfaceFrameSampler::SurfaceFrameSampler(const ObjectModel& object, const HandModel& hand, const HandWorkspace& workspace,
                                         const SurfaceFrameOptions& options)
    : SurfaceFrameSampler(object, hand, handGraspAxis(hand, workspace), options) {}

SurfaceFrameSampler::SurfaceFrameSampler(const ObjectModel& object, const HandModel& hand, const HandGraspAxis& axis,
                                         const SurfaceFrameOptions& options)
    : options_(options), axis_(axis) {
  tip_thumb_ = hand.fingers.front().tip_radius;
  for (size_t f = 1; f < hand.fingers.size(); ++f) tip_fingers_ += hand.fingers[f].tip_radius / double(hand.fingers.size() - 1);
  ensure(options.points > 0 && options.rolls > 0 && !options.standoffs.empty() && options.passes > 0, "surface frames need counts");
  // every sample whose inward ray leaves the object somewhere
  std::vector<Chord> all;
  all.reserve(object.samples.size());
  for (const SurfaceSample& s : object.samples) {
    const Vec3 u = -s.n;
    // the first face the ray meets: the local thickness (a wall, a handle, a leg), and the last
    // one: the whole width (a body wider than its walls, across a cavity)
    double t = 0, t_last = 0;
    int tri = -1;
    if (!object.surface().firstHit(s.p, u, kMinThickness, t, tri)) continue;
    all.push_back({s.p, s.p + t * u, u, 0.0});
    t_last = t;
    for (double t_next; object.surface().firstHit(s.p, u, t_last + kMinThickness, t_next, tri);) t_last = t_next;
    if (t_last > t + object.options.sample_step) all.push_back({s.p, s.p + t_last * u, u, 0.0});
  }
  candidates_ = all.size();
  if (all.empty()) return;
  // farthest-point order from a seeded start: any prefix spreads over the surface
  const std::uint64_t k = std::min<std::uint64_t>(options.points, all.size());
  Rng rng(options.seed);
  std::vector<double> d2(all.size(), std::numeric_limits<double>::infinity());
  size_t next = size_t(rng.below(all.size()));
  constexpr double kGolden = 0.6180339887498949;
  chords_.reserve(k);
  for (std::uint64_t i = 0; i < k; ++i) {
    Chord c = all[next];
    c.phase = std::fmod(double(i) * kGolden, 1.0);
    chords_.push_back(c);
    size_t best = 0;
    double best_d = -1;
    for (size_t j = 0; j < all.size(); ++j) {
      d2[j] = std::min(d2[j], (all[j].p - c.p).squaredNorm() + (all[j].q - c.q).squaredNorm());
      if (d2[j] > best_d) { best_d = d2[j]; best = j; }
    }
    next = best;
  }
}

std::uint64_t SurfaceFrameSampler::size() const {
  return chords_.size() * std::uint64_t(options_.rolls) * options_.standoffs.size() * options_.passes;
}

Pose SurfaceFrameSampler::palmPose(std::uint64_t f) const {
  ensure(f < size(), "surface frame index out of range");
  const std::uint64_t ns = options_.standoffs.size(), nr = std::uint64_t(options_.rolls);
  const Chord& c = chordOf(f);
  const std::uint64_t j = (f / ns) % nr;
  const double standoff = options_.standoffs[f % ns];
  const double roll = 2.0 * M_PI * (double(j) + c.phase + vanDerCorput(passOf(f))) / double(nr);
  // the hand's thumb-to-fingers axis onto the chord, then rolled about it
  const Mat3 R = Eigen::AngleAxisd(roll, c.u).toRotationMatrix() *
                 Quat::FromTwoVectors(axis_.axis_P, c.u).toRotationMatrix();
  Pose X = Pose::Identity();
  X.linear() = R;
  // the thumb's fingertip centre just outside p, at the thumb target for this thickness (the
  // fingers' fingertip centres then lie just outside q)
  const double L = (c.q - c.p).norm() + tip_thumb_ + tip_fingers_;
  if (options_.thumb_at_surface)
    X.translation() = (c.p - tip_thumb_ * c.u) - R * axis_.thumbTip(L) - standoff * (R * axis_.approach_P);
  else
    X.translation() = 0.5 * (c.p + c.q) - R * axis_.centre_P - standoff * (R * axis_.approach_P);
  return X;
}

bool SurfaceFrameSampler::contactTargets(std::uint64_t f, Vec3& p_O, Vec3& q_O) const {
  if (!options_.thumb_at_surface || f >= size()) return false;
  const Chord& c = chordOf(f);
  p_O = c.p;
  q_O = c.q;
  return true;
}

std::vector<std::pair<std::string, double>> SurfaceFrameSampler::describe() const {
  std::vector<std::pair<std::string, double>> d{{"surface_points", double(chords_.size())},
                                                {"chords", double(candidates_)},
                                                {"rolls", double(options_.rolls)},
                                                {"standoffs", double(options_.standoffs.size())},
                                                {"hand_opening", axis_.opening}};
  for (size_t i = 0; i < options_.standoffs.size(); ++i) d.emplace_back("standoff_" + std::to_string(i), options_.standoffs[i]);
  if (options_.passes > 1) d.emplace_back("passes", double(options_.passes));
  return d;
}

}  // namespace graspgen
