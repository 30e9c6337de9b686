#pragma once
// What the shake test found: per grasp and direction the object's drift, per grasp the verdict,
// per list the counts (written into the list and the summary JSON).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace graspgen {

struct GraspList;

// the six disturbance directions, in this order (palm frame)
inline constexpr std::array<const char*, 6> kShakeDirections = {"+x", "-x", "+y", "-y", "+z", "-z"};

// one grasp in one direction
struct ShakeTrial {
  double drift_mm = 0;    // centre-of-mass displacement from the planned pose at the end (mm)
  double drift_deg = 0;   // rotation from the planned pose at the end (deg)
  bool pass = false;      // both below the thresholds
  bool left = false;      // stopped early: the object had clearly left the hand
  int contacts = 0;       // hand-object contact points after the squeeze
  double speed_mm_s = 0;  // the object's centre-of-mass speed at the end (mm/s)
  double spin_deg_s = 0;  // its angular speed at the end (deg/s)
  bool settled = false;   // at rest under the full load (the trial ended there)
  bool run = false;       // the trial was simulated (a grasp stops at its first failed direction
                          // unless all_directions is set)
};

// one grasp over all directions
struct ShakeOutcome {
  std::array<ShakeTrial, 6> trials;  // kShakeDirections order
  bool pass = false;                 // every trial passed
  double drift_mm = 0, drift_deg = 0;  // largest over the trials
  // the replay of a planned motion (shake_replay.hpp), when it ran
  bool replayed = false;
  double pushed_mm = 0;              // the object's largest displacement during the approach and close (mm)
  bool pushed = false;               // pushed_mm above the options' pushed_limit_mm
  bool penetrating = false;          // the replay started deeper in the object than max_penetration_mm: failed
};

struct ShakeSummary {
  std::uint64_t shaken = 0, passed = 0, failed = 0, written = 0;
  std::array<std::uint64_t, 6> failed_by_direction{};  // trials that failed, per direction (of those run)
  std::uint64_t replayed = 0, pushed = 0;              // grasps replayed from their motion; of those, pushed on the way in
  double pushed_limit_mm = 10;                         // the limit of `pushed` (written with the counts)
  std::vector<double> pushed_mm;                       // per outcome, replayed or not (0)
  double seconds = 0;                                  // wall clock of the shaking
  int threads = 1;
};

// counts of outcomes (pushed_limit_mm: only written with the counts of replays)
ShakeSummary summarizeShake(const std::vector<ShakeOutcome>& outcomes, double pushed_limit_mm = 10);
// the summary as JSON (with the options as written), for NAME.shake.json
std::string shakeSummaryJson(const ShakeSummary& s, const std::vector<std::pair<std::string, std::string>>& options,
                             const std::string& input, const std::string& output);

}  // namespace graspgen
