#pragma once
// The one iterative IK loop of hands and arms: damped least squares (Levenberg-Marquardt) with an
// adaptive damping. A Problem owns the configuration, the residual and the step it takes:
//   bool converged()          the current point is good enough (checked before each iteration)
//   void linearise()          Jacobian (and what the step needs) at the current point
//   bool tryStep(double lambda)  a damped step from the current point, within the joint limits;
//                             kept (and true) when it lowers the error, the current point otherwise
//   void stalled()            no damping helped: leave the current point as the result
// The fingers solve a 3-D tip position with normal equations (hand/finger_ik.cpp), the arm a 6-D
// pose with the dual form J^T (J J^T + lambda I)^-1 e (select/numeric_ik.cpp); the loop and the
// damping schedule are shared, each with its own numbers.
#include <algorithm>
#include <limits>

namespace graspgen {

struct DampingSchedule {
  double initial = 1e-3;  // lambda of the first step
  double shrink = 0.1;    // lambda *= shrink after a kept step ...
  double floor = 1e-12;   // ... but not below floor
  double grow = 10.0;     // lambda *= grow after a refused step
  int max_attempts = 8;   // refused steps per iteration before the run stalls
  double ceiling = std::numeric_limits<double>::infinity();  // or when lambda reaches this
};

enum class DlsStop { Converged, Stalled, Iterations };

template <class Problem>
DlsStop dampedLeastSquares(Problem& p, const DampingSchedule& s, int max_iterations) {
  double lambda = s.initial;
  for (int it = 0; it < max_iterations; ++it) {
    if (p.converged()) return DlsStop::Converged;
    p.linearise();
    bool improved = false;
    for (int attempt = 0; attempt < s.max_attempts && lambda < s.ceiling; ++attempt) {
      if (p.tryStep(lambda)) {
        lambda = std::max(lambda * s.shrink, s.floor);
        improved = true;
        break;
      }
      lambda *= s.grow;
    }
    if (!improved) {
      p.stalled();
      return DlsStop::Stalled;
    }
  }
  return DlsStop::Iterations;
}

}  // namespace graspgen
