// Uses an installed graspgen through its public headers only: loads a hand and an object, plans
// 50 surface frames, writes the list, reads it back and compares.
//   consumer WORK_DIR
#include <graspgen/core/error.hpp>
#include <graspgen/job/job_runner.hpp>
#include <graspgen/grasp/grasp_planner.hpp>
#include <graspgen/hand/finger_workspace.hpp>
#include <graspgen/hand/hand_model.hpp>
#include <graspgen/io/grasp_list.hpp>
#include <graspgen/job/job_file.hpp>
#include <graspgen/mesh/object_model.hpp>
#include <graspgen/select/select_run.hpp>

#include <cstdio>
#include <fstream>
#include <string>

namespace {
int failures = 0;
void check(bool ok, const std::string& what) {
  if (!ok) { std::fprintf(stderr, "FAIL: %s\n", what.c_str()); ++failures; }
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) { std::fprintf(stderr, "usage: consumer WORK_DIR\n"); return 2; }
  const std::string work = argv[1], data = GRASPGEN_DATA_DIR;
  try {
    auto hand = graspgen::loadHand(data + "/hands/sah/hand.yaml");
    auto object = graspgen::loadObjectModel(data + "/objects/cylinder.yaml", {}, {});
    graspgen::WorkspaceOptions wo;
    wo.cache_dir = work + "/cache";
    auto workspace = graspgen::buildHandWorkspace(*hand, wo);
    graspgen::PlannerOptions po;
    po.frames = graspgen::FrameKind::Surface;  // 25 chords x 2 rolls
    po.surface.points = 25;
    po.surface.rolls = 2;
    const graspgen::PlannerResult r = graspgen::planGrasps(*object, *hand, *workspace, po);
    check(r.stats.frames == 50, "planned " + std::to_string(r.stats.frames) + " frames, expected 50");

    graspgen::GraspList list;
    list.header.hand_name = hand->name;
    list.header.hand_yaml = hand->yaml_path;
    list.header.object_mesh = object->source;
    list.grasps = r.grasps;
    check(!list.grasps.empty(), "no grasp found in 50 frames (4 expected)");
    const std::string path = work + "/list.yaml";
    std::ofstream(path) << graspgen::graspListYaml(list);
    const graspgen::GraspList back = graspgen::readGraspList(path);
    check(back.grasps.size() == list.grasps.size(), "read back " + std::to_string(back.grasps.size()) + " grasps, wrote " +
                                                        std::to_string(list.grasps.size()));
    for (size_t i = 0; i < back.grasps.size() && i < list.grasps.size(); ++i)
      check(back.grasps[i].frame_index == list.grasps[i].frame_index &&
                (back.grasps[i].X_OP.translation() - list.grasps[i].X_OP.translation()).norm() < 1e-12,
            "grasp " + std::to_string(i + 1) + " differs after reading back");
    // a shipped job reads with its paths inside the installed data folder
    const graspgen::Job job = graspgen::readJob(data + "/config/default.yaml");
    check(job.run.hand_yaml == data + "/hands/sah/hand.yaml", "default job's hand: " + job.run.hand_yaml);
    std::printf("consumer: %s on %s: 50 frames -> %zu grasps, read back %zu\n", hand->name.c_str(),
                object->source.c_str(), list.grasps.size(), back.grasps.size());
  } catch (const graspgen::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return failures ? 1 : 0;
}
