#include "graspgen/grasp/grasp_diversity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "graspgen/mesh/contact_point_tree.hpp"

namespace graspgen {

double palmDistance(const Grasp& a, const Grasp& b) {
  return (a.X_OP.translation() - b.X_OP.translation()).norm();
}

double palmAngle(const Grasp& a, const Grasp& b) {
  // angle of R_a^T R_b (Eigen goes through a quaternion: accurate near 0 and near pi)
  const Eigen::Matrix3d R = a.X_OP.linear().transpose() * b.X_OP.linear();
  const Eigen::AngleAxisd aa(R);
  return std::abs(aa.angle());
}

bool samePalmPose(const Grasp& a, const Grasp& b, double d, double angle) {
  return palmDistance(a, b) <= d && palmAngle(a, b) <= angle;
}

std::vector<size_t> palmPoseCover(const std::vector<Grasp>& grasps, double d, double angle) {
  std::vector<size_t> kept;
  for (size_t i = 0; i < grasps.size(); ++i) {
    const bool dup = std::any_of(kept.begin(), kept.end(),
                                 [&](size_t k) { return samePalmPose(grasps[k], grasps[i], d, angle); });
    if (!dup) kept.push_back(i);
  }
  return kept;
}

size_t distinctGrasps(const std::vector<Grasp>& grasps, double d, double angle) {
  return palmPoseCover(grasps, d, angle).size();
}

double palmPoseDistance(const Grasp& a, const Grasp& b, double length) {
  const double p = palmDistance(a, b), r = length * palmAngle(a, b);
  return std::sqrt(p * p + r * r);
}

double palmReach(const std::vector<Grasp>& grasps) {
  std::vector<double> reach;
  for (const Grasp& g : grasps) {
    Vec3 c = Vec3::Zero();
    int n = 0;
    for (const FingerContact& f : g.fingers)
      if (f.in_contact) { c += f.p_O; ++n; }
    if (n > 0) reach.push_back((c / n - g.X_OP.translation()).norm());
  }
  if (reach.empty()) return 0.1;
  std::nth_element(reach.begin(), reach.begin() + long(reach.size() / 2), reach.end());
  return reach[reach.size() / 2];
}

std::vector<size_t> thinIndices(const std::vector<Grasp>& grasps, size_t n, double length) {
  std::vector<size_t> chosen;
  if (n >= grasps.size()) {
    for (size_t i = 0; i < grasps.size(); ++i) chosen.push_back(i);
    return chosen;
  }
  if (n == 0) return chosen;
  // nearest[i]: distance of grasp i to the chosen set (-1 once chosen)
  std::vector<double> nearest(grasps.size(), std::numeric_limits<double>::infinity());
  size_t next = 0;  // the best-ranked grasp first
  while (chosen.size() < n) {
    chosen.push_back(next);
    nearest[next] = -1;
    size_t far = grasps.size();
    for (size_t i = 0; i < grasps.size(); ++i) {
      if (nearest[i] < 0) continue;
      nearest[i] = std::min(nearest[i], palmPoseDistance(grasps[next], grasps[i], length));
      if (far == grasps.size() || nearest[i] > nearest[far]) far = i;  // strict: ties keep the earlier
    }
    next = far;
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

void thinGrasps(std::vector<Grasp>& grasps, size_t n, double length) {
  const std::vector<size_t> keep = thinIndices(grasps, n, length);
  std::vector<Grasp> out;
  out.reserve(keep.size());
  for (size_t i : keep) out.push_back(std::move(grasps[i]));
  grasps.swap(out);
  for (size_t i = 0; i < grasps.size(); ++i) grasps[i].rank = static_cast<int>(i + 1);
}


ContactCoverage contactCoverage(const std::vector<Grasp>& grasps, const std::vector<Vec3>& surface_points, double radius) {
  ContactCoverage c;
  if (!(radius > 0)) return c;
  // regions: a greedy cover in rank order, brute force against the few regions kept so far
  std::vector<Vec3> contacts, regions;
  for (const Grasp& g : grasps)
    for (const auto* list : {&g.fingers, &g.link_contacts})
      for (const FingerContact& f : *list) {
        if (!f.in_contact) continue;
        contacts.push_back(f.p_O);
        if (std::none_of(regions.begin(), regions.end(), [&](const Vec3& q) { return (q - f.p_O).squaredNorm() <= radius * radius; }))
          regions.push_back(f.p_O);
      }
  c.contacts = contacts.size();
  c.regions = regions.size();
  if (surface_points.empty() || contacts.empty()) return c;
  const ContactPointTree tree(std::move(contacts));  // the surface samples near some contact
  size_t near = 0;
  for (const Vec3& p : surface_points) near += tree.anyInSphere(p, radius) ? 1 : 0;
  c.surface_share = double(near) / double(surface_points.size());
  return c;
}

}  // namespace graspgen
