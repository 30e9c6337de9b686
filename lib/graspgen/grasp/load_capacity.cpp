#include "graspgen/grasp/load_capacity.hpp"

#include <glpk.h>

#include <algorithm>
#include <cmath>

#include "graspgen/core/parallel.hpp"
#include "graspgen/statics/glpk_thread.hpp"
#include "graspgen/grasp/grasp_wrench.hpp"
#include "graspgen/grasp/robust_quality.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/mesh/object_model.hpp"

namespace graspgen {
namespace {

// one touching contact: its point and normal (object frame) and the hand link it is on
struct LoadContact {
  ContactPoint c;
  int link = -1;
};

// the link a contact is on: its named link, else the finger's tip link (fingertip sphere)
int contactLink(const HandModel& hand, const FingerContact& f, int finger) {
  if (!f.link.empty()) {
    const int l = hand.linkIndex(f.link);
    if (l >= 0) return l;
  }
  if (finger < 0)
    for (size_t i = 0; i < hand.fingers.size(); ++i)
      if (hand.fingers[i].name == f.finger) finger = int(i);
  return finger >= 0 && size_t(finger) < hand.fingers.size() ? hand.fingers[size_t(finger)].tip_link : -1;
}

// every contact a finger presses: in contact, or touching with its contact filtered out (the
// finger still pushes there, as the shake's squeeze counts it)
std::vector<LoadContact> touchingContacts(const HandModel& hand, const Grasp& g) {
  std::vector<LoadContact> out;
  auto add = [&](const FingerContact& f, int finger) {
    if (f.status == ContactStatus::Rest || !(f.n_O.norm() > 1e-12)) return;
    out.push_back({{f.p_O, f.n_O}, contactLink(hand, f, finger)});
  };
  for (size_t i = 0; i < g.fingers.size(); ++i) add(g.fingers[i], int(i));
  for (const FingerContact& f : g.link_contacts) add(f, -1);
  return out;
}

// the driven joints (q moves them) between the palm and link l
std::vector<int> jointsToLink(const HandModel& hand, int l) {
  std::vector<int> chain;
  while (l >= 0 && size_t(l) < hand.links.size() && hand.links[size_t(l)].parent_joint >= 0) {
    const int j = hand.links[size_t(l)].parent_joint;
    const HandJoint& J = hand.joints[size_t(j)];
    if (J.movable() && J.dependsOnQ()) chain.push_back(j);
    l = J.parent_link;
  }
  return chain;
}

// the LP of the header: columns the contacts' generators then alpha; rows the 6 balance rows, one
// normal-force row per contact (when bounded) and one torque row per driven joint touched. The
// load column is set per direction and the problem re-solved from the previous basis.
struct CapacityLp {
  glp_prob* lp = nullptr;
  int alpha = 0;  // column of alpha
  CapacityLp() { lp = glp_create_prob(); }
  ~CapacityLp() { glp_delete_prob(lp); }
  CapacityLp(const CapacityLp&) = delete;
  CapacityLp& operator=(const CapacityLp&) = delete;
};

void buildLp(CapacityLp& L, const HandModel& hand, const HandData& data, const Pose& X_OP, const Vec3& com,
             const std::vector<LoadContact>& contacts, const LoadCapacityOptions& o) {
  WrenchOptions wo;
  wo.mu = o.friction;
  wo.cone_edges = o.cone_edges;
  wo.torsion = o.torsional_friction;
  wo.torque_origin = com;
  wo.lambda = 1.0;  // newtons and newton metres: the torque rows need true moments
  std::vector<ContactPoint> cps;
  for (const LoadContact& c : contacts) cps.push_back(c.c);
  const std::vector<Vec6> w = contactWrenches(cps, wo);
  const int per = wrenchesPerContact(wo), k = int(contacts.size()), n = int(w.size());
  // the driven joints some contact loads, each with the contacts beyond it
  std::vector<int> joints;
  std::vector<std::vector<int>> joint_contacts;
  for (int c = 0; c < k; ++c)
    for (int j : jointsToLink(hand, contacts[size_t(c)].link)) {
      auto it = std::find(joints.begin(), joints.end(), j);
      if (it == joints.end()) {
        joints.push_back(j);
        joint_contacts.emplace_back();
        it = joints.end() - 1;
      }
      joint_contacts[size_t(it - joints.begin())].push_back(c);
    }
  const bool bounded = o.max_normal_force > 0;
  const int rows = 6 + (bounded ? k : 0) + int(joints.size());
  glp_prob* lp = L.lp;
  glp_set_obj_dir(lp, GLP_MAX);
  glp_add_cols(lp, n + 1);
  for (int c = 1; c <= n; ++c) glp_set_col_bnds(lp, c, GLP_LO, 0.0, 0.0);
  L.alpha = n + 1;
  glp_set_col_bnds(lp, L.alpha, GLP_DB, 0.0, o.cap);
  glp_set_obj_coef(lp, L.alpha, 1.0);
  glp_add_rows(lp, rows);
  for (int r = 1; r <= 6; ++r) glp_set_row_bnds(lp, r, GLP_FX, 0.0, 0.0);
  std::vector<int> ia(1), ja(1);
  std::vector<double> ar(1);
  auto put = [&](int r, int c, double v) {
    if (v == 0.0) return;
    ia.push_back(r);
    ja.push_back(c);
    ar.push_back(v);
  };
  for (int g = 0; g < n; ++g)
    for (int r = 0; r < 6; ++r) put(r + 1, g + 1, w[size_t(g)][r]);
  int row = 7;
  if (bounded)
    for (int c = 0; c < k; ++c, ++row) {
      glp_set_row_bnds(lp, row, GLP_UP, 0.0, o.max_normal_force);
      for (int e = 0; e < per; ++e) put(row, c * per + e + 1, 1.0);  // every generator's normal part is 1
    }
  for (size_t i = 0; i < joints.size(); ++i, ++row) {
    const HandJoint& J = hand.joints[size_t(joints[i])];
    const Pose X_OJ = X_OP * data.X_PJ[size_t(joints[i])];
    const Vec3 axis = X_OJ.linear() * J.axis, at = X_OJ.translation();
    const double limit = J.type == JointType::Prismatic ? o.max_force : o.max_torque;
    glp_set_row_bnds(lp, row, GLP_DB, -limit, limit);
    for (int c : joint_contacts[i])
      for (int e = 0; e < per; ++e) {
        const Vec6& wg = w[size_t(c * per + e)];
        const Vec3 f = wg.head<3>();
        // the moment about the joint: the generator's moment about the centre of mass moved to the joint
        const double tau = J.type == JointType::Prismatic ? axis.dot(f) : axis.dot(Vec3(wg.tail<3>()) + (com - at).cross(f));
        put(row, c * per + e + 1, tau);
      }
  }
  glp_load_matrix(lp, int(ia.size()) - 1, ia.data(), ja.data(), ar.data());
}

// alpha for the load along d_O (object frame, unit)
double solveDirection(CapacityLp& L, const Vec3& d_O, double load) {
  int ind[4] = {0, 1, 2, 3};
  double val[4] = {0, load * d_O.x(), load * d_O.y(), load * d_O.z()};
  glp_set_mat_col(L.lp, L.alpha, 3, ind, val);
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.it_lim = 5000;  // a few dozen pivots normally; a degenerate problem must not cycle (no clock)
  int ret = glp_simplex(L.lp, &parm);
  if (ret != 0) {  // a singular basis: start again from the trivial one (alpha = 0 is feasible)
    glp_std_basis(L.lp);
    ret = glp_simplex(L.lp, &parm);
  }
  if (ret != 0 || glp_get_status(L.lp) != GLP_OPT) return 0.0;
  return std::max(0.0, glp_get_obj_val(L.lp));
}

double capacityWith(const HandModel& hand, HandData& data, const ObjectModel& object, const Grasp& g,
                    const LoadCapacityOptions& o) {
  const std::vector<LoadContact> contacts = touchingContacts(hand, g);
  const double load = o.mass * o.acceleration;
  if (contacts.empty() || !(load > 0) || !g.X_OP.matrix().allFinite()) return 0.0;
  for (const LoadContact& c : contacts)
    if (!c.c.p.allFinite() || !c.c.n.allFinite()) return 0.0;
  forwardKinematics(hand, data, namedJointValues(hand, hand.q_rest, g.joints));
  freeGlpkAtThreadExit();
  glp_term_out(GLP_OFF);
  CapacityLp L;
  const Vec3 com = o.has_com ? o.com_O : object.bounds.centre();
  buildLp(L, hand, data, g.X_OP, com, contacts, o);
  double alpha = o.cap;
  for (int axis = 0; axis < 3 && alpha > 0; ++axis)
    for (const double s : {1.0, -1.0}) {
      const Vec3 d_O = g.X_OP.linear() * (s * Vec3::Unit(axis));  // the shake's palm-frame directions
      alpha = std::min(alpha, solveDirection(L, d_O, load));
      if (alpha <= 0) break;
    }
  return alpha;
}

}  // namespace

double loadCapacity(const HandModel& hand, const ObjectModel& object, const Grasp& g, const LoadCapacityOptions& o) {
  HandData data = makeHandData(hand);
  return capacityWith(hand, data, object, g, o);
}

void computeLoadCapacity(const HandModel& hand, const ObjectModel& object, std::vector<Grasp>& grasps,
                         const LoadCapacityOptions& o) {
  parallelFor(grasps.size(), o.threads, o.cancel, [&] { return makeHandData(hand); },
              [&](HandData& data, size_t i) {
                grasps[i].holding.load_capacity = capacityWith(hand, data, object, grasps[i], o);
                grasps[i].holding.has_load_capacity = true;
              });
}

bool holdingRankedBefore(const Grasp& a, const Grasp& b) {
  if (a.holding.load_capacity != b.holding.load_capacity) return a.holding.load_capacity > b.holding.load_capacity;
  return robustRankedBefore(a, b);
}

void rankGraspsHolding(std::vector<Grasp>& grasps) {
  std::stable_sort(grasps.begin(), grasps.end(), holdingRankedBefore);
  for (size_t i = 0; i < grasps.size(); ++i) grasps[i].rank = int(i + 1);
}

}  // namespace graspgen
