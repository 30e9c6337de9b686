#include "graspgen/select/arm_ik.hpp"

#include <cmath>

#include "graspgen/core/error.hpp"

namespace graspgen {
namespace {

// q + 2 pi k nearest ref inside [lo, hi]; false when no such value exists
bool intoLimits(double q, double ref, double lo, double hi, double& out) {
  const double two_pi = 2.0 * M_PI;
  double best = 0.0, best_d = std::numeric_limits<double>::infinity();
  const double k0 = std::round((ref - q) / two_pi);
  for (int dk = -2; dk <= 2; ++dk) {
    const double v = q + (k0 + dk) * two_pi;
    if (v < lo - 1e-12 || v > hi + 1e-12) continue;
    const double d = std::abs(v - ref);
    if (d < best_d) { best_d = d; best = std::min(hi, std::max(lo, v)); }
  }
  if (!std::isfinite(best_d)) return false;
  out = best;
  return true;
}

}  // namespace

ArmIkData makeArmIkData(const ArmModel& model, const ArmIkConfig& config) {
  ArmIkData d;
  d.numeric = makeNumericIkData(model);
  if (config.method == IkMethod::NumericIpopt) d.ipopt = makeIpoptIkData(model, config.ipopt);
  return d;
}

ArmIkOutcome solveArmIk(const ArmModel& model, const ArmIkConfig& config, ArmIkData& data,
                        const Pose& X_BF, const VecX& ref, Rng& rng, std::vector<VecX>& out) {
  ArmIkOutcome outcome;
  if (config.method == IkMethod::UrClosedForm) {
    urInverse(config.dh, X_BF, config.ur, data.ur);
    outcome.branches = data.ur.count;
    for (int b = 0; b < data.ur.count; ++b) {
      VecX q(6);
      bool ok = true;
      for (int i = 0; i < 6 && ok; ++i)
        ok = intoLimits(data.ur.q[b][i], ref[i], model.joints[i].lower, model.joints[i].upper, q[i]);
      if (ok)
        out.push_back(q);
      else
        ++outcome.limit_rejected;
    }
    return outcome;
  }
  // numeric: repeated solves, the first from ref, keep distinct solutions
  const std::size_t first = out.size();
  for (int round = 0; round < config.numeric_rounds; ++round) {
    if (static_cast<int>(out.size() - first) >= config.numeric_solutions) break;
    VecX seed = ref;
    if (round > 0)
      for (int i = 0; i < model.nq(); ++i) {
        const ArmJoint& j = model.joints[i];
        const double lo = std::isfinite(j.lower) ? j.lower : -M_PI;
        const double hi = std::isfinite(j.upper) ? j.upper : M_PI;
        seed[i] = rng.uniform(lo, hi);
      }
    numericIk(model, data.numeric, X_BF, seed, rng, config.numeric, data.numeric_result);
    if (!data.numeric_result.success) {
      if (round == 0) break;  // the full restart budget failed once: treat as unreachable
      continue;
    }
    if (config.method == IkMethod::NumericIpopt)
      refineIk(model, data.ipopt, data.numeric, X_BF, config.numeric, rng, data.numeric_result.q);
    bool distinct = true;
    for (std::size_t k = first; k < out.size() && distinct; ++k)
      distinct = (out[k] - data.numeric_result.q).cwiseAbs().maxCoeff() > 1e-3;
    if (distinct) out.push_back(data.numeric_result.q);
  }
  outcome.branches = static_cast<int>(out.size() - first);
  return outcome;
}

void checkUrChain(const ArmModel& model, const UrDh& dh, const std::string& file) {
  if (model.nq() != 6)
    throw Error(file, "arm.ik", "expected a 6-joint chain for the UR closed form, got " +
                                    std::to_string(model.nq()) + " joints",
                "use ik: numeric for this arm");
  ArmData data = makeArmData(model);
  Rng rng(12345);
  for (int k = 0; k < 16; ++k) {
    UrJoints q{};
    VecX v(6);
    for (int i = 0; i < 6; ++i) v[i] = q[i] = k == 0 ? 0.0 : rng.uniform(-M_PI, M_PI);
    forwardKinematics(model, data, v);
    const Pose X = urForward(dh, q);
    const double e = (X.matrix() - flangePose(data).matrix()).cwiseAbs().maxCoeff();
    if (e > 1e-9)
      throw Error(file, "arm.ik",
                  "expected the URDF chain to match the UR DH model (base_link = DH base, "
                  "flange_link = DH flange), got a difference of " + std::to_string(e),
                  "fix the dh numbers, or pick the DH base/flange links, or use ik: numeric");
  }
}

}  // namespace graspgen
