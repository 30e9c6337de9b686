#pragma once
// Fingertip-position IK of one finger (FCL style: a Request in, a Result out).
// Closed form when the kinematics allow it (found at load time, analyseFingerIK): an azimuth joint
// followed by parallel planar joints in one variable, or in two variables where the first planar
// joint is driven alone (then the tip distance to that joint depends on the second variable only:
// a 1-D root search). Otherwise, or as a polish, damped least squares (Levenberg-Marquardt) with
// joint-limit clamping and deterministic restarts. Fingers with fewer than 3 DOF (Barrett) get the
// least-squares best configuration; `reached` tells whether it is within tolerance.
#include <cstdint>
#include <vector>

#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"

namespace graspgen {

// which solver solveFingerIK uses
enum class FingerIKMethod { Auto, Numeric };

struct FingerIKRequest {
  double tolerance = 1e-4;                  // reached when the tip centre is this close (m)
  const std::vector<bool>* locked = nullptr;  // [nq] locked[i]: actuated joint i keeps its value in q
  FingerIKMethod method = FingerIKMethod::Auto;  // Numeric: skip the closed form (tests, bench)
  int max_iterations = 60;                  // per numeric start
  int restarts = 12;                        // numeric starts beyond q and q_rest (fixed Halton seeds)
};

struct FingerIKResult {
  bool reached = false;   // error <= tolerance
  double error = 0;       // |tip(q) - target| at the returned q (m)
  bool closed_form = false;  // the closed form produced the returned q
  int fk_evaluations = 0;    // finger FK calls spent (cost figure)
};

// writes only the finger's (unlocked) entries of q; mimic joints follow; within limits;
// deterministic; on return scratch holds the finger's FK at q
FingerIKResult solveFingerIK(const HandModel& model, HandData& scratch, int finger, const Vec3& p_P_target,
                             VecX& q, const FingerIKRequest& request = {});

// closed-form structure of a finger (called by loadHand; rest: FK data at q_rest)
FingerIKStructure analyseFingerIK(const HandModel& model, const HandData& rest, int finger);

}  // namespace graspgen

namespace graspgen {

// solve rate and time of finger IK on targets from FK of random in-limit configurations
struct FingerIKStats {
  int targets = 0, solved = 0;
  double mean_seconds = 0;  // per solveFingerIK call
  double worst_error = 0;   // among solved targets (m)
};
// IK starts from q_rest; seed fixes the targets
FingerIKStats measureFingerIK(const HandModel& model, int finger, int targets, FingerIKMethod method, std::uint64_t seed);

}  // namespace graspgen
