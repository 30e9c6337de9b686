#pragma once
// The physics world of one shake trial (Bullet, double precision), built fresh for every grasp
// and direction so that no trial depends on another (same bytes for any thread count).
//   - object: one dynamic rigid body, the triangle mesh as a btGImpactMeshShape (the surface as
//     it is, non-convex parts such as a mug's handle hole kept; a mesh denser than max_triangles
//     simplified within 0.2 mm), in its principal frame, mass from the options and inertia from
//     the closed mesh (mass_properties.hpp);
//   - hand: a btMultiBody with the palm as its fixed base (the world frame is the palm frame) and
//     one link per URDF link; joints that q moves (actuated or mimic) are revolute/prismatic and
//     driven by torque-limited position motors; fixed and planning-fixed joints are rigid. Every
//     link's collision shapes are converted (box, cylinder, capsule, sphere; meshes as their
//     convex hull). Hand links collide with the object only.
// ShakeModel is immutable and shared; ShakeScratch holds a thread's Bullet shapes (reused by all
// the worlds of that thread; shapes carry no simulation state).
#include <memory>
#include <vector>

#include "graspgen/core/types.hpp"
#include "graspgen/physics/mass_properties.hpp"
#include "graspgen/physics/shake_options.hpp"

class btCollisionShape;

namespace graspgen {

struct HandModel;
struct ObjectModel;

// one multibody link: a URDF link other than the palm
struct ShakeLink {
  int urdf_link = -1;          // index into HandModel::links
  int parent = -1;             // multibody index of the parent link, -1 = the palm (base)
  int joint = -1;              // HandModel joint index of the joint into this link
  bool driven = false;         // its joint moves with q (a motor drives it), else rigid
  bool prismatic = false;
  Vec3 com_L = Vec3::Zero();   // centre of mass in the URDF link frame (centre of its shapes' box)
  Vec3 inertia = Vec3::Zero(); // diagonal inertia in link axes (box of its shapes)
  double mass = 0;
};

struct ShakeModel {
  std::shared_ptr<const HandModel> hand;
  MassProperties mass;                  // of the object
  std::vector<double> vertices_B;       // [3 nv] object mesh vertices in the principal frame B
  std::vector<int> indices;             // [3 nt] object triangles
  std::vector<ShakeLink> links;         // multibody links, parents first
  std::vector<int> link_of_urdf;        // [hand links] multibody index, -1 for the palm
  double link_mass = 0.03;              // kg per hand link (the URDF inertials are not read)
  std::size_t triangles_mesh = 0;       // of the object's mesh (indices hold the ones simulated)
  double simplify_deviation = 0;        // m, meshoptimizer's error of the simplified mesh (0: as is)
  double margin = 5e-4;                 // m, Bullet's collision margin of every shape
};

// mass: object mass (kg); link_mass: mass of every hand link (kg); a mesh of more than
// max_triangles (0 = no limit) is simplified towards that count for the contacts, never beyond a
// deviation of max_deviation (m) from the mesh
std::shared_ptr<const ShakeModel> makeShakeModel(std::shared_ptr<const HandModel> hand, const ObjectModel& object,
                                                 double mass, double link_mass = 0.03, int max_triangles = 2000,
                                                 double max_deviation = 2e-4);

// a thread's Bullet shapes (object mesh shape, one compound per hand link)
struct ShakeScratch {
  struct Impl;
  std::shared_ptr<Impl> impl;
};
ShakeScratch makeShakeScratch(const ShakeModel& model);

// the world options of a shake (its friction, step, solver and drives): WorldOptions is the part
// of ShakeOptions a world reads (shake_options.hpp)
inline WorldOptions worldOptions(const ShakeOptions& o) { return o; }

// one world: hand at q, held there by its motors, with feed-forward torques tau ([hand joints],
// N m or N; 0 for none) on its driven joints; object at X_PO (object in the palm frame)
class ShakeWorld {
 public:
  ShakeWorld(const ShakeModel& model, ShakeScratch& scratch, const WorldOptions& options, const VecX& q,
             const std::vector<double>& tau, const Pose& X_PO);
  ~ShakeWorld();
  ShakeWorld(const ShakeWorld&) = delete;
  ShakeWorld& operator=(const ShakeWorld&) = delete;

  void setGravity(const Vec3& g_P);  // acceleration on the object, palm frame (m/s^2)
  // the replay's controls (shake_replay.hpp): the motors' targets from the hand's q (and the
  // targets' rate qdot, fed forward so that a drive tracks a moving target without lagging; none:
  // the targets stand still), their feed-forward torques ([hand joints], as in the constructor),
  // the object's velocity
  void setDriveTargets(const VecX& q, const VecX& qdot = VecX());
  void setFeedTorques(const std::vector<double>& tau);
  void setObjectVelocity(const Vec3& v_P);
  double penetration();              // deepest hand-object penetration now (m, >= 0; runs the collision detection)
  void step();                       // one fixed time step
  Pose objectPose() const;           // X_PO now (object frame in the palm frame)
  Vec3 objectVelocity() const;       // of its centre of mass now (m/s, palm frame)
  Vec3 objectSpin() const;           // its angular velocity now (rad/s, palm frame)
  int contactCount() const;          // hand-object contact points in the last step
  Pose linkPose(int urdf_link) const;  // X_PL of a hand link now (its URDF frame in the palm frame)
  VecX jointPositions() const;       // [multibody links] joint values now (0 for rigid links)
  double maxJointSpeed() const;      // largest |joint rate| of the driven joints now (rad/s or m/s)

  // the moving state of a world: joint values and rates of the driven joints, the object's pose
  // and velocities (a fresh world of the same model, options, q and tau, restored to it, goes on
  // from there; only the solver's warm start of the contact impulses is not carried over)
  struct State {
    std::vector<double> q, qd;                  // [multibody links]
    Pose X_WB = Pose::Identity();               // object's principal frame in the palm frame
    Vec3 v = Vec3::Zero(), w = Vec3::Zero();    // its linear and angular velocity
  };
  State state() const;
  void restore(const State& s);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspgen
