#include "graspgen/select/robot_collision.hpp"

namespace graspgen {
namespace {

fcl::CollisionObjectd makeObject(const std::shared_ptr<fcl::CollisionGeometryd>& g, const Pose& X) {
  fcl::CollisionObjectd o(g, toFcl(X));
  o.computeAABB();
  return o;
}

std::unique_ptr<fcl::CollisionObjectd> makeLinkObject(const std::shared_ptr<fcl::CollisionGeometryd>& g, const Pose& X) {
  return std::make_unique<fcl::CollisionObjectd>(makeObject(g, X));
}

void place(fcl::CollisionObjectd& o, const Pose& X) {
  o.setTransform(toFcl(X));
  o.computeAABB();
}

bool anyCollides(const LinkObjects& a, const fcl::CollisionObjectd& b) {
  for (const auto& o : a)
    if (objectsCollide(*o, b)) return true;
  return false;
}

bool anyCollides(const LinkObjects& a, const LinkObjects& b) {
  for (const auto& o : b)
    if (anyCollides(a, *o)) return true;
  return false;
}

// shapes vs an obstacle that may be a hollow mesh with an inside test
bool anyHits(const LinkObjects& a, const std::vector<LinkShape>& shapes, const fcl::CollisionObjectd& b,
             const SurfaceQuery* solid, const Pose& X_WS) {
  for (std::size_t s = 0; s < a.size(); ++s)
    if (shapeHits(*a[s], b, solid, X_WS, shapes[s].p_S_witness)) return true;
  return false;
}

CollisionVerdict hit(const std::string& reason, const std::string& obstacle, const std::string& links) {
  return {false, reason, obstacle, links};
}

// fingertip link shapes vs the object: every contact point must lie near the recorded contact
bool tipTouchesOnlyAtContact(const LinkObjects& shapes, const fcl::CollisionObjectd& object, const Vec3& p_W,
                             double allowed) {
  for (const auto& o : shapes) {
    if (!o->getAABB().overlap(object.getAABB())) continue;
    fcl::CollisionRequestd request(100000, true);
    fcl::CollisionResultd result;
    if (fcl::collide(o.get(), &object, request, result) == 0) continue;
    for (std::size_t k = 0; k < result.numContacts(); ++k)
      if ((result.getContact(k).pos - p_W).norm() > allowed) return false;
  }
  return true;
}

// lowers c to the distance of a and b when they are nearer than c
void nearer(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b, const std::string& between, Clearance& c) {
  if (a.getAABB().distance(b.getAABB()) >= c.distance) return;
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  const double d = std::max(0.0, fcl::distance(&a, &b, request, result));
  if (d < c.distance) {
    c.distance = d;
    c.between = between;
  }
}

void nearer(const LinkObjects& a, const fcl::CollisionObjectd& b, const std::string& between, Clearance& c) {
  for (const auto& o : a) nearer(*o, b, between, c);
}

void nearer(const LinkObjects& a, const LinkObjects& b, const std::string& between, Clearance& c) {
  for (const auto& o : b) nearer(a, *o, between, c);
}

}  // namespace

Clearance robotClearance(const RobotCollisionModel& model, RobotCollisionData& data) {
  const ArmModel& A = *model.robot->arm;
  const HandModel& H = *model.robot->hand;
  Clearance c;
  // the base first: the floor-level and under-table gaps are usually the smallest
  for (std::size_t k = 0; k < data.scene.size(); ++k) nearer(*data.base, data.scene[k], "mobile_base|" + model.scene->obstacles[k].name, c);
  nearer(*data.base, *data.object, "mobile_base|object", c);
  for (std::size_t k = 0; k < data.scene.size(); ++k) {
    const std::string& o = model.scene->obstacles[k].name;
    for (std::size_t l = 0; l < A.links.size(); ++l) nearer(data.arm[l], data.scene[k], A.links[l].name + "|" + o, c);
    for (std::size_t l = 0; l < H.links.size(); ++l) nearer(data.hand.objects[l], data.scene[k], H.links[l].name + "|" + o, c);
  }
  for (std::size_t l = 0; l < A.links.size(); ++l) {
    nearer(data.arm[l], *data.object, A.links[l].name + "|object", c);
    if (model.arm_vs_base[l]) nearer(data.arm[l], *data.base, A.links[l].name + "|mobile_base", c);
  }
  for (std::size_t l = 0; l < H.links.size(); ++l) nearer(data.hand.objects[l], *data.base, H.links[l].name + "|mobile_base", c);
  for (const auto& [i, j] : model.arm_self_pairs) nearer(data.arm[i], data.arm[j], A.links[i].name + "|" + A.links[j].name, c);
  for (const auto& [i, h] : model.arm_hand_pairs) nearer(data.arm[i], data.hand.objects[h], A.links[i].name + "|" + H.links[h].name, c);
  return c;
}

bool shapeHits(const fcl::CollisionObjectd& shape, const fcl::CollisionObjectd& obs, const SurfaceQuery* solid,
               const Pose& X_WS, const Vec3& p_S_witness) {
  if (!shape.getAABB().overlap(obs.getAABB())) return false;
  if (objectsCollide(shape, obs)) return true;
  return solid && solid->inside(X_WS.inverse() * Vec3(shape.getTransform() * p_S_witness));
}

RobotCollisionModel makeRobotCollisionModel(std::shared_ptr<const RobotModel> robot, const Scene& scene,
                                            ShapeGeometry object, const Pose& X_WO) {
  RobotCollisionModel m;
  m.robot = robot;
  m.scene = &scene;
  m.object = std::move(object);
  m.object_solid = std::make_shared<const SurfaceQuery>(m.object.mesh);
  m.X_WO = X_WO;
  const ArmModel& A = *robot->arm;
  const HandModel& H = *robot->hand;
  const int flange_body = A.links.back().body;
  for (int i = 0; i < int(A.links.size()); ++i) {
    for (int j = i + 1; j < int(A.links.size()); ++j) {
      if (A.links[i].shapes.empty() || A.links[j].shapes.empty()) continue;
      if (std::abs(A.links[i].body - A.links[j].body) < 2) continue;  // rigidly joined or adjacent
      if (robot->allowedPair(A.links[i].name, A.links[j].name)) continue;
      m.arm_self_pairs.emplace_back(i, j);
    }
    m.arm_vs_base.push_back(A.links[i].body > 0 && !A.links[i].shapes.empty() &&
                            !robot->allowedPair(A.links[i].name, "mobile_base"));
    for (int h = 0; h < int(H.links.size()); ++h) {
      // the flange body carries the hand: never counted; every other arm link is
      if (A.links[i].body == flange_body || A.links[i].shapes.empty() || H.links[h].shapes.empty()) continue;
      if (robot->allowedPair(A.links[i].name, H.links[h].name)) continue;
      m.arm_hand_pairs.emplace_back(i, h);
    }
  }
  return m;
}

RobotCollisionData makeRobotCollisionData(const RobotCollisionModel& model) {
  RobotCollisionData d;
  const ArmModel& A = *model.robot->arm;
  const HandModel& H = *model.robot->hand;
  for (const ArmLink& l : A.links) {
    d.arm.emplace_back();
    for (const ArmShape& s : l.shapes) d.arm.back().push_back(makeLinkObject(s.geometry, s.X_LS));
  }
  d.hand = makeHandCollisionData(H);
  for (const Obstacle& o : model.scene->obstacles) d.scene.push_back(makeObject(o.shape.geometry, o.X_WS));
  d.object = std::make_unique<fcl::CollisionObjectd>(makeObject(model.object.geometry, model.X_WO));
  d.base = std::make_unique<fcl::CollisionObjectd>(makeObject(model.robot->footprint.geometry, model.robot->X_MB));
  d.hand_data = makeHandData(H);
  return d;
}

CollisionVerdict checkHandVsScene(const RobotCollisionModel& model, RobotCollisionData& data, const Pose& X_WP,
                                  const VecX& q, std::vector<std::vector<Pose>>& X_WS, bool with_object) {
  const HandModel& H = *model.robot->hand;
  forwardKinematics(H, data.hand_data, q);
  X_WS.resize(H.links.size());
  for (std::size_t l = 0; l < H.links.size(); ++l) {
    X_WS[l].resize(H.links[l].shapes.size());
    for (std::size_t s = 0; s < H.links[l].shapes.size(); ++s)
      X_WS[l][s] = X_WP * data.hand_data.X_PL[l] * H.links[l].shapes[s].X_LS;
  }
  placeHand(data, X_WS);
  for (std::size_t k = 0; k < data.scene.size(); ++k)
    for (std::size_t l = 0; l < H.links.size(); ++l)
      if (anyHits(data.hand.objects[l], H.links[l].shapes, data.scene[k], model.scene->obstacles[k].solid.get(), model.scene->obstacles[k].X_WS))
        return hit("hand_vs_scene", model.scene->obstacles[k].name, H.links[l].name);
  if (with_object)
    for (std::size_t l = 0; l < H.links.size(); ++l)
      if (anyHits(data.hand.objects[l], H.links[l].shapes, *data.object, model.object_solid.get(), model.X_WO))
        return hit("hand_vs_object", "object", H.links[l].name);
  return {};
}

CollisionVerdict checkHandStatic(const RobotCollisionModel& model, RobotCollisionData& data,
                                 const Pose& X_WP, const VecX& q, const Grasp& grasp,
                                 std::vector<std::vector<Pose>>& X_WS) {
  const HandModel& H = *model.robot->hand;
  const CollisionVerdict scene = checkHandVsScene(model, data, X_WP, q, X_WS);
  if (!scene.free) return scene;
  // fingertips touching at their contact points are the grasp itself
  std::vector<int> tip_finger(H.links.size(), -1);
  std::vector<Vec3> tip_contact(H.links.size(), Vec3::Zero());
  for (const FingerContact& c : grasp.fingers) {
    // a filtered contact is not counted for stability, but the fingertip still touches there
    if (!c.in_contact && c.status == ContactStatus::Rest) continue;
    for (std::size_t f = 0; f < H.fingers.size(); ++f)
      if (H.fingers[f].name == c.finger) {
        tip_finger[H.fingers[f].tip_link] = int(f);
        tip_contact[H.fingers[f].tip_link] = model.X_WO * c.p_O;
      }
  }
  for (std::size_t l = 0; l < H.links.size(); ++l) {
    if (tip_finger[l] >= 0) {
      const double allowed = H.fingers[tip_finger[l]].tip_radius + model.tip_allowance;
      if (!tipTouchesOnlyAtContact(data.hand.objects[l], *data.object, tip_contact[l], allowed))
        return hit("hand_vs_object", "object", H.links[l].name);
    } else if (anyHits(data.hand.objects[l], H.links[l].shapes, *data.object, model.object_solid.get(), model.X_WO)) {
      return hit("hand_vs_object", "object", H.links[l].name);
    }
  }
  return {};
}

void placeHand(RobotCollisionData& data, const std::vector<std::vector<Pose>>& X_WS) {
  for (std::size_t l = 0; l < X_WS.size(); ++l)
    for (std::size_t s = 0; s < X_WS[l].size(); ++s) place(*data.hand.objects[l][s], X_WS[l][s]);
}

CollisionVerdict checkBase(const RobotCollisionModel& model, RobotCollisionData& data, const Pose& X_WM) {
  place(*data.base, X_WM * model.robot->X_MB);
  for (std::size_t k = 0; k < data.scene.size(); ++k)
    if (shapeHits(*data.base, data.scene[k], model.scene->obstacles[k].solid.get(), model.scene->obstacles[k].X_WS))
      return hit("base_vs_scene", model.scene->obstacles[k].name, "mobile_base");
  if (shapeHits(*data.base, *data.object, model.object_solid.get(), model.X_WO)) return hit("base_vs_scene", "object", "mobile_base");
  return {};
}

CollisionVerdict checkHandVsBase(const RobotCollisionModel& model, RobotCollisionData& data) {
  const HandModel& H = *model.robot->hand;
  for (std::size_t l = 0; l < H.links.size(); ++l)
    if (anyCollides(data.hand.objects[l], *data.base)) return hit("hand_vs_mobile_base", "mobile_base", H.links[l].name);
  return {};
}

CollisionVerdict checkArm(const RobotCollisionModel& model, RobotCollisionData& data, const std::vector<Pose>& X_WL) {
  const ArmModel& A = *model.robot->arm;
  const HandModel& H = *model.robot->hand;
  for (std::size_t l = 0; l < A.links.size(); ++l)
    for (std::size_t s = 0; s < A.links[l].shapes.size(); ++s) place(*data.arm[l][s], X_WL[l] * A.links[l].shapes[s].X_LS);
  for (const auto& [i, j] : model.arm_self_pairs)
    if (anyCollides(data.arm[i], data.arm[j])) return hit("self_collision", "", A.links[i].name + "|" + A.links[j].name);
  for (const auto& [i, h] : model.arm_hand_pairs)
    if (anyCollides(data.arm[i], data.hand.objects[h])) return hit("arm_vs_hand", "", A.links[i].name + "|" + H.links[h].name);
  for (std::size_t l = 0; l < A.links.size(); ++l)
    if (model.arm_vs_base[l] && anyCollides(data.arm[l], *data.base)) return hit("arm_vs_mobile_base", "mobile_base", A.links[l].name);
  for (std::size_t l = 0; l < A.links.size(); ++l)
    if (anyHits(data.arm[l], A.links[l].shapes, *data.object, model.object_solid.get(), model.X_WO)) return hit("arm_vs_object", "object", A.links[l].name);
  for (std::size_t k = 0; k < data.scene.size(); ++k)
    for (std::size_t l = 0; l < A.links.size(); ++l)
      if (anyHits(data.arm[l], A.links[l].shapes, data.scene[k], model.scene->obstacles[k].solid.get(), model.scene->obstacles[k].X_WS))
        return hit("arm_vs_scene", model.scene->obstacles[k].name, A.links[l].name);
  return {};
}

}  // namespace graspgen
