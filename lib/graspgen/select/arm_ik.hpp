#pragma once
// Arm IK front end used by the selector: the UR closed form when the robot file declares a UR
// arm (all branches), the numeric solver otherwise (several distinct solutions from restarts),
// for redundant arms optionally each numeric solution refined by Ipopt towards the centre of the
// joint ranges (ipopt_ik.hpp). Every returned configuration is within the joint limits.
#include <vector>

#include "graspgen/core/rng.hpp"
#include "graspgen/select/arm_model.hpp"
#include "graspgen/select/ipopt_ik.hpp"
#include "graspgen/select/numeric_ik.hpp"
#include "graspgen/select/ur_kinematics.hpp"

namespace graspgen {

// Numeric: damped least squares only; NumericIpopt: the same, then each solution refined by Ipopt
enum class IkMethod { UrClosedForm, Numeric, NumericIpopt };

struct ArmIkConfig {
  IkMethod method = IkMethod::Numeric;
  UrDh dh;                    // used by UrClosedForm
  UrIkRequest ur;             // closed-form options
  NumericIkRequest numeric;   // numeric options
  IpoptIkRequest ipopt;       // NumericIpopt refinement options
  int numeric_solutions = 4;  // distinct numeric solutions wanted per pose
  int numeric_rounds = 8;     // numeric solver calls per pose (each with its own restarts)
};

// per-thread scratch
struct ArmIkData {
  NumericIkData numeric;
  UrIkResult ur;
  NumericIkResult numeric_result;
  IpoptIkData ipopt;  // NumericIpopt only
};

ArmIkData makeArmIkData(const ArmModel& model, const ArmIkConfig& config = {});

// what one IK call found
struct ArmIkOutcome {
  int branches = 0;        // solutions before joint limits (0: unreachable)
  int limit_rejected = 0;  // branches with no representative inside the joint limits
};

// solutions for flange pose X_BF in the arm base frame, appended to out [k][nq]; for the closed
// form each joint angle is moved by multiples of 2 pi to the value nearest ref[i] inside the limits
ArmIkOutcome solveArmIk(const ArmModel& model, const ArmIkConfig& config, ArmIkData& data,
                        const Pose& X_BF, const VecX& ref, Rng& rng, std::vector<VecX>& out);

// throws Error(file) unless the chain's FK equals the UR DH FK (base_link = DH base frame,
// flange_link = DH flange frame) within 1e-9 m on a fixed set of configurations
void checkUrChain(const ArmModel& model, const UrDh& dh, const std::string& file);

}  // namespace graspgen
