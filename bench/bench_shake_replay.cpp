// CPU of the shake per grasp, started at the grasp (today's) against replaying a motion first
// (physics/shake_replay.cpp), for both presets. The planner on this branch writes no motions, so
// the bench makes one per grasp in the style of issue 22's independent replay: the pre-grasp opens
// every joint 70 % of the way to the hand's rest posture, the palm backs off along the way from
// the palm to the contacts' centroid (approach 2 cm + backoff 1 cm), the squeeze posture pushes
// every touching fingertip DEPTH m (default 0.01, as issue 22's MuJoCo replay) into its contact. Prints held, pushed > 10 mm and CPU s per grasp.
//   bench_shake_replay LIST.yaml [N [DEPTH]]
#include <ctime>
#include <iomanip>
#include <iostream>

#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/io/grasp_list.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/physics/shake.hpp"

using namespace graspgen;

namespace {

// the squeeze posture: every touching fingertip pushed depth into its contact along the inward
// normal, by damped least squares on a numerical Jacobian of the fingertip centres (all fingers
// at once: they share joints on some hands)
VecX squeezePosture(const HandModel& hand, const Grasp& g, const VecX& q, double depth) {
  HandData data = makeHandData(hand);
  const auto tips = [&](const VecX& x) {
    forwardKinematics(hand, data, x);
    std::vector<Vec3> t;
    for (size_t f = 0; f < hand.fingers.size(); ++f) t.push_back(fingertipCentre(hand, data, int(f)));
    return t;
  };
  const std::vector<Vec3> t0 = tips(q);
  const Mat3 R_PO = g.X_OP.linear().transpose();
  std::vector<int> touching;
  for (size_t f = 0; f < hand.fingers.size() && f < g.fingers.size(); ++f)
    if (g.fingers[f].status != ContactStatus::Rest) touching.push_back(int(f));
  if (touching.empty()) return q;
  MatX J = MatX::Zero(3 * Eigen::Index(touching.size()), hand.nq());
  VecX dx(3 * Eigen::Index(touching.size()));
  for (int i = 0; i < hand.nq(); ++i) {
    VecX x = q;
    x[i] += 1e-6;
    const std::vector<Vec3> t = tips(x);
    for (size_t k = 0; k < touching.size(); ++k) J.block(3 * Eigen::Index(k), i, 3, 1) = (t[size_t(touching[k])] - t0[size_t(touching[k])]) / 1e-6;
  }
  for (size_t k = 0; k < touching.size(); ++k)
    dx.segment<3>(3 * Eigen::Index(k)) = -depth * (R_PO * g.fingers[size_t(touching[k])].n_O).normalized();
  const MatX A = J * J.transpose() + 1e-4 * MatX::Identity(J.rows(), J.rows());
  return q + J.transpose() * A.ldlt().solve(dx);
}

void addMotion(const HandModel& hand, Grasp& g, double depth) {
  GraspMotion& m = g.motion;
  m.planned = true;
  Vec3 centroid = Vec3::Zero();
  int n = 0;
  for (const FingerContact& c : g.fingers)
    if (c.status != ContactStatus::Rest) centroid += c.p_O, ++n;
  const Vec3 palm = g.X_OP.translation();
  m.approach_O = n > 0 && (centroid / n - palm).norm() > 1e-6 ? Vec3((centroid / n - palm).normalized())
                                                              : Vec3(g.X_OP.linear() * Vec3::UnitZ());
  m.approach_distance = 0.02;
  m.pregrasp_backoff = 0.01;
  m.retreat_O = -m.approach_O;
  m.retreat_distance = 0.05;
  VecX q = hand.q_rest;
  for (const auto& [name, value] : g.joints)
    for (int i = 0; i < hand.nq(); ++i)
      if (hand.q_names[i] == name) q[i] = value;
  const VecX sq = squeezePosture(hand, g, q, depth);
  // every movable joint in the order of the grasp's (the list's contract); the shake reads the
  // actuated ones (a mimic joint follows its leader)
  for (const auto& [name, value] : g.joints) {
    double pre = value, squeezed = value;
    for (int i = 0; i < hand.nq(); ++i)
      if (hand.q_names[i] == name) pre = q[i] + 0.7 * (hand.q_rest[i] - q[i]), squeezed = sq[i];
    m.pregrasp.emplace_back(name, pre);
    m.squeeze.emplace_back(name, squeezed);
  }
}

double cpuSeconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

}  // namespace

int run(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: bench_shake_replay LIST.yaml [N]\n";
    return 2;
  }
  GraspList list = readGraspList(argv[1]);
  const size_t n = argc > 2 ? size_t(std::stoul(argv[2])) : list.grasps.size();
  if (list.grasps.size() > n) list.grasps.resize(n);
  const auto hand = loadHand(list.header.hand_yaml);
  const auto object = loadObjectModel(list.header.object_mesh, {list.header.object_scale, 0.0}, {});
  const double depth = argc > 3 ? std::stod(argv[3]) : 0.01;
  for (Grasp& g : list.grasps) addMotion(*hand, g, depth);
  std::cout << argv[1] << ": " << list.grasps.size() << " grasps, 1 thread\n";
  // from the grasp, replayed, replayed from the pre-grasp pose (no stand-off: what the approach costs)
  for (const char* preset : {"graspgen", "dexgraspbench"})
    for (int mode : {0, 1, 2}) {
      const bool from_grasp = mode == 0;
      ShakeOptions o = shakePreset(preset);
      if (mode == 2) o.replay_approach = !o.replay_approach;
      if (!o.preset_friction) {
        o.friction = listFriction(list, o.friction);
        o.torsional_friction = listTorsionalFriction(list);
      }
      o.from_grasp = from_grasp;
      const auto model = makeShakeModel(hand, *object, o.mass, o.link_mass);
      const double t0 = cpuSeconds();
      const auto out = shakeGrasps(*model, list.grasps, o);
      const double cpu = cpuSeconds() - t0;
      const ShakeSummary s = summarizeShake(out);
      std::cout << "  " << std::setw(13) << preset << (from_grasp ? "  from grasp      " : o.replay_approach ? "  replayed        " : "  replayed, no way") << "  held " << s.passed << "/"
                << s.shaken << "  pushed > 10 mm " << s.pushed << "  CPU " << std::fixed << std::setprecision(3)
                << cpu / double(std::max<size_t>(1, s.shaken)) << " s/grasp\n" << std::defaultfloat;
    }
  return 0;
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // a bad list: its message, not an abort
    std::cerr << "bench_shake_replay: " << e.what() << "\n";
    return 2;
  }
}
