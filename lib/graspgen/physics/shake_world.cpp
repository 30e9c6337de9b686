#include "graspgen/physics/shake_world.hpp"

#include <btBulletCollisionCommon.h>
#include <btBulletDynamicsCommon.h>
#include <BulletCollision/Gimpact/btGImpactCollisionAlgorithm.h>
#include <BulletCollision/Gimpact/btGImpactShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

#include <meshoptimizer.h>

#include "graspgen/physics/link_hull.hpp"

#include <algorithm>
#include <cmath>

#include "graspgen/core/error.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/mesh/object_model.hpp"

namespace graspgen {
namespace {

constexpr int kHandGroup = 1, kObjectGroup = 2;

btVector3 bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion bt(const Mat3& R) {
  const Quat q(R);
  return {q.x(), q.y(), q.z(), q.w()};
}
btTransform bt(const Pose& X) { return btTransform(bt(Mat3(X.linear())), bt(Vec3(X.translation()))); }
Pose fromBt(const btTransform& T) {
  Pose X = Pose::Identity();
  const btQuaternion q = T.getRotation();
  X.linear() = Quat(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  const btVector3 o = T.getOrigin();
  X.translation() = Vec3(o.x(), o.y(), o.z());
  return X;
}

// a link shape as a Bullet convex shape in the shape frame
std::unique_ptr<btCollisionShape> convexShape(const LinkShape& s, double margin) {
  const fcl::CollisionGeometryd* g = s.geometry.get();
  std::unique_ptr<btConvexShape> out;
  if (auto b = dynamic_cast<const fcl::Boxd*>(g)) out = std::make_unique<btBoxShape>(bt(Vec3(0.5 * b->side)));
  else if (auto c = dynamic_cast<const fcl::Cylinderd*>(g))
    out = std::make_unique<btCylinderShapeZ>(btVector3(c->radius, c->radius, 0.5 * c->lz));
  else if (auto c = dynamic_cast<const fcl::Capsuled*>(g)) out = std::make_unique<btCapsuleShapeZ>(c->radius, c->lz);
  else if (auto sp = dynamic_cast<const fcl::Sphered*>(g)) out = std::make_unique<btSphereShape>(sp->radius);
  else {
    // meshes and anything else: the convex hull of its tessellation
    if (s.mesh.vertices.empty())
      throw Error({}, "link shape", "a hand link shape has no tessellation for the physics world",
                  "use boxes, cylinders, capsules, spheres or meshes in the URDF collisions", ErrorKind::Internal);
    auto hull = std::make_unique<btConvexHullShape>();
    for (const Vec3& v : simplifiedHullPoints(s.mesh.vertices)) hull->addPoint(bt(v), false);
    hull->recalcLocalAabb();
    out = std::move(hull);
  }
  out->setMargin(margin);  // spheres and capsules keep their radius as margin
  return out;
}

}  // namespace

std::shared_ptr<const ShakeModel> makeShakeModel(std::shared_ptr<const HandModel> hand, const ObjectModel& object,
                                                 double mass, double link_mass, int max_triangles, double max_deviation) {
  auto m = std::make_shared<ShakeModel>();
  m->hand = hand;
  m->link_mass = link_mass;
  m->mass = massProperties(object.mesh, object.report.closed, mass);
  const Pose X_BO = m->mass.X_OB.inverse();
  for (const Vec3& v : object.mesh.vertices) {
    const Vec3 b = X_BO * v;
    m->vertices_B.insert(m->vertices_B.end(), {b.x(), b.y(), b.z()});
  }
  for (const auto& t : object.mesh.triangles) m->indices.insert(m->indices.end(), {t[0], t[1], t[2]});
  m->triangles_mesh = object.mesh.triangles.size();
  // a dense mesh is simplified for the contacts (GImpact's cost grows with the triangles under
  // each fingertip: 48k triangles cost 15x the 480 of the same asteroid) within a bounded
  // deviation: meshoptimizer's quadric edge collapse, the border locked on open meshes; the mass
  // properties above stay those of the full mesh
  if (max_triangles > 0 && m->indices.size() / 3 > size_t(max_triangles)) {
    std::vector<float> xyz(m->vertices_B.begin(), m->vertices_B.end());
    std::vector<unsigned> in(m->indices.begin(), m->indices.end()), out(in.size());
    const size_t nv = xyz.size() / 3;
    const float scale = meshopt_simplifyScale(xyz.data(), nv, 3 * sizeof(float));
    float err = 0;
    const size_t n = meshopt_simplify(out.data(), in.data(), in.size(), xyz.data(), nv, 3 * sizeof(float),
                                      3 * size_t(max_triangles), float(max_deviation / scale),
                                      object.report.closed ? 0u : unsigned(meshopt_SimplifyLockBorder), &err);
    if (n >= 12) {  // at least a tetrahedron's worth
      m->indices.assign(out.begin(), out.begin() + long(n));
      m->simplify_deviation = double(err) * scale;
    }
  }

  const HandModel& H = *hand;
  m->link_of_urdf.assign(H.links.size(), -1);
  for (size_t l = 0; l < H.links.size(); ++l) {
    if (int(l) == H.palm_link) continue;
    const HandLink& L = H.links[l];
    ShakeLink sl;
    sl.urdf_link = int(l);
    sl.joint = L.parent_joint;
    ensure(sl.joint >= 0, "hand link " + L.name + " has no parent joint");
    const HandJoint& J = H.joints[size_t(sl.joint)];
    sl.parent = m->link_of_urdf[size_t(J.parent_link)];
    ensure(J.parent_link == H.palm_link || sl.parent >= 0, "hand links not in topological order");
    sl.driven = J.movable() && J.dependsOnQ();
    sl.prismatic = J.type == JointType::Prismatic;
    Aabb box;
    for (const LinkShape& s : L.shapes)
      for (const Vec3& v : s.mesh.vertices) box.extend(Vec3(s.X_LS * v));
    const Vec3 e = box.empty() ? Vec3::Constant(0.01) : Vec3(box.size().cwiseMax(1e-3));
    sl.com_L = box.empty() ? Vec3::Zero() : box.centre();
    sl.mass = link_mass;
    sl.inertia = link_mass / 12.0 * Vec3(e.y() * e.y() + e.z() * e.z(), e.x() * e.x() + e.z() * e.z(), e.x() * e.x() + e.y() * e.y());
    m->link_of_urdf[l] = int(m->links.size());
    m->links.push_back(sl);
  }
  return m;
}

struct ShakeScratch::Impl {
  std::unique_ptr<btTriangleIndexVertexArray> triangles;
  std::unique_ptr<btGImpactMeshShape> object;
  std::vector<std::unique_ptr<btCollisionShape>> parts;      // convex children
  std::vector<std::unique_ptr<btCompoundShape>> compounds;   // [urdf links] nullptr: no shape
};

ShakeScratch makeShakeScratch(const ShakeModel& m) {
  ShakeScratch s;
  s.impl = std::make_shared<ShakeScratch::Impl>();
  ShakeScratch::Impl& I = *s.impl;
  const double margin = m.margin;
  // Bullet reads the arrays through non-const pointers but never writes them
  I.triangles = std::make_unique<btTriangleIndexVertexArray>(
      int(m.indices.size() / 3), const_cast<int*>(m.indices.data()), 3 * int(sizeof(int)), int(m.vertices_B.size() / 3),
      const_cast<btScalar*>(m.vertices_B.data()), 3 * int(sizeof(btScalar)));
  I.object = std::make_unique<btGImpactMeshShape>(I.triangles.get());
  I.object->setMargin(margin);
  I.object->updateBound();
  const HandModel& H = *m.hand;
  I.compounds.resize(H.links.size());
  for (size_t l = 0; l < H.links.size(); ++l) {
    const HandLink& L = H.links[l];
    if (L.shapes.empty()) continue;
    // children in the multibody link frame: the URDF link frame moved to the centre of mass
    const int ml = m.link_of_urdf[l];
    Pose X_CL = Pose::Identity();
    if (ml >= 0) X_CL.translation() = -m.links[size_t(ml)].com_L;
    auto compound = std::make_unique<btCompoundShape>(false, int(L.shapes.size()));
    for (const LinkShape& sh : L.shapes) {
      I.parts.push_back(convexShape(sh, margin));
      compound->addChildShape(bt(X_CL * sh.X_LS), I.parts.back().get());
    }
    I.compounds[l] = std::move(compound);
  }
  return s;
}

struct ShakeWorld::Impl {
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::unique_ptr<btMultiBody> hand;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;
  std::vector<int> motor_link;         // [motors] multibody link
  std::vector<int> motor_joint;        // [motors] hand joint
  std::vector<double> motor_target, motor_stiffness, motor_feed, motor_limit;  // [motors]
  double motor_gain = 0;
  std::unique_ptr<btRigidBody> object;
  Pose X_OB = Pose::Identity();
  double dt = 0;
  const ShakeModel* model = nullptr;

  // the constructor's steps, in order
  void makeBulletWorld(const WorldOptions& o);
  void buildHandBody(const ShakeModel& m, const VecX& q);
  void addCollider(ShakeScratch::Impl& S, const WorldOptions& o, int urdf, int ml);
  void addHandColliders(ShakeScratch::Impl& S, const ShakeModel& m, const WorldOptions& o);
  void addMotors(const ShakeModel& m, const WorldOptions& o, const VecX& q, const std::vector<double>& tau);
  void addObjectBody(ShakeScratch::Impl& S, const ShakeModel& m, const Pose& X_PO);
};

// the dynamics world without bodies: GImpact for the object mesh, no gravity (the load is the
// object's own, set per trial)
void ShakeWorld::Impl::makeBulletWorld(const WorldOptions& o) {
  Impl& I = *this;
  btDefaultCollisionConstructionInfo ci;
  ci.m_defaultMaxPersistentManifoldPoolSize = 256;
  ci.m_defaultMaxCollisionAlgorithmPoolSize = 256;
  I.config = std::make_unique<btDefaultCollisionConfiguration>(ci);
  I.dispatcher = std::make_unique<btCollisionDispatcher>(I.config.get());
  btGImpactCollisionAlgorithm::registerAlgorithm(I.dispatcher.get());
  I.broadphase = std::make_unique<btDbvtBroadphase>();
  I.solver = std::make_unique<btMultiBodyConstraintSolver>();
  I.world = std::make_unique<btMultiBodyDynamicsWorld>(I.dispatcher.get(), I.broadphase.get(), I.solver.get(), I.config.get());
  I.world->setGravity(btVector3(0, 0, 0));
  I.world->getSolverInfo().m_numIterations = o.solver_iterations;
  I.world->getSolverInfo().m_splitImpulse = true;
}

// the hand as a multibody: palm = fixed base at the world origin (the world frame is the palm
// frame), the driven joints at q, the others folded in as fixed
void ShakeWorld::Impl::buildHandBody(const ShakeModel& m, const VecX& q) {
  Impl& I = *this;
  const HandModel& H = *m.hand;
  const int n = int(m.links.size());
  I.hand = std::make_unique<btMultiBody>(n, 0.0, btVector3(0, 0, 0), true, false);
  I.hand->setBaseWorldTransform(btTransform::getIdentity());
  auto comOf = [&](int ml) { return ml < 0 ? Vec3(Vec3::Zero()) : m.links[size_t(ml)].com_L; };
  for (int i = 0; i < n; ++i) {
    const ShakeLink& L = m.links[size_t(i)];
    const HandJoint& J = H.joints[size_t(L.joint)];
    // joint frame in the parent's centre-of-mass frame; a rigid joint folds in its fixed motion
    Pose X_AJ = J.X_parent_joint;
    X_AJ.translation() -= comOf(L.parent);
    if (!L.driven) X_AJ = X_AJ * jointMotion(J, jointValue(J, q));
    const btQuaternion rot = bt(Mat3(X_AJ.linear().transpose()));
    const btVector3 pivot = bt(Vec3(X_AJ.translation()));
    const btVector3 com = bt(L.com_L);
    const btVector3 inertia = bt(L.inertia);
    if (!L.driven) I.hand->setupFixed(i, L.mass, inertia, L.parent, rot, pivot, com, true);
    else if (L.prismatic) I.hand->setupPrismatic(i, L.mass, inertia, L.parent, rot, bt(J.axis), pivot, com, true);
    else I.hand->setupRevolute(i, L.mass, inertia, L.parent, rot, bt(J.axis), pivot, com, true);
  }
  I.hand->finalizeMultiDof();
  I.hand->setHasSelfCollision(false);
  I.hand->setLinearDamping(0.0);
  I.hand->setAngularDamping(0.0);
  for (int i = 0; i < n; ++i) {
    const ShakeLink& L = m.links[size_t(i)];
    if (L.driven) I.hand->setJointPos(i, jointValue(H.joints[size_t(L.joint)], q));
  }
  I.world->addMultiBody(I.hand.get());
}

// the collider of URDF link `urdf` (multibody link ml, -1 for the palm), when it has shapes
void ShakeWorld::Impl::addCollider(ShakeScratch::Impl& S, const WorldOptions& o, int urdf, int ml) {
  Impl& I = *this;
  btCompoundShape* shape = S.compounds[size_t(urdf)].get();
  if (!shape) return;
  auto c = std::make_unique<btMultiBodyLinkCollider>(I.hand.get(), ml);
  c->setCollisionShape(shape);
  c->setFriction(o.friction);
  c->setRollingFriction(0);
  // Bullet combines spinning friction as s_hand mu_object + s_object mu_hand: the object's mu is
  // 1 and its s 0, so every hand-object contact point resists o.torsional_friction x its push
  c->setSpinningFriction(o.torsional_friction);
  c->setRestitution(0);
  if (ml < 0) {
    c->setWorldTransform(I.hand->getBaseWorldTransform());
    I.hand->setBaseCollider(c.get());
  } else {
    I.hand->getLink(ml).m_collider = c.get();
  }
  I.world->addCollisionObject(c.get(), kHandGroup, kObjectGroup);
  I.colliders.push_back(std::move(c));
}

// colliders: the palm as the base collider, then the links, posed by the hand's kinematics
void ShakeWorld::Impl::addHandColliders(ShakeScratch::Impl& S, const ShakeModel& m, const WorldOptions& o) {
  Impl& I = *this;
  btAlignedObjectArray<btQuaternion> w2l;
  btAlignedObjectArray<btVector3> lo;
  I.hand->forwardKinematics(w2l, lo);
  I.addCollider(S, o, m.hand->palm_link, -1);
  for (int i = 0; i < int(m.links.size()); ++i) I.addCollider(S, o, m.links[size_t(i)].urdf_link, i);
  I.hand->updateCollisionObjectWorldTransforms(w2l, lo);
}

// motors: every driven joint aims at its target value with a bounded torque, plus its share of
// the squeeze (tau by URDF joint)
void ShakeWorld::Impl::addMotors(const ShakeModel& m, const WorldOptions& o, const VecX& q, const std::vector<double>& tau) {
  Impl& I = *this;
  const HandModel& H = *m.hand;
  for (int i = 0; i < int(m.links.size()); ++i) {
    const ShakeLink& L = m.links[size_t(i)];
    if (!L.driven) continue;
    const double limit = L.prismatic ? o.max_force : o.max_torque;
    auto motor = std::make_unique<btMultiBodyJointMotor>(I.hand.get(), i, 0.0, limit * o.time_step);
    I.motor_limit.push_back(limit);
    I.motor_link.push_back(i);
    I.motor_joint.push_back(L.joint);
    I.motor_target.push_back(jointValue(H.joints[size_t(L.joint)], q));
    I.motor_feed.push_back(size_t(L.joint) < tau.size() ? tau[size_t(L.joint)] : 0.0);
    I.motor_stiffness.push_back(L.prismatic ? o.stiffness_linear : o.stiffness);
    motor->setPositionTarget(I.motor_target.back(), o.motor_gain);
    I.motor_gain = o.motor_gain;
    motor->setVelocityTarget(0.0, 1.0);
    I.world->addMultiBodyConstraint(motor.get());
    I.motors.push_back(std::move(motor));
  }
}

// the object in its principal frame at X_PO, without gravity until a trial sets its load
void ShakeWorld::Impl::addObjectBody(ShakeScratch::Impl& S, const ShakeModel& m, const Pose& X_PO) {
  Impl& I = *this;
  const MassProperties& mp = m.mass;
  btRigidBody::btRigidBodyConstructionInfo rb(mp.mass, nullptr, S.object.get(), bt(mp.principal));
  rb.m_startWorldTransform = bt(X_PO * mp.X_OB);
  rb.m_friction = 1.0;  // Bullet multiplies the two bodies' coefficients: the hand's carries mu
  rb.m_rollingFriction = 0;
  rb.m_restitution = 0;
  rb.m_linearDamping = 0;
  rb.m_angularDamping = 0;
  I.object = std::make_unique<btRigidBody>(rb);
  I.object->setActivationState(DISABLE_DEACTIVATION);
  I.world->addRigidBody(I.object.get(), kObjectGroup, kHandGroup);
  I.object->setGravity(btVector3(0, 0, 0));
}

ShakeWorld::ShakeWorld(const ShakeModel& m, ShakeScratch& scratch, const WorldOptions& o, const VecX& q,
                       const std::vector<double>& tau, const Pose& X_PO)
    : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  ShakeScratch::Impl& S = *scratch.impl;
  I.dt = o.time_step;
  I.X_OB = m.mass.X_OB;
  I.model = &m;
  I.makeBulletWorld(o);
  I.buildHandBody(m, q);
  I.addHandColliders(S, m, o);
  I.addMotors(m, o, q, tau);
  I.addObjectBody(S, m, X_PO);
}

ShakeWorld::~ShakeWorld() {
  Impl& I = *impl_;
  if (!I.world) return;
  I.world->removeRigidBody(I.object.get());
  for (auto& mo : I.motors) I.world->removeMultiBodyConstraint(mo.get());
  for (auto& c : I.colliders) I.world->removeCollisionObject(c.get());
  I.world->removeMultiBody(I.hand.get());
}

void ShakeWorld::setGravity(const Vec3& g_P) { impl_->object->setGravity(bt(g_P)); }

void ShakeWorld::setDriveTargets(const VecX& q, const VecX& qdot) {
  Impl& I = *impl_;
  const HandModel& H = *I.model->hand;
  // a joint value is affine in q (mimic: m q + o), so its rate is the difference of two values
  const bool moving = qdot.size() == q.size();
  const VecX q_ahead = moving ? VecX(q + qdot) : VecX();
  for (size_t k = 0; k < I.motors.size(); ++k) {
    const HandJoint& J = H.joints[size_t(I.motor_joint[k])];
    I.motor_target[k] = jointValue(J, q);
    I.motors[k]->setPositionTarget(I.motor_target[k], I.motor_gain);
    I.motors[k]->setVelocityTarget(moving ? jointValue(J, q_ahead) - I.motor_target[k] : 0.0, 1.0);
  }
}

void ShakeWorld::setFeedTorques(const std::vector<double>& tau) {
  Impl& I = *impl_;
  for (size_t k = 0; k < I.motors.size(); ++k) {
    const size_t j = size_t(I.motor_joint[k]);
    I.motor_feed[k] = j < tau.size() ? tau[j] : 0.0;
  }
}

void ShakeWorld::setObjectVelocity(const Vec3& v_P) { impl_->object->setLinearVelocity(bt(v_P)); }

double ShakeWorld::penetration() {
  Impl& I = *impl_;
  I.world->performDiscreteCollisionDetection();
  double deepest = 0;
  btDispatcher* d = I.world->getDispatcher();
  for (int i = 0; i < d->getNumManifolds(); ++i) {
    const btPersistentManifold* m = d->getManifoldByIndexInternal(i);
    for (int c = 0; c < m->getNumContacts(); ++c) deepest = std::max(deepest, -double(m->getContactPoint(c).getDistance()));
  }
  return deepest;
}

void ShakeWorld::step() {
  Impl& I = *impl_;
  // the spring bound of every drive from its error now (at least 1 % of the limit, so a drive at
  // its target still holds against small loads)
  for (size_t k = 0; k < I.motors.size(); ++k) {
    const double err = std::abs(I.motor_target[k] - I.hand->getJointPos(I.motor_link[k]));
    const double tau = std::clamp(I.motor_stiffness[k] * err, 0.01 * I.motor_limit[k], I.motor_limit[k]);
    I.motors[k]->setMaxAppliedImpulse(tau * I.dt);
    if (I.motor_feed[k] != 0.0) I.hand->addJointTorque(I.motor_link[k], I.motor_feed[k]);
  }
  I.world->stepSimulation(I.dt, 0, I.dt);
}

Pose ShakeWorld::objectPose() const { return fromBt(impl_->object->getWorldTransform()) * impl_->X_OB.inverse(); }

Vec3 ShakeWorld::objectVelocity() const {
  const btVector3 v = impl_->object->getLinearVelocity();
  return {v.x(), v.y(), v.z()};
}

Vec3 ShakeWorld::objectSpin() const {
  const btVector3 w = impl_->object->getAngularVelocity();
  return {w.x(), w.y(), w.z()};
}

Pose ShakeWorld::linkPose(int urdf_link) const {
  const int ml = impl_->model->link_of_urdf[size_t(urdf_link)];
  if (ml < 0) return Pose::Identity();
  // the link's centre-of-mass frame, then back to the URDF frame
  const btVector3 o = impl_->hand->localPosToWorld(ml, btVector3(0, 0, 0));
  const btMatrix3x3 R = impl_->hand->localFrameToWorld(ml, btMatrix3x3::getIdentity());
  Pose X = Pose::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = R[r][c];
  X.translation() = Vec3(o.x(), o.y(), o.z()) - X.linear() * impl_->model->links[size_t(ml)].com_L;
  return X;
}

VecX ShakeWorld::jointPositions() const {
  VecX q(impl_->hand->getNumLinks());
  for (int i = 0; i < q.size(); ++i) q[i] = impl_->model->links[size_t(i)].driven ? impl_->hand->getJointPos(i) : 0.0;
  return q;
}

double ShakeWorld::maxJointSpeed() const {
  double m = 0;
  for (int i = 0; i < impl_->hand->getNumLinks(); ++i)
    if (impl_->model->links[size_t(i)].driven) m = std::max(m, std::abs(impl_->hand->getJointVel(i)));
  return m;
}

ShakeWorld::State ShakeWorld::state() const {
  const Impl& I = *impl_;
  State s;
  const int n = I.hand->getNumLinks();
  s.q.resize(size_t(n));
  s.qd.resize(size_t(n));
  for (int i = 0; i < n; ++i) {
    s.q[size_t(i)] = I.hand->getJointPos(i);
    s.qd[size_t(i)] = I.hand->getJointVel(i);
  }
  s.X_WB = fromBt(I.object->getWorldTransform());
  const btVector3 v = I.object->getLinearVelocity(), w = I.object->getAngularVelocity();
  s.v = Vec3(v.x(), v.y(), v.z());
  s.w = Vec3(w.x(), w.y(), w.z());
  return s;
}

void ShakeWorld::restore(const State& s) {
  Impl& I = *impl_;
  const int n = I.hand->getNumLinks();
  ensure(s.q.size() == size_t(n) && s.qd.size() == size_t(n), "shake world state of another hand");
  for (int i = 0; i < n; ++i) {
    if (!I.model->links[size_t(i)].driven) continue;  // rigid links carry no joint state
    I.hand->setJointPos(i, s.q[size_t(i)]);
    I.hand->setJointVel(i, s.qd[size_t(i)]);
  }
  btAlignedObjectArray<btQuaternion> w2l;
  btAlignedObjectArray<btVector3> lo;
  I.hand->forwardKinematics(w2l, lo);
  I.hand->updateCollisionObjectWorldTransforms(w2l, lo);
  I.object->setCenterOfMassTransform(bt(s.X_WB));
  I.object->setLinearVelocity(bt(s.v));
  I.object->setAngularVelocity(bt(s.w));
}

int ShakeWorld::contactCount() const {
  int c = 0;
  btDispatcher* d = impl_->world->getDispatcher();
  for (int i = 0; i < d->getNumManifolds(); ++i) c += d->getManifoldByIndexInternal(i)->getNumContacts();
  return c;
}

}  // namespace graspgen
