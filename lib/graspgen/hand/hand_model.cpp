#include "graspgen/hand/hand_model.hpp"

#include <algorithm>

namespace graspgen {

std::vector<std::string> HandModel::movableJointNames() const {
  std::vector<std::string> names;
  for (const HandJoint& j : joints)
    if (j.movable()) names.push_back(j.name);
  return names;
}

VecX HandModel::movableJointValues(const VecX& q) const {
  std::vector<double> v;
  for (const HandJoint& j : joints)
    if (j.movable()) v.push_back(jointValue(j, q));
  return Eigen::Map<const VecX>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<std::pair<std::string, double>> HandModel::namedJointValues(const VecX& q) const {
  std::vector<std::pair<std::string, double>> out;
  for (const HandJoint& j : joints)
    if (j.movable()) out.emplace_back(j.name, jointValue(j, q));
  return out;
}

bool HandModel::adjacent(int link_a, int link_b) const {
  auto parentOf = [&](int l) {
    const int j = links[static_cast<size_t>(l)].parent_joint;
    return j < 0 ? -1 : joints[static_cast<size_t>(j)].parent_link;
  };
  return parentOf(link_a) == link_b || parentOf(link_b) == link_a;
}

bool HandModel::collisionAllowed(int link_a, int link_b) const {
  if (link_a == link_b || adjacent(link_a, link_b)) return true;
  return std::binary_search(allowed_pairs.begin(), allowed_pairs.end(), std::pair<int, int>(std::minmax(link_a, link_b)));
}

int HandModel::linkIndex(const std::string& n) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  return -1;
}

int HandModel::jointIndex(const std::string& n) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == n) return static_cast<int>(i);
  return -1;
}

VecX namedJointValues(const HandModel& hand, VecX q, const std::vector<std::pair<std::string, double>>& values) {
  for (const auto& [name, value] : values)
    for (int i = 0; i < hand.nq(); ++i)
      if (hand.q_names[size_t(i)] == name) q[i] = value;
  return q;
}

}  // namespace graspgen
