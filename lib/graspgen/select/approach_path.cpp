#include "graspgen/select/approach_path.hpp"

#include <algorithm>
#include <cmath>

#include "graspgen/core/error.hpp"

namespace graspgen {

VecX actuatedJoints(const HandModel& H, const std::vector<std::pair<std::string, double>>& named, const std::string& path,
                    const std::string& where) {
  VecX q(H.nq());
  for (int i = 0; i < H.nq(); ++i) {
    const auto it = std::find_if(named.begin(), named.end(), [&](const auto& j) { return j.first == H.q_names[i]; });
    if (it == named.end())
      throw Error(path, where, "expected a value for hand joint '" + H.q_names[i] + "' of hand '" + H.name + "', got none",
                  "use a grasp list made for this hand");
    q[i] = it->second;
    // a damaged or hand-made list must not carry a joint outside the hand's limits into a solution
    if (!std::isfinite(q[i]) || q[i] < H.q_lower[i] - 1e-6 || q[i] > H.q_upper[i] + 1e-6)
      throw Error(path, where, "joint '" + H.q_names[i] + "' is " + std::to_string(q[i]) + ", outside the limits [" +
                                   std::to_string(H.q_lower[i]) + ", " + std::to_string(H.q_upper[i]) + "] of hand '" + H.name + "'",
                  "regenerate the list with graspgen for this hand");
  }
  return q;
}

std::vector<ApproachStep> approachSteps(const HandModel& H, const Grasp& g, const VecX& q_grasp, const Pose& X_WO,
                                        double step, const std::string& path) {
  std::vector<ApproachStep> steps;
  const GraspMotion& m = g.motion;
  if (!m.planned || step <= 0) return steps;
  const VecX q_pre = actuatedJoints(H, m.pregrasp, path, "grasp rank " + std::to_string(g.rank) + ", motion.pregrasp");
  const Pose X_WP_grasp = X_WO * g.X_OP;
  const Vec3 a_W = X_WO.linear() * m.approach_O.normalized(), c_W = X_WO.linear() * m.close_O.normalized();
  // palm at offset s_a along the approach before the pre-grasp, s_c along the close before the grasp, joints q
  auto at = [&](double s_a, double s_c, const VecX& q, bool closing) {
    ApproachStep st;
    st.X_WP = X_WP_grasp;
    st.X_WP.translation() -= s_a * a_W + s_c * c_W;
    st.q_hand = q;
    st.closing = closing;
    steps.push_back(st);
  };
  const double d = m.approach_distance, b = m.pregrasp_backoff;
  // the approach: stand-off to pre-grasp, open hand; each step no longer than `step`
  const int n_approach = std::max(1, int(std::ceil(d / step - 1e-9)));
  for (int k = 0; k <= n_approach; ++k) at(d * (1.0 - double(k) / n_approach), b, q_pre, false);
  // the close: palm on by the backoff while the joints go from the pre-grasp to the grasp; in
  // place (backoff 0): the joints alone, in steps of about a tenth of their travel
  const int n_close = b > 0 ? std::max(2, int(std::ceil(b / step - 1e-9))) : 10;
  for (int k = 1; k < n_close; ++k) {
    const double t = double(k) / n_close;
    at(0.0, b * (1.0 - t), q_pre + t * (q_grasp - q_pre), true);
  }
  return steps;
}

}  // namespace graspgen
