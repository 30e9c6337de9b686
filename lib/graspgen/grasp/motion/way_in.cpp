#include "graspgen/grasp/motion/way_in.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

#include "graspgen/grasp/motion/approach.hpp"
#include "graspgen/grasp/motion/motion_model.hpp"
#include "graspgen/grasp/motion/pregrasp_posture.hpp"
#include "graspgen/grasp/motion/retreat.hpp"

namespace graspgen {
namespace {

// how many times a backoff found by doubling is halved toward the blocked one before it: the
// shorter the palm's slide while the fingers close, the less a finger that touches before the
// end drags the object (doubling alone left the Barrett's at 8 cm)
constexpr int kBackoffHalvings = 2;
// how many times the backoff is searched with the close's probes, each time with the touch its
// kept close's sweep found added to them, before each close tried is swept
constexpr int kProbedSearches = 3;

// One grasp's search (findWayIn). A way in with no way out is of no use, and the hooked closed
// fingers of a grasp on a rough object often leave none: that is tested first.
class WaySearch {
 public:
  WaySearch(const PlannerModel& m, PlannerData& d, const Grasp& g, Reached& reached)
      : m_(m), d_(d), s_(d.motion), candidates_(approachCandidates(m, g)), dirs_(candidates_.dirs), out_(m, d, dirs_), reached_(reached) {}

  bool find(WayIn& w) {
    s_.touched_at.clear();
    if (!out_.any()) {
      reached_ = Reached::Out;
      return false;
    }
    inPlace();
    for (std::size_t k = 0; k < candidates_.side_begin; ++k)
      if (alongCandidate(k, w)) return true;
    // last, a side tilt closing along itself (the palm slides in while the fingers close): the
    // way in of a grasp whose close along the hand's axis sweeps a finger through the object
    for (std::size_t k = candidates_.side_begin; k < dirs_.size(); ++k)
      if (alongCandidate(k, w)) return true;
    return false;
  }

 private:
  void advance(Reached r) { reached_ = std::max(reached_, r); }

  // in place: the posture and its closing do not depend on the approach
  void inPlace() {
    clear_in_place_ = clearPregrasp(m_, d_, s_.X_grasp);
    if (clear_in_place_) {
      advance(Reached::Pregrasp);
      in_place_ = closingFree(m_, d_, Vec3::Zero(), 0.0);
      if (in_place_) advance(Reached::Closing);
    }
    q_in_place_ = s_.q_pre;
  }

  // along candidate k: in place, else backed off along it (the close goes on along it). Where a
  // posture in place is clear, backed off along the first two candidates only (the hand's axis
  // and toward the contacts; the tilted ones are for a blocked approach): a palm touching at the
  // grasp is never clear in place
  bool alongCandidate(std::size_t k, WayIn& w) {
    const Vec3& a = dirs_[k];
    if (k != 0 && !out_.after(k)) return false;  // every way in along it would come in along it
    s_.q_pre = q_in_place_;
    if (in_place_ && out_.after(k) && approachFree(m_, d_, a, 0.0)) {
      w = {a, a, 0.0, out_.retreat(k)};
      return true;
    }
    if (k >= 2 && clear_in_place_) return false;
    // the backoff searched with the close's probes, then its close swept (its probes passed):
    // a close free at its probes is most often free (one sweep per grasp instead of one per
    // backoff tried). One blocked adds where it touched to the probes (closingSweptFree) and the
    // search runs again: a probe only refuses closes the sweep would, and the next search most
    // often passes over the blocked backoff (on the Allegro's glmark2 cat, 116 of 340 kept closes
    // were blocked). The way in found may differ from the one of a search sweeping every close
    // (a backoff shorter than a blocked one can be free), never its checks. One blocked by the
    // hand itself (no probe of the object sees it), or still blocked after kProbedSearches, is
    // searched sweeping each close tried (and the funnel counts those tries)
    const Reached before = reached_;
    for (int search = 0; search < kProbedSearches; ++search) {
      if (!backOffAlong(k, false, w)) return false;
      const std::size_t touches = s_.touched_at.size();
      if (closingSweptFree(m_, d_, w.close_O, w.backoff)) return true;
      reached_ = before;
      if (s_.touched_at.size() == touches) break;
    }
    return backOffAlong(k, true, w);
  }

  // the backoff along candidate k: the clearance x 1, 2, 4, ... up to the first past the hand's
  // length, then bisected kBackoffHalvings times toward the last one blocked
  bool backOffAlong(std::size_t k, bool swept, WayIn& w) {
    const double c = m_.options.motion.clearance;
    for (double b = c;; b *= 2) {
      if (backedOff(k, b, swept, w)) {
        if (b > c) shorten(k, swept, b / 2, b, w);
        return true;
      }
      if (b >= m_.motion->max_backoff) return false;
    }
  }

  // w (and d.motion.q_pre) found at backoff `free`, bisected toward `blocked`
  void shorten(std::size_t k, bool swept, double blocked, double free, WayIn& w) {
    WayIn best = w;
    VecX q_best = s_.q_pre;
    for (int i = 0; i < kBackoffHalvings; ++i) {
      const double mid = 0.5 * (blocked + free);
      if (backedOff(k, mid, swept, w)) {
        free = mid, best = w, q_best = s_.q_pre;
      } else {
        blocked = mid;
      }
    }
    w = best;
    s_.q_pre = q_best;
  }

  // the open hand backed off by b along dirs[k]: its posture clear, its closing (swept false: its
  // probes only, closingProbesFree) and approach free. Along the hand's own axis (k = 0), a
  // pre-grasp whose close is free but whose approach is blocked is also tried from every other
  // candidate: lift, then slide. When the open fingers cage less than the object (the Barrett's
  // tips, bent in at rest, leave 2.6 cm) no approach along the hand's axis passes them, but the
  // hand backed off along it can be reached from the side (a tilt through the openings between
  // thumb and fingers) and close along its axis from there; rigid sweeps only, the close is checked
  bool backedOff(std::size_t k, double b, bool swept, WayIn& w) {
    const Vec3& a = dirs_[k];
    const Pose X_pre = palmBackedOff(s_.X_grasp, a, b);
    if (!clearPregrasp(m_, d_, X_pre)) return false;
    advance(Reached::Pregrasp);
    if (!(swept ? closingFree(m_, d_, a, b) : closingProbesFree(m_, d_, a, b))) return false;
    advance(Reached::Closing);
    if (out_.after(k) && approachFree(m_, d_, a, X_pre)) {
      w = {a, a, b, out_.retreat(k)};
      return true;
    }
    if (k != 0) return false;
    for (std::size_t j = 1; j < dirs_.size(); ++j)
      if (out_.after(j) && approachFree(m_, d_, dirs_[j], X_pre)) {
        w = {dirs_[j], a, b, out_.retreat(j)};
        return true;
      }
    return false;
  }

  const PlannerModel& m_;
  PlannerData& d_;
  MotionScratch& s_;
  const ApproachCandidates candidates_;
  const std::vector<Vec3>& dirs_;
  WayOut out_;
  Reached& reached_;
  bool clear_in_place_ = false, in_place_ = false;
  VecX q_in_place_;
};

}  // namespace

bool findWayIn(const PlannerModel& m, PlannerData& d, const Grasp& g, WayIn& w, Reached& reached) {
  return WaySearch(m, d, g, reached).find(w);
}

}  // namespace graspgen
