#pragma once
// The replay of one grasp in MuJoCo, DexGraspBench's force-closure test (README.md gives the
// source of every number): no gravity, the palm welded to a mocap body that carries it along the
// approach, position-controlled joints, the object free; close (pre-grasp -> grasp) and squeeze
// (grasp -> squeeze) in 10 x 10 steps each; then from that state, once per direction of +-x +-y
// +-z, a force of 10 x mass on the object for 2 s; held when it moved less than 5 cm and
// rotated less than 15 deg in every direction.
#include <memory>
#include <string>
#include <vector>

#include "grasp_list.hpp"
#include "hand_mjcf.hpp"

struct mjModel_;
struct mjData_;

namespace replay {

struct Protocol {
  double mass = 0.1;               // kg
  double friction = 0.6, torsional = 0.02;
  double force_per_mass = 10.0;    // N / kg: the load is 10 x mass
  double max_translation = 0.05;   // m
  double max_rotation_deg = 15.0;
  double max_start_penetration = 0.01;  // m
  double timestep = 0.004;
  int stage_outer = 10, stage_inner = 10;  // per stage: targets set 10 times, 10 steps each
  int load_outer = 10, load_inner = 50;    // per direction: 10 checks, 50 steps each (2 s)
  JointGains gains;
  double shell_depth = 0.002;      // m, object prisms (object_shell.hpp)
  double squeeze_push = 0.01;      // m, made squeeze: each contact pushed this far inward
  double open_fraction = 0.7;      // made pre-grasp: flexion joints opened this share to the open limit
  double made_backoff = 0.03;      // m, made pre-grasp: palm backed off this far
  // MuJoCo's multi-point convex collision (README.md): a flat pad on a long facet gets several
  // contact points along the line it touches instead of one placed anywhere along it. Off as in
  // DexGraspBench
  bool multiccd = false;
};

enum class Start { Grasp, Pregrasp, MadePregrasp };

// the load directions in their order (GraspResult::failed_direction indexes it)
inline constexpr const char* kLoadDirections[6] = {"-x", "+x", "-y", "+y", "-z", "+z"};

struct GraspResult {
  int rank = 0;
  bool held = false;
  bool start_penetration = false;  // the hand started deeper than max_start_penetration in the object
  double moved_in_mm = 0.0;        // largest object displacement over approach and close
  double squeezed_mm = 0.0;        // object displacement at the end of the squeeze
  double drift_mm = 0.0, drift_deg = 0.0;  // largest over the load directions, from the start pose
  int failed_direction = -1;       // 0..5 = -x +x -y +y -z +z; -1 none
  bool made_squeeze = false;       // the squeeze was made here (no squeeze in the list)
  int warnings = 0;                // MuJoCo warnings (contact or constraint buffers full)
};

class Replayer {
 public:
  Replayer(const GraspListFile& list, const HandYaml& hand, const std::string& urdf, const std::string& object_mesh,
           const Protocol& protocol);
  ~Replayer();
  Replayer(const Replayer&) = delete;
  Replayer& operator=(const Replayer&) = delete;
  // thread-safe: each call has its own mjData
  GraspResult run(const ListGrasp& g, Start start) const;
  int objectPieces() const { return pieces_; }
  std::string modelXml() const { return xml_; }
  // object pieces a sphere (centre in the object frame, radius) overlaps: a look at the
  // decomposition (a sphere inside the mug's cavity must touch none)
  int probe(const Vec3& centre, double radius) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int pieces_ = 0;
  std::string xml_;
};

}  // namespace replay
