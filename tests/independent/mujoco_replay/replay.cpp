#include "replay.hpp"

#include <cstdio>
#include <cstdlib>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include <mujoco/mujoco.h>

#include "object_shell.hpp"

namespace replay {
namespace {

struct PalmPose {
  Vec3 p = Vec3::Zero();
  Quat q = Quat::Identity();
};

// MuJoCo 3 (DexGraspBench's 3.3.2, README.md "MuJoCo 3"): its integrator implicitfast (2.2 has
// only implicit), and the constraint arena sized in bytes (3.x reads njmax as an arena size: 6000
// would be about 2 GB per mjData). Its native convex collision is its default, as in DexGraspBench
#if mjVERSION_HEADER >= 300
constexpr const char* kIntegrator = "implicitfast";
constexpr const char* kSize = "<size memory=\"512M\" nconmax=\"1000\"/>";
#else
constexpr const char* kIntegrator = "implicit";
constexpr const char* kSize = "<size njmax=\"6000\" nconmax=\"1000\"/>";
#endif

std::string buildXml(const HandMjcf& hand, const ObjectShell& obj, const Protocol& pr) {
  const auto& g = pr.gains;
  const Eigen::Matrix3d& I = obj.inertia;
  std::string x = "<mujoco model=\"mujoco_replay\">\n"
                  "<compiler angle=\"radian\" inertiafromgeom=\"false\" balanceinertia=\"true\" boundmass=\"1e-5\" boundinertia=\"1e-10\"/>\n";
  x += "<option timestep=\"" + num(pr.timestep) + "\" integrator=\"" + kIntegrator + "\" cone=\"elliptic\" impratio=\"10\" noslip_iterations=\"2\">"
       "<flag gravity=\"disable\"" + std::string(pr.multiccd ? " multiccd=\"enable\"" : "") + "/></option>\n" + kSize + "\n";
  x += "<default><joint damping=\"" + num(g.damping) + "\" armature=\"" + num(g.armature) + "\" frictionloss=\"" + num(g.frictionloss) +
       "\"/><geom friction=\"" + num(pr.friction) + " " + num(pr.torsional) + " 0.0001\" condim=\"4\"/>\n"
       "<default class=\"hand\"><geom contype=\"2\" conaffinity=\"1\" solimp=\"0.5 0.99 0.0001\" solref=\"0.005 1\"/></default>\n"
       "<default class=\"object\"><geom contype=\"1\" conaffinity=\"2\"/></default></default>\n";
  x += "<asset>\n" + hand.assets + obj.assets + "</asset>\n<worldbody>\n<body name=\"replay_mocap\" mocap=\"true\"/>\n";
  x += "<body name=\"replay_hand\"><freejoint name=\"replay_hand_free\"/><inertial pos=\"0 0 0\" mass=\"0.1\" diaginertia=\"1e-4 1e-4 1e-4\"/>\n" +
       hand.body + "</body>\n";
  x += "<body name=\"replay_object\"><freejoint name=\"replay_object_free\"/><inertial pos=\"" + num(obj.com.x()) + " " +
       num(obj.com.y()) + " " + num(obj.com.z()) + "\" mass=\"" + num(pr.mass) + "\" fullinertia=\"" + num(I(0, 0)) + " " +
       num(I(1, 1)) + " " + num(I(2, 2)) + " " + num(I(0, 1)) + " " + num(I(0, 2)) + " " + num(I(1, 2)) + "\"/>\n" + obj.geoms +
       "</body>\n</worldbody>\n";
  x += "<equality><weld body1=\"replay_mocap\" body2=\"replay_hand\" solimp=\"0.9 0.95 0.001 0.5 2\"/>\n" + hand.equality + "</equality>\n";
  return x + "<actuator>\n" + hand.actuators + "</actuator>\n</mujoco>\n";
}

mjModel* compile(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "mujoco_replay.xml";
#if mjVERSION_HEADER >= 300
  if (mj_addBufferVFS(vfs.get(), name, xml.data(), static_cast<int>(xml.size())) != 0) throw std::runtime_error("MuJoCo VFS full");
#else
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) throw std::runtime_error("MuJoCo VFS full");
  const int i = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
#endif
  char err[1000] = {0};
  mjModel* m = mj_loadXML(name, vfs.get(), err, sizeof err);
  mj_deleteVFS(vfs.get());
  if (!m) throw InputError(std::string("MuJoCo refuses the model built from the hand and object files: ") + err);
  return m;
}

// a MuJoCo quaternion (w x y z at w), read and written
Quat quatAt(const mjtNum* w) { return Quat(w[0], w[1], w[2], w[3]); }
void putQuat(mjtNum* w, const Quat& q) { w[0] = q.w(), w[1] = q.x(), w[2] = q.y(), w[3] = q.z(); }

double rotationDeg(const Quat& q) {
  return 2.0 * std::acos(std::min(1.0, std::abs(q.w()))) * 180.0 / M_PI;
}

}  // namespace

struct Replayer::Impl {
  mjModel* m = nullptr;
  Protocol pr;
  HandYaml hand;
  std::vector<HandJoint> joints;       // every movable hand joint
  std::vector<int> actuated;           // index into joints, actuator order
  std::vector<int> qadr, dadr;         // per joint: qpos and dof address
  std::vector<std::pair<int, double>> source;  // per joint: actuated index and multiplier (mimic resolved)
  std::vector<double> offset;          // per joint: q = multiplier x q_source + offset
  int hand_q = 0, obj_q = 0, obj_body = 0, hand_body = 0, mocap = 0;
  int obj_geom_lo = 0, obj_geom_hi = 0;
  const bool debug = std::getenv("REPLAY_DEBUG") != nullptr;  // README.md: read once per replayer

  ~Impl() { if (m) mj_deleteModel(m); }

  int bodyOfLink(const std::string& link) const { return mj_name2id(m, mjOBJ_BODY, link.c_str()); }

  // actuated values from a joint map (missing actuated joints: an error naming the grasp)
  Eigen::VectorXd actuatedValues(const JointValues& values, const std::string& where) const {
    Eigen::VectorXd q(actuated.size());
    for (std::size_t a = 0; a < actuated.size(); ++a) {
      const std::string& name = joints[actuated[a]].name;
      const auto it = std::find_if(values.begin(), values.end(), [&](const auto& kv) { return kv.first == name; });
      if (it == values.end()) throw InputError(where + ": no value for the joint " + name);
      q[a] = it->second;
    }
    return q;
  }

  void setState(mjData* d, const PalmPose& palm, const Eigen::VectorXd& q) const {
    d->qpos[hand_q + 0] = palm.p.x(), d->qpos[hand_q + 1] = palm.p.y(), d->qpos[hand_q + 2] = palm.p.z();
    putQuat(d->qpos + hand_q + 3, palm.q);
    setMocap(d, palm);
    for (std::size_t j = 0; j < joints.size(); ++j) d->qpos[qadr[j]] = source[j].second * q[source[j].first] + offset[j];
    for (std::size_t a = 0; a < actuated.size(); ++a) d->ctrl[a] = q[a];
  }
  void setMocap(mjData* d, const PalmPose& palm) const {
    d->mocap_pos[3 * mocap + 0] = palm.p.x(), d->mocap_pos[3 * mocap + 1] = palm.p.y(), d->mocap_pos[3 * mocap + 2] = palm.p.z();
    putQuat(d->mocap_quat + 4 * mocap, palm.q);
  }

  // object displacement from the start: COM translation (m), and with moved its rotation (deg)
  double shifted(const mjData* d, const Vec3& com0) const { return (Eigen::Map<const Vec3>(d->xipos + 3 * obj_body) - com0).norm(); }
  std::pair<double, double> moved(const mjData* d, const Vec3& com0) const {
    return {shifted(d, com0), rotationDeg(quatAt(d->xquat + 4 * obj_body))};
  }

  // REPLAY_DEBUG under a load: the object's rotation axis (world) and the palm's offset from the
  // mocap, then debugState (the object's displacement, the joints, the contacts)
  void debugLoad(const mjData* d, const Vec3& com0, int dir, int check) const {
    const Vec3 axis = Eigen::AngleAxisd(quatAt(d->xquat + 4 * obj_body)).axis();
    const double off = (Eigen::Map<const Vec3>(d->xpos + 3 * hand_body) - Eigen::Map<const Vec3>(d->mocap_pos + 3 * mocap)).norm();
    const double off_deg = rotationDeg(quatAt(d->mocap_quat + 4 * mocap).conjugate() * quatAt(d->xquat + 4 * hand_body));
    std::fprintf(stderr, "  load %s check %d: object turned about (%.2f %.2f %.2f); palm off the mocap %.2f mm %.2f deg\n",
                 kLoadDirections[dir], check, axis.x(), axis.y(), axis.z(), 1000 * off, off_deg);
    debugState(d, com0, "   ");
  }

  bool objectGeom(int g) const { return g >= obj_geom_lo && g < obj_geom_hi; }

  // REPLAY_DEBUG: the joints against their targets and the hand bodies touching the object
  void debugState(const mjData* d, const Vec3& com0, const char* when) const {
    const auto [mm, deg] = moved(d, com0);
    std::fprintf(stderr, "%s: object moved %.2f mm %.2f deg; joint - target:", when, 1000 * mm, deg);
    for (std::size_t a = 0; a < actuated.size(); ++a) std::fprintf(stderr, " %s %+.3f", joints[actuated[a]].name.c_str(), d->qpos[qadr[actuated[a]]] - d->ctrl[a]);
    std::fprintf(stderr, "\n  touching:");
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& k = d->contact[c];
      const bool o1 = objectGeom(k.geom1);
      if (o1 == objectGeom(k.geom2)) continue;
      const int hg = o1 ? k.geom2 : k.geom1;
      const char* name = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[hg]);
      mjtNum f[6];
      mj_contactForce(m, d, c, f);  // in the contact frame: normal, the two tangents, torsion
      const Vec3 friction = f[1] * Eigen::Map<const Vec3>(k.frame + 3) + f[2] * Eigen::Map<const Vec3>(k.frame + 6);
      std::fprintf(stderr, " %s(%.1f mm, N %.2f, friction %.2f (%.2f %.2f %.2f), torsion %.4f, at %.1f %.1f %.1f mm, n %.2f %.2f %.2f)",
                   name ? name : "?", 1000 * k.dist, f[0], friction.norm(), friction.x(), friction.y(), friction.z(), f[3],
                   1000 * k.pos[0], 1000 * k.pos[1], 1000 * k.pos[2], k.frame[0], k.frame[1], k.frame[2]);
    }
    std::fprintf(stderr, "\n");
  }

  // one stage: the palm and the joint targets go linearly from a to b, set stage_outer times
  double stage(mjData* d, const PalmPose& pa, const PalmPose& pb, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb,
               const Vec3& com0) const {
    double worst = 0.0;
    for (int k = 1; k <= pr.stage_outer; ++k) {
      const double t = static_cast<double>(k) / pr.stage_outer;
      setMocap(d, {pa.p + t * (pb.p - pa.p), pa.q.slerp(t, pb.q)});
      const Eigen::VectorXd q = qa + t * (qb - qa);
      for (std::size_t a = 0; a < actuated.size(); ++a) d->ctrl[a] = q[a];
      for (int s = 0; s < pr.stage_inner; ++s) {
        mj_step(m, d);
        worst = std::max(worst, shifted(d, com0));  // every step: the translation only
      }
      if (debug) debugState(d, com0, ("  t " + std::to_string(t)).c_str());
    }
    return worst;
  }

  bool startPenetrates(const mjData* d) const {
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& k = d->contact[c];
      if (objectGeom(k.geom1) != objectGeom(k.geom2) && k.dist < -pr.max_start_penetration) return true;
    }
    return false;
  }

  // Jacobian (3 rows per contact) of the contact points' hand links w.r.t. the actuated joints
  Eigen::MatrixXd contactJacobian(mjData* d, const ListGrasp& g, std::vector<Vec3>& normals) const;
  Eigen::VectorXd madeSqueeze(mjData* d, const ListGrasp& g, const Eigen::VectorXd& q) const;
  Eigen::VectorXd madePregrasp(mjData* d, const ListGrasp& g, const Eigen::VectorXd& q) const;
  void loads(mjData* d, const Vec3& com0, GraspResult& r) const;
  Eigen::VectorXd clampToLimits(Eigen::VectorXd q) const {
    for (std::size_t a = 0; a < actuated.size(); ++a) {
      const HandJoint& j = joints[actuated[a]];
      if (j.limited) q[a] = std::clamp(q[a], j.lower, j.upper);
    }
    return q;
  }
};

Eigen::MatrixXd Replayer::Impl::contactJacobian(mjData* d, const ListGrasp& g, std::vector<Vec3>& normals) const {
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> rows;
  std::vector<mjtNum> jacp(3 * m->nv);
  for (const ListContact& c : g.contacts) {
    std::string link = c.link;
    if (link.empty())
      for (const auto& [finger, tip] : hand.finger_tips)
        if (finger == c.finger) link = tip;
    const int body = bodyOfLink(link);
    if (body < 0) continue;  // a link not in the model (above the palm): it cannot press
    mjtNum point[3] = {c.p.x(), c.p.y(), c.p.z()};
    mj_jac(m, d, jacp.data(), nullptr, point, body);
    Eigen::Matrix<double, 3, Eigen::Dynamic> J = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, actuated.size());
    for (std::size_t j = 0; j < joints.size(); ++j)
      for (int r = 0; r < 3; ++r) J(r, source[j].first) += source[j].second * jacp[r * m->nv + dadr[j]];
    rows.push_back(J);
    normals.push_back(c.n);
  }
  Eigen::MatrixXd J(3 * rows.size(), actuated.size());
  for (std::size_t i = 0; i < rows.size(); ++i) J.block(3 * i, 0, 3, actuated.size()) = rows[i];
  return J;
}

// each contact pushed squeeze_push along its inward normal: one damped least-squares step
Eigen::VectorXd Replayer::Impl::madeSqueeze(mjData* d, const ListGrasp& g, const Eigen::VectorXd& q) const {
  std::vector<Vec3> normals;
  const Eigen::MatrixXd J = contactJacobian(d, g, normals);
  if (J.rows() == 0) return q;
  Eigen::VectorXd dx(J.rows());
  for (std::size_t i = 0; i < normals.size(); ++i) dx.segment<3>(3 * i) = -pr.squeeze_push * normals[i];
  const double lambda = 0.005;  // m/rad: a contact that no joint moves asks for no motion
  const Eigen::MatrixXd A = J * J.transpose() + lambda * lambda * Eigen::MatrixXd::Identity(J.rows(), J.rows());
  return clampToLimits(q + J.transpose() * A.ldlt().solve(dx));
}

// flexion joints (those that move a contact mostly along its normal) opened open_fraction of the
// way to the limit that takes the contact out of the surface; the others kept
Eigen::VectorXd Replayer::Impl::madePregrasp(mjData* d, const ListGrasp& g, const Eigen::VectorXd& q) const {
  std::vector<Vec3> normals;
  const Eigen::MatrixXd J = contactJacobian(d, g, normals);
  Eigen::VectorXd out = q;
  for (std::size_t a = 0; a < actuated.size(); ++a) {
    double best = 0.0, along = 0.0;
    for (std::size_t i = 0; i < normals.size(); ++i) {
      const Vec3 col = J.block(3 * i, a, 3, 1);
      if (col.norm() > best) best = col.norm(), along = normals[i].dot(col);
    }
    if (best < 1e-9 || std::abs(along) < 0.5 * best) continue;
    const HandJoint& j = joints[actuated[a]];
    const double open_limit = j.limited ? (along > 0 ? j.upper : j.lower) : q[a] + (along > 0 ? 1.0 : -1.0);
    out[a] = q[a] + pr.open_fraction * (open_limit - q[a]);
  }
  return out;
}

void Replayer::Impl::loads(mjData* d, const Vec3& com0, GraspResult& r) const {
  mjData* w = mj_makeData(m);
  const double f = pr.force_per_mass * pr.mass;
  for (int dir = 0; dir < 6 && r.failed_direction < 0; ++dir) {
    mj_copyData(w, m, d);
    std::fill(w->xfrc_applied, w->xfrc_applied + 6 * m->nbody, 0.0);
    w->xfrc_applied[6 * obj_body + dir / 2] = (dir % 2 == 0 ? -f : f);
    double t = 0.0, deg = 0.0;
    for (int k = 0; k < pr.load_outer; ++k) {
      for (int s = 0; s < pr.load_inner; ++s) mj_step(m, w);
      std::tie(t, deg) = moved(w, com0);
      if (debug) debugLoad(w, com0, dir, k);
      if (t >= pr.max_translation || deg >= pr.max_rotation_deg) break;  // DexGraspBench's early stop
    }
    r.drift_mm = std::max(r.drift_mm, 1000.0 * t);
    r.drift_deg = std::max(r.drift_deg, deg);
    int warnings = 0;  // the copy carries the closing's warnings too
    for (int i = 0; i < mjNWARNING; ++i) warnings += w->warning[i].number;
    r.warnings = std::max(r.warnings, warnings);
    if (t >= pr.max_translation || deg >= pr.max_rotation_deg) r.failed_direction = dir;
  }
  mj_deleteData(w);
  r.held = r.failed_direction < 0;
}

Replayer::Replayer(const GraspListFile& list, const HandYaml& hand, const std::string& urdf, const std::string& object_mesh,
                   const Protocol& protocol)
    : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  I.pr = protocol;
  I.hand = hand;
  const HandMjcf h = handMjcf(urdf, hand.palm_link, hand.package_paths, protocol.gains);
  const ObjectShell obj = objectShell(loadMesh(object_mesh, Vec3::Constant(list.object_scale)), protocol.shell_depth, protocol.mass);
  pieces_ = obj.pieces;
  xml_ = buildXml(h, obj, protocol);
  I.m = compile(xml_);
  I.joints = h.joints;
  std::map<std::string, int> index;
  for (std::size_t j = 0; j < I.joints.size(); ++j) index[I.joints[j].name] = static_cast<int>(j);
  for (std::size_t j = 0; j < I.joints.size(); ++j)
    if (I.joints[j].mimic_of.empty()) I.actuated.push_back(static_cast<int>(j));
  I.source.resize(I.joints.size());
  I.offset.assign(I.joints.size(), 0.0);
  for (std::size_t j = 0; j < I.joints.size(); ++j) {
    double mult = 1.0, off = 0.0;
    int cur = static_cast<int>(j);
    for (int hops = 0; !I.joints[cur].mimic_of.empty(); ++hops) {
      const auto it = index.find(I.joints[cur].mimic_of);
      if (it == index.end() || hops > 20)
        throw InputError(urdf + ": joint " + I.joints[cur].name + " mimics \"" + I.joints[cur].mimic_of + "\", no movable joint below the palm");
      off += mult * I.joints[cur].offset;
      mult *= I.joints[cur].multiplier;
      cur = it->second;
    }
    const int a = static_cast<int>(std::find(I.actuated.begin(), I.actuated.end(), cur) - I.actuated.begin());
    I.source[j] = {a, mult};
    I.offset[j] = off;
    const int jid = mj_name2id(I.m, mjOBJ_JOINT, I.joints[j].name.c_str());
    I.qadr.push_back(I.m->jnt_qposadr[jid]);
    I.dadr.push_back(I.m->jnt_dofadr[jid]);
  }
  I.hand_q = I.m->jnt_qposadr[mj_name2id(I.m, mjOBJ_JOINT, "replay_hand_free")];
  I.obj_q = I.m->jnt_qposadr[mj_name2id(I.m, mjOBJ_JOINT, "replay_object_free")];
  I.obj_body = mj_name2id(I.m, mjOBJ_BODY, "replay_object");
  I.hand_body = mj_name2id(I.m, mjOBJ_BODY, "replay_hand");
  I.mocap = I.m->body_mocapid[mj_name2id(I.m, mjOBJ_BODY, "replay_mocap")];
  I.obj_geom_lo = I.m->body_geomadr[I.obj_body];
  I.obj_geom_hi = I.obj_geom_lo + I.m->body_geomnum[I.obj_body];
}

Replayer::~Replayer() = default;

int Replayer::probe(const Vec3& centre, double radius) const {
  const std::string sphere = "<geom name=\"replay_probe\" type=\"sphere\" class=\"hand\" pos=\"" + num(centre.x()) + " " +
                             num(centre.y()) + " " + num(centre.z()) + "\" size=\"" + num(radius) + "\"/>\n";
  std::string xml = xml_;
  xml.insert(xml.find("<body name=\"replay_mocap\""), sphere);
  mjModel* m = compile(xml);
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  const int probe_geom = mj_name2id(m, mjOBJ_GEOM, "replay_probe");
  const int obj = mj_name2id(m, mjOBJ_BODY, "replay_object");
  int touched = 0;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& k = d->contact[c];
    const int other = k.geom1 == probe_geom ? k.geom2 : k.geom2 == probe_geom ? k.geom1 : -1;
    if (other >= 0 && m->geom_bodyid[other] == obj) ++touched;
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return touched;
}

GraspResult Replayer::run(const ListGrasp& g, Start start) const {
  const Impl& I = *impl_;
  GraspResult r;
  r.rank = g.rank;
  const std::string where = "grasp " + std::to_string(g.rank);
  const PalmPose grasp_pose{g.palm_position, g.palm_rotation};
  const Eigen::VectorXd q_grasp = I.actuatedValues(g.joints, where + " joints");
  mjData* d = mj_makeData(I.m);
  // the Jacobians at the grasp, for a made squeeze or pre-grasp
  I.setState(d, grasp_pose, q_grasp);
  mj_forward(I.m, d);
  Eigen::VectorXd q_squeeze;
  if (g.motion.present) {
    q_squeeze = I.actuatedValues(g.motion.squeeze, where + " motion.squeeze");
  } else {
    q_squeeze = I.madeSqueeze(d, g, q_grasp);
    r.made_squeeze = true;
  }
  PalmPose from = grasp_pose, pre = grasp_pose;
  Eigen::VectorXd q_pre = q_grasp;
  if (start == Start::Pregrasp) {
    q_pre = I.actuatedValues(g.motion.pregrasp, where + " motion.pregrasp");
    pre.p = g.palm_position - g.motion.backoff * g.motion.close;
    from.p = pre.p - g.motion.distance * g.motion.approach;
  } else if (start == Start::MadePregrasp) {
    q_pre = I.madePregrasp(d, g, q_grasp);
    Vec3 mean = Vec3::Zero();
    for (const auto& c : g.contacts) mean += c.p / static_cast<double>(g.contacts.size());
    Vec3 away = g.contacts.empty() ? Vec3(g.palm_position) : Vec3(g.palm_position - mean);
    if (away.norm() < 1e-9) away = Vec3::UnitZ();
    pre.p = g.palm_position + I.pr.made_backoff * away.normalized();
    from = pre;
  }
  mj_resetData(I.m, d);
  I.setState(d, from, q_pre);
  mj_forward(I.m, d);
  const Vec3 com0(d->xipos[3 * I.obj_body], d->xipos[3 * I.obj_body + 1], d->xipos[3 * I.obj_body + 2]);
  if (I.startPenetrates(d)) {
    r.start_penetration = true;
    mj_deleteData(d);
    return r;
  }
  if (start == Start::Pregrasp) r.moved_in_mm = 1000.0 * I.stage(d, from, pre, q_pre, q_pre, com0);
  r.moved_in_mm = std::max(r.moved_in_mm, 1000.0 * I.stage(d, pre, grasp_pose, q_pre, q_grasp, com0));
  if (I.debug) I.debugState(d, com0, "closed");
  I.stage(d, grasp_pose, grasp_pose, q_grasp, q_squeeze, com0);
  if (I.debug) I.debugState(d, com0, "squeezed");
  r.squeezed_mm = 1000.0 * I.shifted(d, com0);
  for (int i = 0; i < mjNWARNING; ++i) r.warnings += d->warning[i].number;
  I.loads(d, com0, r);
  mj_deleteData(d);
  return r;
}

}  // namespace replay
