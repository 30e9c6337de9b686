#pragma once
// The `motion:` record of a grasp in the list format /3 (lib/graspgen/io/format/grasp_list_format.md):
// written, read and checked here so that grasp_list.cpp, the shard part files and the exports
// hold one definition of its keys and CSV columns.
#include <yaml-cpp/yaml.h>

#include <array>
#include <ostream>
#include <string>
#include <vector>

#include "graspgen/io/grasp_list.hpp"

namespace graspgen {

// the motion's numbers, in the one order of its CSV columns (kMotionColumns) and of a part
// file's motion line (job/job_part.cpp): pointers into m (const for a const m)
template <class Motion>
auto motionNumbers(Motion& m) {
  return std::array{&m.approach_O.x(), &m.approach_O.y(), &m.approach_O.z(), &m.approach_distance, &m.pregrasp_backoff,
                    &m.close_O.x(),    &m.close_O.y(),    &m.close_O.z(),    &m.retreat_O.x(),      &m.retreat_O.y(),
                    &m.retreat_O.z(),  &m.retreat_distance};
}
inline constexpr std::array<const char*, 12> kMotionColumns = {
    "approach_x", "approach_y", "approach_z", "approach_distance", "pregrasp_backoff", "close_x",
    "close_y",    "close_z",    "retreat_x",  "retreat_y",         "retreat_z",        "retreat_distance"};

// what a reader refuses in a planned motion, "" when nothing (or not planned): a number that is
// not finite, a direction that is not unit within 1e-6, a distance below 0, pregrasp or squeeze
// joints other than the grasp's `joints` (names and order)
std::string graspMotionProblem(const Grasp& g);

// the grasp's `motion:` block (4-space indented, one key a line), nothing when not planned
void writeGraspMotionYaml(std::ostream& s, const GraspMotion& m);
// reads `motion:` of grasp node gn when present (planned = true), else leaves m unplanned; a list
// of format major < 4 has no close_direction (it closes along the approach). Throws Error naming
// the file and line of a missing or mistyped key
void readGraspMotionYaml(const YAML::Node& gn, const std::string& path, int major, GraspMotion& m);

// the CSV columns of the motion, after the finger columns (joints: the first grasp's, in order)
std::string graspMotionCsvHeader(const std::vector<std::pair<std::string, double>>& joints);
// one row's motion cells (empty cells when the grasp has none), each preceded by a comma
std::string graspMotionCsvCells(const Grasp& g, std::size_t joint_count);

}  // namespace graspgen
