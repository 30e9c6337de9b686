// bench_load_capacity LIST.yaml [REPEAT]: the load capacity (grasp/load_capacity.hpp) of every grasp
// of a list under the variants of scripts/quality_study.sh, with the list's shake verdict, one
// line per grasp (TSV), and the CPU per grasp of the default variant on stderr. The load and the
// torque limit are the list's shake.* parameters (else the shake's defaults), the centre of mass
// the shake's.
#include <algorithm>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <string>

#include "graspgen/core/finger_drives.hpp"
#include "graspgen/grasp/load_capacity.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/grasp/grasp_wrench.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/io/grasp_list.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/physics/mass_properties.hpp"
#include "graspgen/physics/shake.hpp"

using namespace graspgen;

namespace {

double parameter(const GraspList& list, const std::string& key, double fallback) {
  for (const auto& [k, v] : list.header.parameters)
    if (k == key) return std::stod(v);
  return fallback;
}

// An experiment beside the LP: the grasp as springs (each driven joint stiffness k, the contacts
// sticking, c0 of compliance at each contact) preloaded by the squeeze posture's forces F_c =
// -squeeze x n_c (grasp/motion/squeeze_posture.hpp). Under the load w the object moves
// u = K^-1 (G F + w), K = G C^-1 G^T, the contact forces become f = F - C^-1 G^T u; returns the
// largest friction use |f_t| / (mu f_n) over contacts and the six directions (inf: a contact lets
// go), and in *torque the largest |J^T f| over the joints.
double frictionUse(const HandModel& hand, const Grasp& g, const LoadCapacityOptions& o, double* torque) {
  struct C {
    Vec3 p, n;
    std::vector<int> joints;
  };
  std::vector<C> cs;
  for (auto* list : {&g.fingers, &g.link_contacts})
    for (size_t i = 0; i < list->size(); ++i) {
      const FingerContact& f = (*list)[i];
      if (!f.in_contact) continue;
      int l = f.link.empty() ? -1 : hand.linkIndex(f.link);
      if (l < 0)
        for (const Finger& F : hand.fingers)
          if (F.name == f.finger) l = F.tip_link;
      C c{f.p_O, f.n_O.normalized(), {}};
      while (l >= 0 && hand.links[size_t(l)].parent_joint >= 0) {
        const int j = hand.links[size_t(l)].parent_joint;
        if (hand.joints[size_t(j)].movable() && hand.joints[size_t(j)].dependsOnQ()) c.joints.push_back(j);
        l = hand.joints[size_t(j)].parent_link;
      }
      cs.push_back(c);
    }
  const double inf = std::numeric_limits<double>::infinity();
  *torque = inf;
  if (cs.size() < 2) return inf;
  HandData data = makeHandData(hand);
  VecX q = hand.q_rest;
  for (const auto& [name, value] : g.joints)
    for (int i = 0; i < hand.nq(); ++i)
      if (hand.q_names[size_t(i)] == name) q[i] = value;
  forwardKinematics(hand, data, q);
  const Eigen::Index k = Eigen::Index(cs.size());
  std::vector<int> joints;
  for (const C& c : cs)
    for (int j : c.joints)
      if (std::find(joints.begin(), joints.end(), j) == joints.end()) joints.push_back(j);
  MatX J = MatX::Zero(3 * k, Eigen::Index(joints.size()));  // contact point velocity per joint rate
  VecX kinv(Eigen::Index(joints.size()));
  for (size_t a = 0; a < joints.size(); ++a) {
    const HandJoint& H = hand.joints[size_t(joints[a])];
    const Pose X_OJ = g.X_OP * data.X_PJ[size_t(joints[a])];
    const Vec3 axis = X_OJ.linear() * H.axis;
    const bool prismatic = H.type == JointType::Prismatic;
    kinv[Eigen::Index(a)] = 1.0 / (prismatic ? FingerDrives::stiffness_linear : FingerDrives::stiffness);
    for (Eigen::Index c = 0; c < k; ++c)
      if (std::find(cs[size_t(c)].joints.begin(), cs[size_t(c)].joints.end(), joints[a]) != cs[size_t(c)].joints.end())
        J.block<3, 1>(3 * c, Eigen::Index(a)) = prismatic ? axis : Vec3(axis.cross(cs[size_t(c)].p - X_OJ.translation()));
  }
  const MatX Cm = J * kinv.asDiagonal() * J.transpose() + 1e-4 * MatX::Identity(3 * k, 3 * k);
  const Eigen::LDLT<MatX> Cf(Cm);
  MatX G = MatX::Zero(6, 3 * k);
  VecX F(3 * k);
  for (Eigen::Index c = 0; c < k; ++c) {
    const Vec3 r = cs[size_t(c)].p - o.com_O;
    G.block<3, 3>(0, 3 * c).setIdentity();
    Mat3 X;
    X << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    G.block<3, 3>(3, 3 * c) = X;
    F.segment<3>(3 * c) = -5.0 * cs[size_t(c)].n;
  }
  const MatX CinvGt = Cf.solve(G.transpose());
  const Eigen::LDLT<MatX> Kf(G * CinvGt);
  double use = 0, tau = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (const double s : {1.0, -1.0}) {
      VecX w = VecX::Zero(6);
      w.head<3>() = s * o.mass * o.acceleration * (g.X_OP.linear() * Vec3::Unit(axis));
      const VecX u = Kf.solve(G * F + w);
      const VecX f = F - CinvGt * u;
      for (Eigen::Index c = 0; c < k; ++c) {
        const Vec3 fc = f.segment<3>(3 * c), n = cs[size_t(c)].n;
        const double fn = -fc.dot(n);
        if (!(fn > 1e-9)) return inf;
        use = std::max(use, (fc + fn * n).norm() / (o.friction * fn));
      }
      tau = std::max(tau, (J.transpose() * f).cwiseAbs().maxCoeff());
    }
  *torque = tau;
  return use;
}

double cpuSeconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

int run(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: bench_load_capacity LIST.yaml [REPEAT]\n";
    return 2;
  }
  const GraspList list = readGraspList(argv[1]);
  const int repeat = argc > 2 ? std::max(1, std::stoi(argv[2])) : 1;
  const auto hand = loadHand(list.header.hand_yaml);
  const auto object = loadObjectModel(list.header.object_mesh, {list.header.object_scale, 0.0}, {});
  const ShakeOptions so;
  LoadCapacityOptions base;
  base.friction = listFriction(list, so.friction);
  base.torsional_friction = listTorsionalFriction(list);
  base.mass = parameter(list, "shake.mass", so.mass);
  base.acceleration = parameter(list, "shake.acceleration", so.acceleration);
  base.max_torque = parameter(list, "shake.max_torque", so.max_torque);
  base.has_com = true;
  base.com_O = massProperties(object->mesh, object->report.closed, base.mass).com_O;
  // the variants: name and options
  std::vector<std::pair<std::string, LoadCapacityOptions>> variants{{"base", base}};
  auto add = [&](const std::string& name, auto change) {
    LoadCapacityOptions o = base;
    change(o);
    variants.emplace_back(name, o);
  };
  add("cone8", [](LoadCapacityOptions& o) { o.cone_edges = 8; });
  add("fn10", [](LoadCapacityOptions& o) { o.max_normal_force = 10.0; });
  add("box_com", [](LoadCapacityOptions& o) { o.has_com = false; });
  add("torque05", [](LoadCapacityOptions& o) { o.max_torque *= 0.5; });
  std::cout << "fuse\tftau\trank\tframe\tshaken\tpass\tdrift_mm\tepsilon_fine\tcurvature_quality\trobustness\tcontacts";
  for (const auto& v : variants) std::cout << "\t" << v.first;
  std::cout << "\n";
  std::vector<std::vector<double>> values(variants.size());
  double cpu = 0;
  for (size_t k = 0; k < variants.size(); ++k) {
    const double t0 = cpuSeconds();
    for (int r = 0; r < repeat; ++r)
      for (const Grasp& g : list.grasps) {
        const double a = loadCapacity(*hand, *object, g, variants[k].second);
        if (r == 0) values[k].push_back(a);
      }
    if (k == 0) cpu = cpuSeconds() - t0;
  }
  for (size_t i = 0; i < list.grasps.size(); ++i) {
    const Grasp& g = list.grasps[i];
    const GraspHolding& h = g.holding;
    double tau = 0;
    const double use = frictionUse(*hand, g, base, &tau);
    std::cout << use << "\t" << tau << "\t";
    std::cout << g.rank << "\t" << g.frame_index << "\t" << h.shaken << "\t" << h.shake_pass << "\t" << h.shake_drift_mm << "\t"
              << h.epsilon_fine << "\t" << g.curvature_quality << "\t" << h.robustness << "\t" << g.contact_count;
    for (const auto& v : values) std::cout << "\t" << v[i];
    std::cout << "\n";
  }
  std::cerr << argv[1] << ": " << list.grasps.size() << " grasps, load capacity " << std::fixed << std::setprecision(1)
            << 1e6 * cpu / double(std::max<size_t>(1, list.grasps.size()) * size_t(repeat)) << " us CPU per grasp\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "bench_load_capacity: " << e.what() << "\n";
    return 2;
  }
}
