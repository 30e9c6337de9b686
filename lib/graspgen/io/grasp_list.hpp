#pragma once
// The grasp list: graspgen's output, graspselect's input. Written as CSV (flat, one row per grasp)
// and YAML (structured, with a header); the YAML reader lives here so other tools can load lists.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "graspgen/core/types.hpp"
#include "graspgen/io/contact_status.hpp"

namespace graspgen {

// one finger of a grasp
struct FingerContact {
  std::string finger;             // finger name from hand.yaml
  bool in_contact = false;        // false: the finger is at rest or its contact was filtered out
  ContactStatus status = ContactStatus::Rest;  // written by its name (contactStatusName)
  Vec3 p_O = Vec3::Zero();        // contact point on the surface, object frame
  Vec3 n_O = Vec3::Zero();        // outward surface normal at p_O, object frame
  int triangle = -1;              // mesh triangle of p_O
  double curvature_score = 0.0;   // c = 1 - normalised mean curvature (3.6.3)
  std::string link;               // the hand link touching p_O; "" = the finger's fingertip sphere
};

// grasps that hold, kept apart from the planner's fields: written only when set, so
// lists without them read back unchanged
struct GraspHolding {
  bool has_quality = false;      // the robust-ranking measures below are set
  double epsilon_fine = 0.0;     // Ferrari-Canny L1 with the fine friction cone (16 edges)
  double robustness = 0.0;       // fraction of perturbed contact sets that stay force closure
  bool shaken = false;           // the shake test ran (graspgen shake, physics/shake.hpp)
  bool shake_pass = false;       // held in every direction
  double shake_drift_mm = 0.0;   // largest object drift over the directions (mm)
  double shake_drift_deg = 0.0;  // largest object rotation over the directions (deg)
  // last, so that aggregate initialisers of the fields above stay valid
  bool has_load_capacity = false;  // load_capacity below is set (ranking: holding)
  double load_capacity = 0.0;    // loads the contacts resist in every direction (grasp/load_capacity.hpp)
};

// the way in and out of a grasp (list format /3, issue 22; /4 the close's own direction): a robot
// runs it open-loop as
//   stand-off  = the pre-grasp palm pose moved back by approach_distance along approach_O, joints pregrasp
//   approach   : the palm moves straight along approach_O to the pre-grasp palm pose (joints pregrasp)
//   close      : the palm moves on by pregrasp_backoff along close_O to X_OP while the joints go
//                linearly from pregrasp to the grasp's joints (backoff 0: the fingers close in place)
//   squeeze    : the joints are commanded to squeeze (position control: the fingers press the contacts)
//   retreat    : the palm moves along retreat_O by retreat_distance, joints at squeeze (the object held)
// so the pre-grasp palm pose is X_OP translated by -pregrasp_backoff x close_O (same rotation,
// pregraspPalmPose). close_O is approach_O but for a lifted pre-grasp (backed off along the
// hand's axis, reached from the side); a /3 list's is its approach_O.
// Joint vectors hold every movable URDF joint by name, in the order of Grasp::joints.
struct GraspMotion {
  bool planned = false;                                  // set by the planner; unset: a /2 list
  std::vector<std::pair<std::string, double>> pregrasp;  // open posture, every link clear of the object
  std::vector<std::pair<std::string, double>> squeeze;   // joint targets that press each contact
  Vec3 approach_O = Vec3::Zero();                        // unit direction of the palm's way in, object frame
  double approach_distance = 0.0;                        // m, stand-off -> pre-grasp palm pose
  double pregrasp_backoff = 0.0;                         // m, pre-grasp -> grasp palm pose (along close_O)
  Vec3 retreat_O = Vec3::Zero();                         // unit direction of the way out, object frame
  double retreat_distance = 0.0;                         // m
  Vec3 close_O = Vec3::Zero();                           // unit direction of the palm during the close, object frame
};

struct Grasp {
  int rank = 0;                     // 1 = best
  std::uint64_t frame_index = 0;    // index of the grasp frame in the job's frame sequence
  Pose X_OP = Pose::Identity();     // palm (hand root link) pose in the object frame
  int contact_count = 0;            // fingers in contact after filtering
  double curvature_quality = 0.0;   // smallest curvature score among the contacts
  double epsilon = 0.0;             // Ferrari-Canny L1 quality (0: on the boundary of closure)
  std::vector<std::pair<std::string, double>> joints;  // every movable URDF joint, by name
  std::vector<FingerContact> fingers;                   // planning order, thumb first
  // contacts: links only: the other links that touch (a finger's entry in `fingers` is its most
  // distal contact); counted in contact_count when in_contact
  std::vector<FingerContact> link_contacts;
  GraspHolding holding;                                 // robust quality and shake result
  GraspMotion motion;                                   // pre-grasp, approach, squeeze, retreat
};

// the palm pose of the grasp's pre-grasp: X_OP moved back by the backoff along the close direction
inline Pose pregraspPalmPose(const Grasp& g) {
  Pose X = g.X_OP;
  X.translation() -= g.motion.pregrasp_backoff * g.motion.close_O;
  return X;
}

// the list format (lib/graspgen/io/format/grasp_list_format.md): "graspgen-grasp-list/MAJOR[.MINOR]"; a reader reads
// majors kGraspListOldestMajor..kGraspListMajor with any minor (a minor only adds keys) and refuses
// every other major. 3 adds the grasps' motions (issue 22); a /2 list reads with no motion. 4: the
// close's own direction (a /3 list's motion closes along its approach)
constexpr int kGraspListMajor = 4;
constexpr int kGraspListOldestMajor = 2;

struct GraspListHeader {
  std::string format = "graspgen-grasp-list/4";  // 2: closing line with count and digest; 3: motions; 4: close direction
  std::string program_version;
  std::string job;            // job file path as given
  std::string hand_name;
  std::string hand_yaml;      // absolute path
  std::string hand_urdf;      // absolute path
  std::string hand_digest;    // hash of the hand files: a list is only valid for this hand
  std::string object_mesh;    // absolute path
  double object_scale = 1.0;  // factor applied to the mesh coordinates (object frame = scaled mesh)
  std::uint64_t seed = 0;
  std::vector<std::pair<std::string, std::string>> parameters;  // job parameters, as written
};

struct GraspList {
  GraspListHeader header;
  std::vector<Grasp> grasps;  // best first
};

// what a reader refuses in a grasp's values, "" when nothing: a number that is not finite (palm
// pose, qualities, joints, contacts), a palm rotation that is not one (orthonormal, det +1), a
// contact count outside [0, 1000], a joint named twice, a finger whose in_contact does not match
// its status, a triangle below -1, a planned motion that graspMotionProblem refuses (io/grasp_motion_io.hpp:
// a non-unit direction, a distance below 0, posture joints other than `joints`). readGraspList and the shard part reader (graspgen merge) both
// apply it, so a merge never writes a list its own reader refuses.
std::string graspValueProblem(const Grasp& g);

// YAML text of a list (deterministic: fixed key order, 17 significant digits)
std::string graspListYaml(const GraspList& list);
// CSV text of a list; joint columns in the order of the first grasp's joints; the motion columns
// last, when any grasp has a motion
std::string graspListCsv(const GraspList& list);
// reads a YAML list written by graspListYaml; throws Error naming the file and line. A list
// without its closing 'check: {grasps: N, digest: ...}' line, or whose bytes do not match the
// digest, is refused: a list cut short at a grasp boundary would otherwise read as a shorter list,
// and an edited one would pass values graspgen never checked (lists of format /1 have no digest:
// they are refused with "regenerate")
// unsealed = true (graspgen verify --unsealed only): a list whose closing line is missing or does
// not match is read anyway, to re-check an edited list grasp by grasp
GraspList readGraspList(const std::string& path, bool unsealed = false);

}  // namespace graspgen
