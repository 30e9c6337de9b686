#include "graspgen/select/selector.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "graspgen/core/error.hpp"
#include "graspgen/core/parallel.hpp"
#include "graspgen/select/approach_path.hpp"
#include "graspgen/select/robot_collision.hpp"

namespace graspgen {
namespace {

using Clock = std::chrono::steady_clock;

// a grasp made ready once for every base: world poses and the base-independent hand checks
struct PreparedGrasp {
  int index = 0;
  VecX q_hand;
  Pose X_WP, X_WF;
  std::vector<std::vector<Pose>> X_WS;  // hand shapes in the world
  CollisionVerdict hand;
  std::vector<ApproachStep> way_in;     // stand-off to grasp (empty: no motion, or not checked)
  CollisionVerdict way;                 // the hand along way_in vs the scene (and the object)
};

// one base's share of the work, merged in base order
struct BaseOutcome {
  BasePose base;
  SelectSummary counts;  // this base's counts (summary fields only)
  std::vector<SelectSolution> solutions;
};

struct Worker {
  RobotCollisionData collision;
  ArmData arm;
  ArmIkData ik;
  std::vector<VecX> branches;
  std::vector<Pose> X_WL;
};

void countFailure(SelectSummary& s, const CollisionVerdict& v) {
  ++s.reasons[v.reason];
  if (!v.obstacle.empty()) ++s.obstacles[v.obstacle];
  if (!v.links.empty()) ++s.links[v.links];
}

// the summary's plain counters, summed field by field when bases merge
constexpr long SelectSummary::*kCounters[] = {
    &SelectSummary::bases_sampled, &SelectSummary::bases_in_collision, &SelectSummary::candidates,
    &SelectSummary::unreachable,   &SelectSummary::hand_vs_mobile_base, &SelectSummary::ik_branches,
    &SelectSummary::joint_limits,  &SelectSummary::configurations,      &SelectSummary::valid,
    &SelectSummary::clearance,     &SelectSummary::ipopt_refined,       &SelectSummary::ipopt_no_gain,
    &SelectSummary::ipopt_blocked, &SelectSummary::approach_unreachable, &SelectSummary::approach_collision};

void addCounts(SelectSummary& a, const SelectSummary& b) {
  for (long SelectSummary::*c : kCounters) a.*c += b.*c;
  for (const auto& [k, v] : b.reasons) a.reasons[k] += v;
  for (const auto& [k, v] : b.obstacles) a.obstacles[k] += v;
  for (const auto& [k, v] : b.links) a.links[k] += v;
}

// actuated hand joints of a grasp from its joints-by-name; the grasp's other movable joints must
// match the hand model's fixed/mimic values
VecX handJoints(const HandModel& H, const Grasp& g, const std::string& path) {
  const std::string where = "grasp rank " + std::to_string(g.rank);
  const VecX q = actuatedJoints(H, g.joints, path, where);
  const auto names = H.movableJointNames();
  const VecX values = H.movableJointValues(q);
  for (const std::string& n : names)
    if (std::none_of(g.joints.begin(), g.joints.end(), [&](const auto& j) { return j.first == n; }))
      throw Error(path, where, "expected every movable joint of hand '" + H.name + "', got no value for '" + n + "'",
                  "use a grasp list made for this hand");
  for (const auto& [name, v] : g.joints) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end())
      throw Error(path, where, "expected joints of hand '" + H.name + "', got unknown joint '" + name + "'",
                  "use a grasp list made for this hand");
    if (std::abs(values[it - names.begin()] - v) > 1e-6)
      throw Error(path, where, "joint '" + name + "' is " + std::to_string(v) + " in the list but " +
                                   std::to_string(values[it - names.begin()]) + " in the hand model (fixed or mimic joint)",
                  "use a grasp list made with this hand.yaml");
  }
  return q;
}

// the arm at q on base X_WA: link poses into w.X_WL, then checkArm
CollisionVerdict placeArm(const RobotCollisionModel& CM, Worker& w, const Pose& X_WA, const VecX& q) {
  const ArmModel& A = *CM.robot->arm;
  forwardKinematics(A, w.arm, q);
  for (std::size_t l = 0; l < A.links.size(); ++l) w.X_WL[l] = X_WA * w.arm.X_PL[l];
  return checkArm(CM, w.collision, w.X_WL);
}

Pose basePoseWorld(const BasePose& b, double height) {
  Pose X = b.X_WM();
  X.translation().z() = height;
  return X;
}

// what one base needs to try its grasps
struct BaseFrame {
  int index = 0;
  Pose X_WM, X_WA, X_AW;
  Vec3 p_A_J1;  // first movable joint origin at q = 0: the reach bound is measured from there
  VecX ref;     // IK reference configuration
};

// a valid configuration q of grasp g on base f, with its clearance
SelectSolution makeSolution(const SelectProblem& P, const BaseFrame& f, const BaseOutcome& out, const PreparedGrasp& g,
                            int branch, const VecX& q, const Clearance& gap, bool refined, Clock::time_point t0,
                            std::clock_t c0) {
  const ArmModel& A = *P.robot->arm;
  SelectSolution s;
  s.base_index = f.index;
  s.base = out.base;
  s.X_WM = f.X_WM;
  s.X_WA = f.X_WA;
  const Grasp& G = P.grasps->grasps[std::size_t(g.index)];
  s.grasp_index = g.index;
  s.grasp_rank = G.rank;
  s.frame_index = G.frame_index;
  s.branch = branch;
  const auto names = A.jointNames();
  for (int i = 0; i < A.nq(); ++i) s.arm_joints.emplace_back(names[i], q[i]);
  s.X_WP = g.X_WP;
  s.X_WF = g.X_WF;
  s.q_arm = q;
  s.q_hand = g.q_hand;
  s.hand_joints = G.joints;
  s.limit_margin = jointLimitMargin(A, q);
  s.clearance = gap.distance;
  s.clearance_between = gap.between;
  s.ipopt_refined = refined;
  s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  s.cpu_seconds = double(std::clock() - c0) / CLOCKS_PER_SEC;
  return s;
}

// the redundancy spent on the joint-limit margin, only for a configuration that is already a
// solution (Ipopt costs ~100 DLS solves); the refined one must pass again. True when q changed.
bool refineBranch(const SelectOptions& O, const RobotCollisionModel& CM, Worker& w, const BaseFrame& f,
                  const Pose& X_AF, Rng& rng, VecX& q, Clearance& gap, SelectSummary& counts) {
  const RobotModel& R = *CM.robot;
  VecX r = q;
  if (!refineIk(*R.arm, w.ik.ipopt, w.ik.numeric, X_AF, R.ik.numeric, rng, r).improved) {
    ++counts.ipopt_no_gain;
    return false;
  }
  Clearance gap_r;
  if (placeArm(CM, w, f.X_WA, r).free && (gap_r = robotClearance(CM, w.collision)).distance >= O.clearance) {
    q = r;
    gap = gap_r;
    ++counts.ipopt_refined;
    return true;
  }
  ++counts.ipopt_blocked;
  return false;
}

// the arm's IK branches for grasp g on base f; false when none is left to check
bool reachGrasp(const RobotModel& R, Worker& w, const BaseFrame& f, const Pose& X_AF, Rng& rng, SelectSummary& counts) {
  if ((X_AF.translation() - f.p_A_J1).norm() > R.reach + 1e-9) {
    ++counts.unreachable;
    ++counts.reasons["unreachable"];
    return false;
  }
  w.branches.clear();
  const ArmIkOutcome ik = solveArmIk(*R.arm, R.ik, w.ik, X_AF, f.ref, rng, w.branches);
  counts.ik_branches += ik.branches;
  if (ik.branches == 0) {
    ++counts.unreachable;
    ++counts.reasons["unreachable"];
    return false;
  }
  counts.joint_limits += ik.limit_rejected;
  if (ik.limit_rejected) counts.reasons["joint_limits"] += ik.limit_rejected;
  return !w.branches.empty();
}

// the arm from its grasp configuration q out to the stand-off along g's way in, each step an IK
// solve seeded by the step before (one start: a restart could jump to another branch) that moves
// no joint more than approach_joint_step, then the arm and the hand checked there. False, with the
// reason counted, when the arm cannot follow or collides; the hand is placed back at the grasp.
bool walkApproach(const SelectOptions& O, const RobotCollisionModel& CM, Worker& w, const BaseFrame& f,
                  const PreparedGrasp& g, const VecX& q, Rng& rng, SelectSolution& s, SelectSummary& counts) {
  const RobotModel& R = *CM.robot;
  const Pose X_PF = R.X_FP.inverse();
  NumericIkRequest request = R.ik.numeric;
  request.max_starts = 1;
  VecX prev = q;
  bool ok = true;
  for (int k = int(g.way_in.size()) - 1; k >= 0 && ok; --k) {
    const ApproachStep& st = g.way_in[std::size_t(k)];
    numericIk(*R.arm, w.ik.numeric, f.X_AW * st.X_WP * X_PF, prev, rng, request, w.ik.numeric_result);
    const NumericIkResult& ik = w.ik.numeric_result;
    if (!ik.success || (ik.q - prev).cwiseAbs().maxCoeff() > O.approach_joint_step) {
      ++counts.approach_unreachable;
      ++counts.reasons["approach_unreachable"];
      ok = false;
      break;
    }
    placeHand(w.collision, st.X_WS);
    CollisionVerdict v = checkHandVsBase(CM, w.collision);
    if (v.free) v = placeArm(CM, w, f.X_WA, ik.q);
    if (!v.free) {
      ++counts.approach_collision;
      v.reason = "approach_" + v.reason;
      countFailure(counts, v);
      ok = false;
    }
    prev = ik.q;
  }
  placeHand(w.collision, g.X_WS);
  if (!ok) return false;
  s.approach_checked = true;
  s.q_arm_standoff = prev;
  s.X_WP_standoff = g.way_in.front().X_WP;
  s.X_WF_standoff = s.X_WP_standoff * X_PF;
  const auto names = R.arm->jointNames();
  for (int i = 0; i < R.arm->nq(); ++i) s.arm_joints_standoff.emplace_back(names[std::size_t(i)], prev[i]);
  const auto hand_names = R.hand->movableJointNames();
  const VecX hand_values = R.hand->movableJointValues(g.way_in.front().q_hand);
  for (std::size_t i = 0; i < hand_names.size(); ++i) s.hand_joints_standoff.emplace_back(hand_names[i], hand_values[Eigen::Index(i)]);
  return true;
}

// every branch of grasp g on base f: collisions, clearance, refinement, the way in; false once the
// base has its solutions
bool tryBranches(const SelectProblem& P, const SelectOptions& O, const RobotCollisionModel& CM, Worker& w,
                 const BaseFrame& f, const PreparedGrasp& g, const Pose& X_AF, Rng& rng, BaseOutcome& out,
                 Clock::time_point t0, std::clock_t c0) {
  for (std::size_t k = 0; k < w.branches.size(); ++k) {
    VecX q = w.branches[k];
    ++out.counts.configurations;
    const CollisionVerdict av = placeArm(CM, w, f.X_WA, q);
    if (!av.free) {
      countFailure(out.counts, av);
      continue;
    }
    Clearance gap = robotClearance(CM, w.collision);
    if (gap.distance < O.clearance) {
      ++out.counts.clearance;
      ++out.counts.reasons["clearance"];
      ++out.counts.links[gap.between];
      continue;
    }
    const bool refined = P.robot->ik.method == IkMethod::NumericIpopt && refineBranch(O, CM, w, f, X_AF, rng, q, gap, out.counts);
    SelectSolution s = makeSolution(P, f, out, g, int(k), q, gap, refined, t0, c0);
    if (!g.way_in.empty() && !walkApproach(O, CM, w, f, g, q, rng, s, out.counts)) continue;
    ++out.counts.valid;
    out.solutions.push_back(std::move(s));
    if (int(out.solutions.size()) >= O.solutions_per_base) return false;
  }
  return true;
}

void runBase(const SelectProblem& P, const SelectOptions& O, const RobotCollisionModel& CM,
             const std::vector<PreparedGrasp>& grasps, Worker& w, int b, BaseOutcome& out, Clock::time_point t0, std::clock_t c0) {
  const RobotModel& R = *P.robot;
  out.base = sampleBasePose(O.ring, P.X_WO.translation(), O.seed, std::uint64_t(b));
  out.counts.bases_sampled = 1;
  BaseFrame f;
  f.index = b;
  f.X_WM = basePoseWorld(out.base, O.ring.base_height);
  const CollisionVerdict bv = checkBase(CM, w.collision, f.X_WM);
  if (!bv.free) {
    out.counts.bases_in_collision = 1;
    countFailure(out.counts, bv);
    return;
  }
  f.X_WA = f.X_WM * R.X_MA;
  f.X_AW = f.X_WA.inverse();
  f.p_A_J1 = firstJointFrame(*R.arm).translation();
  f.ref = VecX::Zero(R.arm->nq());
  for (const PreparedGrasp& g : grasps) {
    throwIfCancelled(O.cancel);
    if (!g.hand.free || !g.way.free) continue;
    ++out.counts.candidates;
    const Pose X_AF = f.X_AW * g.X_WF;
    Rng rng = Rng(O.seed ^ 0x5e1ec7ULL).split(std::uint64_t(b) * 1000003ULL + std::uint64_t(g.index));
    if (!reachGrasp(R, w, f, X_AF, rng, out.counts)) continue;
    placeHand(w.collision, g.X_WS);
    const CollisionVerdict hb = checkHandVsBase(CM, w.collision);
    if (!hb.free) {
      ++out.counts.hand_vs_mobile_base;
      countFailure(out.counts, hb);
      continue;
    }
    if (!tryBranches(P, O, CM, w, f, g, X_AF, rng, out, t0, c0)) return;
  }
}

}  // namespace

std::vector<Pose> armLinkPoses(const RobotModel& robot, const SelectSolution& s) {
  ArmData d = makeArmData(*robot.arm);
  forwardKinematics(*robot.arm, d, s.q_arm);
  std::vector<Pose> X(d.X_PL.size());
  for (std::size_t l = 0; l < X.size(); ++l) X[l] = s.X_WA * d.X_PL[l];
  return X;
}

namespace {

std::vector<Worker> makeWorkers(const RobotCollisionModel& CM, int threads) {
  const RobotModel& R = *CM.robot;
  std::vector<Worker> workers(static_cast<std::size_t>(threads));
  for (Worker& w : workers) {
    w.collision = makeRobotCollisionData(CM);
    w.arm = makeArmData(*R.arm);
    w.ik = makeArmIkData(*R.arm, R.ik);
    w.X_WL.assign(R.arm->links.size(), Pose::Identity());
  }
  return workers;
}

// grasps: joints by name, world poses, hand vs scene and object (independent of the base)
std::vector<PreparedGrasp> prepareGrasps(const SelectProblem& P, const SelectOptions& O, const RobotCollisionModel& CM,
                                         std::vector<Worker>& workers, int n_grasps) {
  const RobotModel& R = *P.robot;
  const Pose X_PF = R.X_FP.inverse();
  std::vector<PreparedGrasp> grasps(static_cast<std::size_t>(n_grasps));
  // joint checks first, in order, of every grasp of the list (also those past max_grasps): the
  // first bad grasp is named
  for (int i = 0; i < int(P.grasps->grasps.size()); ++i) {
    const Grasp& G = P.grasps->grasps[std::size_t(i)];
    const VecX q = handJoints(*R.hand, G, P.grasps_path);
    const std::vector<ApproachStep> way_in = approachSteps(*R.hand, G, q, P.X_WO, O.approach_step, P.grasps_path);
    if (i >= n_grasps) continue;
    grasps[i].index = i;
    grasps[i].q_hand = q;
    grasps[i].way_in = way_in;
  }
  // a worker's exception is rethrown after the join (runThreads); the other workers stop at their
  // next item
  std::atomic<int> next{0};
  runThreads(int(workers.size()), [&](int t, const std::atomic<bool>& failed) {
    Worker& w = workers[std::size_t(t)];
    for (int i = next++; i < n_grasps && !failed; i = next++) {
      throwIfCancelled(O.cancel);
      PreparedGrasp& g = grasps[std::size_t(i)];
      g.X_WP = P.X_WO * P.grasps->grasps[std::size_t(i)].X_OP;
      g.X_WF = g.X_WP * X_PF;
      g.hand = checkHandStatic(CM, w.collision, g.X_WP, g.q_hand, P.grasps->grasps[std::size_t(i)], g.X_WS);
      // the way in: the open hand before the close also clear of the object
      for (std::size_t k = 0; k < g.way_in.size() && g.hand.free && g.way.free; ++k) {
        ApproachStep& st = g.way_in[k];
        g.way = checkHandVsScene(CM, w.collision, st.X_WP, st.q_hand, st.X_WS, !st.closing);
        if (!g.way.free) g.way.reason = "approach_" + g.way.reason;
      }
    }
  });
  return grasps;
}

// bases: taken in increasing order; once the finished prefix holds enough solutions, no later
// base is started (and any later base already running is dropped from the merge). Returns the
// number of bases merged.
int runBases(const SelectProblem& P, const SelectOptions& O, const RobotCollisionModel& CM,
             const std::vector<PreparedGrasp>& grasps, std::vector<Worker>& workers, std::vector<BaseOutcome>& outcomes,
             Clock::time_point t0, std::clock_t c0) {
  const int N = O.base_samples;
  outcomes.assign(static_cast<std::size_t>(N), BaseOutcome{});
  std::vector<char> done(static_cast<std::size_t>(N), 0);
  std::atomic<int> next{0}, cutoff{N};
  std::mutex mutex;
  int prefix_end = 0;
  long prefix_solutions = 0;
  runThreads(int(workers.size()), [&](int t, const std::atomic<bool>& failed) {
    Worker& w = workers[std::size_t(t)];
    for (;;) {
      const int b = next++;
      if (b >= N || b >= cutoff.load() || failed) return;
      runBase(P, O, CM, grasps, w, b, outcomes[std::size_t(b)], t0, c0);
      std::lock_guard<std::mutex> lock(mutex);
      done[std::size_t(b)] = 1;
      while (prefix_end < cutoff.load() && done[std::size_t(prefix_end)]) {
        prefix_solutions += long(outcomes[std::size_t(prefix_end)].solutions.size());
        ++prefix_end;
        if (prefix_solutions >= O.solutions) cutoff = prefix_end;
      }
    }
  });
  return cutoff.load();
}

}  // namespace

SelectResult selectGrasps(const SelectProblem& P, const SelectOptions& O) {
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  ensure(P.robot && P.scene && P.grasps, "selectGrasps: incomplete problem");
  const RobotCollisionModel CM = makeRobotCollisionModel(P.robot, *P.scene, P.object, P.X_WO);
  const int threads = std::max(1, O.threads);
  std::vector<Worker> workers = makeWorkers(CM, threads);
  const int n_grasps = O.max_grasps > 0 ? std::min<int>(O.max_grasps, int(P.grasps->grasps.size()))
                                        : int(P.grasps->grasps.size());
  const std::vector<PreparedGrasp> grasps = prepareGrasps(P, O, CM, workers, n_grasps);
  std::vector<BaseOutcome> outcomes;
  const int end = runBases(P, O, CM, grasps, workers, outcomes, t0, c0);

  SelectResult result;
  SelectSummary& S = result.summary;
  S.threads = threads;
  S.grasps_in_list = long(P.grasps->grasps.size());
  S.grasps_tried = n_grasps;
  for (const PreparedGrasp& g : grasps) {
    if (!g.hand.free) {
      ++S.grasps_hand_in_collision;
      countFailure(S, g.hand);
    } else if (!g.way.free) {
      ++S.grasps_approach_blocked;
      countFailure(S, g.way);
    }
    S.grasps_without_motion += !P.grasps->grasps[std::size_t(g.index)].motion.planned;
  }
  for (int b = 0; b < end; ++b) {
    addCounts(S, outcomes[std::size_t(b)].counts);
    for (SelectSolution& s : outcomes[std::size_t(b)].solutions)
      if (int(result.solutions.size()) < O.solutions) result.solutions.push_back(std::move(s));
  }
  S.seconds_total = std::chrono::duration<double>(Clock::now() - t0).count();
  S.cpu_seconds_total = double(std::clock() - c0) / CLOCKS_PER_SEC;
  if (!result.solutions.empty()) {
    S.seconds_to_first = result.solutions.front().seconds;
    S.cpu_seconds_to_first = result.solutions.front().cpu_seconds;
  }
  return result;
}

}  // namespace graspgen
