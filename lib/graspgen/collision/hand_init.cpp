#include "graspgen/collision/hand_init.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <Eigen/Eigenvalues>

#include <fcl/geometry/shape/sphere.h>

#include "graspgen/collision/hand_collision.hpp"
#include "graspgen/collision/self_collision.hpp"
#include "graspgen/core/atomic_file.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/core/rng.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/hand/urdf_reader.hpp"

namespace fs = std::filesystem;

namespace graspgen {
namespace {

struct FingerGuess {
  std::string name;
  int tip = -1;            // link index in the tree
  Vec3 offset = Vec3::Zero();
  double radius = 0.01;
};

// the links with collision geometry that end a branch moved by a joint: below each, no link has
// geometry (the tree is in topological order, root first)
std::vector<int> tipLinks(const UrdfTree& t) {
  const size_t n = t.links.size();
  std::vector<bool> moved(n, false), geometry_below(n, false);
  for (const HandJoint& j : t.joints) moved[size_t(j.child_link)] = moved[size_t(j.parent_link)] || j.movable();
  std::vector<int> tips;
  for (size_t l = n; l-- > 1;) {
    const int pj = t.links[l].parent_joint;
    const bool has = !t.links[l].shapes.empty();
    if (has && moved[l] && !geometry_below[l]) tips.push_back(int(l));
    if ((has || geometry_below[l]) && pj >= 0) geometry_below[size_t(t.joints[size_t(pj)].parent_link)] = true;
  }
  std::reverse(tips.begin(), tips.end());
  return tips;
}

// the fingertip sphere of a tip link. A sphere shape there is the fingertip (the Allegro's).
// Otherwise along the link's own direction (the geometry's long axis when it is elongated, else
// its centroid from the link origin, or the chain's direction into the link when the geometry is
// centred on it): the sphere holds the last fifth of the geometry's cross-section (centred on
// that slab's box across the direction, radius its farthest point from there) and reaches the
// geometry's end, so that the tip link touches nothing before its sphere does (the planner
// counts a tip-link contact outside the sphere as a collision)
void fitTip(const UrdfTree& t, FingerGuess& f) {
  const HandLink& L = t.links[size_t(f.tip)];
  double best_sphere = 0;
  for (const LinkShape& s : L.shapes)
    if (s.geometry && s.geometry->getNodeType() == fcl::GEOM_SPHERE) {
      const double r = static_cast<const fcl::Sphered*>(s.geometry.get())->radius;
      if (r > best_sphere) { best_sphere = r; f.radius = r; f.offset = s.X_LS.translation(); }
    }
  if (best_sphere > 0) return;
  std::vector<Vec3> v;
  for (const LinkShape& s : L.shapes)
    for (const Vec3& p : s.mesh.vertices) v.push_back(s.X_LS * p);
  Vec3 centroid = Vec3::Zero();
  double extent = 0;
  for (const Vec3& p : v) { centroid += p; extent = std::max(extent, p.norm()); }
  centroid /= double(v.size());
  const HandJoint& J = t.joints[size_t(L.parent_joint)];
  Vec3 d = J.X_parent_joint.linear().transpose() * J.X_parent_joint.translation();  // chain direction, link frame
  if (centroid.norm() > 0.2 * extent || !(d.norm() > 1e-9)) d = centroid;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : v) cov += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  if (eig.eigenvalues()[2] > 2 * eig.eigenvalues()[1]) {  // elongated: along its long axis, away from the link origin
    const Vec3 a = eig.eigenvectors().col(2);
    d = a.dot(centroid) < 0 || (a.dot(centroid) == 0 && a.dot(d) < 0) ? Vec3(-a) : a;
  }
  d = d.norm() > 1e-12 ? d.normalized() : Vec3::UnitZ();
  double far = -1e300, near = 1e300;
  for (const Vec3& p : v) { far = std::max(far, p.dot(d)); near = std::min(near, p.dot(d)); }
  const Vec3 u = d.unitOrthogonal(), w = d.cross(u);
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const Vec3& p : v)
    if (p.dot(d) >= far - 0.2 * (far - near)) {
      const Eigen::Vector2d q(p.dot(u), p.dot(w));
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  const Eigen::Vector2d c = 0.5 * (lo + hi);
  double radius = 0;
  for (const Vec3& p : v)
    if (p.dot(d) >= far - 0.2 * (far - near)) radius = std::max(radius, (Eigen::Vector2d(p.dot(u), p.dot(w)) - c).norm());
  f.radius = std::clamp(radius, 0.003, 0.03);
  f.offset = c.x() * u + c.y() * w + (far - f.radius) * d;
}

// 4 significant digits (sizes), or 17 (joint values, which must stay within the limits exactly)
std::string num(double x, int digits = 4) {
  std::ostringstream o;
  o.precision(digits);
  o << (std::abs(x) < 5e-7 ? 0.0 : x);
  return o.str();
}

// the yaml of the guesses (rest: map of actuated joints)
std::string yamlText(const HandInitRequest& r, const std::string& urdf_rel, const UrdfTree& t, const std::vector<FingerGuess>& fingers,
                     const std::vector<std::pair<std::string, double>>& rest, const std::vector<std::pair<std::string, std::string>>& allowed,
                     const std::string& srdf_rel) {
  std::ostringstream y;
  y << "# written by graspgen hand-init from " << fs::path(r.urdf_path).filename().string() << ": check it with\n"
    << "#   graspgen hand-info " << fs::path(r.out_path).filename().string() << "\n"
    << "# then edit: the finger order (thumb first), each tip sphere (tip_offset in the tip link's frame, tip_radius),\n"
    << "# the open rest, and the pairs to allow\n"
    << "name: " << t.robot_name << "\nurdf: " << urdf_rel << "\npalm_link: " << r.palm_link << "\nworkspace_margin: 5%\nfingers:\n";
  for (const FingerGuess& f : fingers)  // one line each: reordered or removed as a whole
    y << "  - {name: " << f.name << ", tip_link: " << t.links[size_t(f.tip)].name << ", tip_offset: [" << num(f.offset.x()) << ", "
      << num(f.offset.y()) << ", " << num(f.offset.z()) << "], tip_radius: " << num(f.radius) << "}\n";
  if (!rest.empty()) {
    y << "rest:  # open\n";
    for (const auto& [j, v] : rest) y << "  " << j << ": " << num(v, 17) << "\n";
  }
  if (!srdf_rel.empty()) y << "srdf: " << srdf_rel << "\n";
  if (!allowed.empty()) {
    y << "allowed_collisions:  # these collide in every sampled configuration\n";
    for (const auto& [a, b] : allowed) y << "  - [" << a << ", " << b << "]\n";
  }
  return y.str();
}

// thumb first: the finger least like the others, by the axis of its first joint (the thumb's
// opposition, a Barrett finger 3 without spread) and the direction it points at zero (the
// Allegro's thumb), ties to the base farthest from theirs. fingers: indices into hand.fingers
int thumbOf(const HandModel& H, const std::vector<int>& fingers) {
  HandData data = makeHandData(H);
  forwardKinematics(H, data, VecX::Zero(H.nq()).cwiseMax(H.q_lower).cwiseMin(H.q_upper));
  auto firstJoint = [&](int f) {
    for (int j : H.fingers[size_t(f)].chain)
      if (H.joints[size_t(j)].movable()) return j;
    return H.fingers[size_t(f)].chain.front();
  };
  auto axis = [&](int f) { return Vec3(data.X_PJ[size_t(firstJoint(f))].linear() * H.joints[size_t(firstJoint(f))].axis); };
  auto base = [&](int f) { return Vec3(data.X_PJ[size_t(firstJoint(f))].translation()); };
  auto pointing = [&](int f) { return Vec3((fingertipCentre(H, data, f) - base(f)).normalized()); };
  int thumb = 0;
  double best = -1;
  for (size_t i = 0; i < fingers.size(); ++i) {
    double score = 0;
    for (int g : fingers) {
      const int f = fingers[i];
      score += (1 - std::abs(axis(f).dot(axis(g)))) + (1 - pointing(f).dot(pointing(g))) + 1e-3 * (base(f) - base(g)).norm();
    }
    if (score > best + 1e-9) { best = score; thumb = int(i); }
  }
  return thumb;
}

// The fingers of the hand, without the passive bars of a linkage: a URDF breaks a four-bar's loop,
// so the Robotiq 2F-85's inner knuckles end branches of their own, moved (through mimic joints) by
// the same actuated joints as the pad beyond them but through fewer joints. Of branches moved by
// the same actuated joints, one with fewer movable joints on its chain than another is such a bar.
std::vector<int> fingersWithoutBars(const HandModel& H) {
  auto movable = [&](int f) {
    int n = 0;
    for (int j : H.fingers[size_t(f)].chain) n += H.joints[size_t(j)].movable() ? 1 : 0;
    return n;
  };
  const int nf = int(H.fingers.size());
  std::vector<int> kept;
  for (int f = 0; f < nf; ++f) {
    bool bar = false;
    for (int g = 0; g < nf; ++g)
      bar = bar || (H.fingers[size_t(g)].joints == H.fingers[size_t(f)].joints && movable(g) > movable(f));
    if (!bar) kept.push_back(f);
  }
  return kept;
}

// link pairs colliding at the hand's current pose in cd, besides the hand's allowed pairs
// (linksCollide skips them) and those in `allowed`
int collidingPairs(const HandModel& H, HandCollisionData& cd, const std::vector<std::pair<int, int>>& allowed) {
  int n = 0;
  const int nl = int(H.links.size());
  for (int a = 0; a < nl; ++a)
    for (int b = a + 1; b < nl; ++b)
      if (std::find(allowed.begin(), allowed.end(), std::make_pair(a, b)) == allowed.end() && linksCollide(H, cd, a, b)) ++n;
  return n;
}

// Where the hand grasps: the mean of the fingertip centres over configurations sampled in the
// joint limits (seeded). Fingers curl toward it and a gripper's pads meet near it.
Vec3 graspRegionCentre(const HandModel& H, HandData& data, const std::vector<int>& fingers) {
  Rng rng(1);
  Vec3 c = Vec3::Zero();
  const int samples = 64;
  VecX q(H.nq());
  for (int k = 0; k < samples; ++k) {
    for (int i = 0; i < H.nq(); ++i) q[i] = rng.uniform(H.q_lower[i], H.q_upper[i]);
    forwardKinematics(H, data, q);
    for (int f : fingers) c += fingertipCentre(H, data, f);
  }
  return c / double(samples * int(fingers.size()));
}

// The open rest, finger by finger from the base: an abduction joint at zero (or its nearest limit);
// every other joint at zero, or at the limit that takes the fingertip farthest from the grasp
// region's centre (stretched, pads apart) when that moves it away by at least a quarter of how far
// the tip moves, unless it adds a self-collision. A limit within a quarter of the range of zero is
// a finger bent back past flat (the Shadow's -15 deg J3): zero is taken.
// Not the farthest from the palm origin: a curl can swing a tip away from it (the LEAP's MCP
// flexion) and a gripper's closed pads are farther from its base than its open ones.
// fingers: indices into H.fingers
VecX openRest(const HandModel& H, const std::vector<int>& fingers, const std::vector<std::pair<int, int>>& allowed) {
  HandData data = makeHandData(H);
  HandCollisionData cd = makeHandCollisionData(H);
  const Vec3 centre = graspRegionCentre(H, data, fingers);
  VecX q = VecX::Zero(H.nq()).cwiseMax(H.q_lower).cwiseMin(H.q_upper);
  auto collisions = [&] {
    forwardKinematics(H, data, q);
    poseHand(H, data, Pose::Identity(), cd);
    return collidingPairs(H, cd, allowed);
  };
  for (int f : fingers)
    for (int a : H.fingers[size_t(f)].joints) {
      if (a == H.fingers[size_t(f)].abduction) continue;
      const int before = collisions();
      const Vec3 tip0 = fingertipCentre(H, data, f);
      const double d0 = (tip0 - centre).norm();
      double best_v = q[a], best_gain = 0;
      for (double v : {H.q_lower[a], H.q_upper[a]}) {
        if (std::abs(v - q[a]) < 0.25 * (H.q_upper[a] - H.q_lower[a])) continue;  // a finger bent back a little: zero is flat
        const double keep = q[a];
        q[a] = v;
        const bool collides = collisions() > before;
        const Vec3 tip = fingertipCentre(H, data, f);
        q[a] = keep;
        const double gain = (tip - centre).norm() - d0;
        if (!collides && gain > 0.25 * (tip - tip0).norm() && gain > best_gain) { best_gain = gain; best_v = v; }
      }
      q[a] = best_v;
    }
  return q;
}

}  // namespace

std::string handInitYaml(const HandInitRequest& r) {
  const fs::path out_dir = fs::absolute(r.out_path).parent_path();
  const std::string urdf_rel = fs::relative(fs::absolute(r.urdf_path), out_dir).string();
  const std::string srdf_rel = r.srdf_path.empty() ? "" : fs::relative(fs::absolute(r.srdf_path), out_dir).string();
  const UrdfTree t = readUrdfTree(r.urdf_path, r.palm_link, r.urdf_path, "--palm");
  std::vector<FingerGuess> fingers;
  for (int tip : tipLinks(t)) {
    FingerGuess f;
    f.tip = tip;
    f.name = t.links[size_t(tip)].name;
    fitTip(t, f);
    fingers.push_back(f);
  }
  auto tooFew = [&](size_t n) {
    if (n < 2)
      throw Error(r.urdf_path, "link '" + r.palm_link + "'", "expected at least two branches below the palm that joints move, ending in collision geometry, got " +
                                                                std::to_string(n), "give the hand's root link as --palm");
  };
  tooFew(fingers.size());
  // a draft beside the output (the loader resolves the URDF relative to it), removed at once
  const fs::path draft = out_dir / (".hand-init." + std::to_string(::getpid()) + ".yaml");
  writeFileAtomic(draft.string(), yamlText(r, urdf_rel, t, fingers, {}, {}, srdf_rel));
  std::shared_ptr<const HandModel> H;
  try {
    H = loadHand(draft.string());
  } catch (...) {
    fs::remove(draft);
    throw;
  }
  fs::remove(draft);
  // the pairs to allow: those colliding in every sample (linksCollide skips the SRDF's already)
  std::vector<std::pair<int, int>> always;
  std::vector<std::pair<std::string, std::string>> allowed;
  for (const auto& p : sampleSelfCollisions(*H, r.self_collision_samples, 1))
    if (p.colliding == r.self_collision_samples) {
      allowed.emplace_back(H->links[size_t(p.link_a)].name, H->links[size_t(p.link_b)].name);
      always.emplace_back(p.link_a, p.link_b);
    }
  std::vector<int> kept = fingersWithoutBars(*H);
  tooFew(kept.size());
  const VecX q = openRest(*H, kept, always);
  const int thumb = thumbOf(*H, kept);
  std::rotate(kept.begin(), kept.begin() + thumb, kept.begin() + thumb + 1);
  std::vector<FingerGuess> written;
  for (int f : kept) written.push_back(fingers[size_t(f)]);
  std::vector<std::pair<std::string, double>> rest;
  for (int a = 0; a < H->nq(); ++a) rest.emplace_back(H->q_names[size_t(a)], q[a]);
  return yamlText(r, urdf_rel, t, written, rest, allowed, srdf_rel);
}

}  // namespace graspgen
