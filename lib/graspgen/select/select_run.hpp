#pragma once
// One graspselect run from a selection file: load and cross-check every input (grasp list made
// for the robot's hand, object reachable from the ring), select, write the outputs. The app is a
// thin layer over this.
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "graspgen/select/select_job.hpp"
#include "graspgen/select/select_result.hpp"

namespace graspgen {

struct RobotModel;

// command-line values that replace the file's
struct SelectOverrides {
  std::optional<int> threads;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> out_dir;
};

struct SelectRunReport {
  SelectJob job;            // as run (overrides applied)
  SelectResult result;
  std::string message;      // verdict line
  std::vector<std::string> outputs;  // files written
};

// throws Error (bad input: missing or mismatched files, the object out of reach of every ring pose);
// Cancelled once *cancel becomes true (SelectOptions::cancel), with no output written
SelectRunReport runSelection(const std::string& selection_path, const SelectOverrides& overrides,
                             const std::atomic<bool>* cancel = nullptr);

// lower bound of the distance from the arm's first joint to the flange targets over every base
// pose the ring allows; > robot reach means no base pose can reach any grasp
double ringReachGap(const RobotModel& robot, const RingSpec& ring, const Vec3& p_WO,
                    const std::vector<Vec3>& p_W_flange);

}  // namespace graspgen
