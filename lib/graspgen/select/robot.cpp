#include "graspgen/select/robot.hpp"

#include "graspgen/core/error.hpp"
#include "graspgen/select/yaml_fields.hpp"

namespace graspgen {

namespace {

// arm: the URDF chain and its IK method
void readArm(YamlMap& top, const std::string& path, RobotModel& robot) {
  YamlMap arm = top.map("arm");
  if (!top.has("arm")) throw Error(path, top.where(), "missing key 'arm'", "add the arm section");
  const std::string urdf = readPath(arm, "urdf");
  const std::string base = arm.requiredText("base_link"), flange = arm.requiredText("flange_link");
  try {
    robot.arm = loadArm(urdf, base, flange);
  } catch (const Error& e) {
    // name both files: the robot file chose the links, the URDF lacks them
    throw Error(e.file(), e.where(), e.problem() + " (links named in " + path + ", " + arm.where("base_link") + ")", e.fix());
  }
  const std::string ik = arm.text("ik", "numeric");
  if (ik == "ur") {
    robot.ik.method = IkMethod::UrClosedForm;
    if (arm.has("dh")) {
      const auto d = readNumbers(arm, "dh", 6, -10, 10);
      robot.ik.dh = UrDh{d[0], d[1], d[2], d[3], d[4], d[5]};
    }
    checkUrChain(*robot.arm, robot.ik.dh, path);
  } else if (ik == "numeric") {
    robot.ik.method = IkMethod::Numeric;
  } else if (ik == "ipopt") {
    // damped least squares first, then Ipopt: only a redundant chain has a self-motion to use
    if (robot.arm->nq() <= 6)
      throw Error(path, arm.where("ik"), "expected a redundant arm (more than 6 joints) for ik: ipopt, got " +
                                             std::to_string(robot.arm->nq()) + " joints",
                  "use ik: numeric (or ur) for this arm");
    robot.ik.method = IkMethod::NumericIpopt;
  } else {
    throw Error(path, arm.where("ik"), "expected ik: ur, numeric or ipopt, got '" + ik + "'", "write ur, numeric or ipopt");
  }
  robot.ik.numeric_solutions = int(arm.integer("numeric_solutions", 4, 1, 64));
  arm.rejectUnknown();
}

void readHandAndBase(YamlMap& top, const std::string& path, RobotModel& robot) {
  YamlMap hand = top.map("hand");
  if (!top.has("hand")) throw Error(path, top.where(), "missing key 'hand'", "add the hand section");
  robot.hand = loadHand(readPath(hand, "yaml"));
  YamlMap mount = hand.map("mount");
  robot.X_FP = readPose(mount);
  mount.rejectUnknown();
  hand.rejectUnknown();

  YamlMap mb = top.map("mobile_base");
  if (!top.has("mobile_base")) throw Error(path, top.where(), "missing key 'mobile_base'", "add the mobile_base section");
  YamlMap fp = mb.map("footprint");
  robot.footprint = boxShape(readVec3(fp, "size", 1e-3, 100));
  robot.X_MB = readPose(fp);
  fp.rejectUnknown();
  YamlMap am = mb.map("arm_mount");
  if (!mb.has("arm_mount")) throw Error(path, mb.where(), "missing key 'mobile_base.arm_mount'", "give the arm base pose on the mobile base");
  robot.X_MA = readPose(am);
  am.rejectUnknown();
  mb.rejectUnknown();
}

void readAllowedCollisions(YamlMap& top, const std::string& path, RobotModel& robot) {
  YamlMap allowed = top.map("allowed_collisions");
  for (const auto& kv : allowed.node()) {
    const std::string a = kv.first.Scalar();
    const auto known = [&](const std::string& n) {
      return robot.arm->linkIndex(n) >= 0 || robot.hand->linkIndex(n) >= 0 || n == "mobile_base";
    };
    if (!known(a))
      throw Error(path, allowed.where(a), "expected an arm or hand link name or mobile_base, got '" + a + "'", "use link names of the URDFs");
    for (const std::string& b : allowed.textList(a, {})) {
      if (!known(b))
        throw Error(path, allowed.where(a), "expected an arm or hand link name or mobile_base, got '" + b + "'", "use link names of the URDFs");
      robot.allowed.insert(a < b ? std::make_pair(a, b) : std::make_pair(b, a));
    }
  }
  allowed.rejectUnknown();
}

// reach bound: sum of the joint-origin offsets after the first movable joint
double armReach(const ArmModel& A) {
  double reach = 0;
  const int first = A.joints.front().link;
  for (std::size_t i = first + 1; i < A.links.size(); ++i) reach += A.tree.joints[i - 1].X_parent_joint.translation().norm();
  for (const ArmJoint& j : A.joints)
    if (j.prismatic) reach += std::max(std::abs(j.lower), std::abs(j.upper));
  return reach;
}

}  // namespace

std::shared_ptr<const RobotModel> loadRobot(const std::string& path) {
  YamlMap top = YamlMap::load(path);
  auto robot = std::make_shared<RobotModel>();
  robot->path = path;
  readArm(top, path, *robot);
  readHandAndBase(top, path, *robot);
  readAllowedCollisions(top, path, *robot);
  top.rejectUnknown();
  robot->reach += armReach(*robot->arm);
  return robot;
}

}  // namespace graspgen
