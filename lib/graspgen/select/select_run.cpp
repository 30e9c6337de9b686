#include "graspgen/select/select_run.hpp"

#include "graspgen/select/selector.hpp"

#include <cmath>
#include <filesystem>
#include <thread>

#include "graspgen/core/atomic_file.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/core/output_set.hpp"
#include "graspgen/io/grasp_list.hpp"
#include "graspgen/mesh/mesh_io.hpp"
#include "graspgen/mesh/object_spec.hpp"
#include "graspgen/select/select_output.hpp"

namespace graspgen {

double ringReachGap(const RobotModel& robot, const RingSpec& ring, const Vec3& p_WO,
                    const std::vector<Vec3>& p_W_flange) {
  if (p_W_flange.empty()) return 0.0;
  // bounding sphere of the targets (centre = mean)
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : p_W_flange) c += p;
  c /= double(p_W_flange.size());
  double rho = 0;
  for (const Vec3& p : p_W_flange) rho = std::max(rho, (p - c).norm());
  // the first joint's origin in the mobile base frame
  const ArmModel& A = *robot.arm;
  const Pose X = firstJointFrame(A, robot.X_MA);
  const Vec3 t = X.translation();
  const double t_xy = std::hypot(t.x(), t.y());
  // dense grid over radius, angle and yaw; the grid error bound is subtracted
  const int nr = 32, na = 360, ny = ring.yaw == YawPolicy::Random ? 72 : 9;
  const double dr = (ring.outer_radius - ring.inner_radius) / (nr - 1), da = 2 * M_PI / na;
  const double yaw_span = ring.yaw == YawPolicy::Random ? 2 * M_PI : 2 * ring.yaw_jitter;
  const double dy = ny > 1 ? yaw_span / (ny - 1) : 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < nr; ++i) {
    const double r = ring.inner_radius + i * dr;
    for (int k = 0; k < na; ++k) {
      const double th = k * da;
      const Vec3 b(p_WO.x() + r * std::cos(th), p_WO.y() + r * std::sin(th), ring.base_height);
      for (int m = 0; m < ny; ++m) {
        const double yaw = ring.yaw == YawPolicy::Random ? m * dy : th + M_PI - ring.yaw_jitter + m * dy;
        const Vec3 p = b + Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * t;
        best = std::min(best, (p - c).norm());
      }
    }
  }
  const double grid_error = 0.5 * dr + (ring.outer_radius + t_xy) * 0.5 * da + t_xy * 0.5 * dy;
  return best - rho - grid_error;
}

namespace {

// the grasp list, checked to be made for the robot's hand
GraspList readListFor(const SelectJob& job, const HandModel& H) {
  if (!std::filesystem::exists(job.grasps) && !std::filesystem::is_symlink(job.grasps))
    throw Error(job.path, "key 'grasps'", "expected an existing grasp list, got '" + job.grasps + "'",
                "run graspgen first or fix the path (relative to the selection file)");
  GraspList list = readGraspList(job.grasps);
  if (list.header.hand_name != H.name || list.header.hand_digest != H.digest)
    throw Error(job.grasps, "header.hand",
                "expected a list made for hand '" + H.name + "' (digest " + H.digest + ", " + H.yaml_path + "), got hand '" +
                    list.header.hand_name + "' (digest " + list.header.hand_digest + ")",
                "regenerate the list with graspgen for the robot's hand, or use the robot that carries that hand");
  return list;
}

// the object: the mesh the list was planned on, with its scale
LoadedMesh loadListObject(const GraspList& list) {
  std::string mesh_path = list.header.object_mesh;
  if (isObjectSpecPath(mesh_path)) mesh_path = readObjectSpec(mesh_path).mesh_path;
  MeshLoadOptions load;
  load.scale = list.header.object_scale;
  return loadMesh(mesh_path, load);
}

// reachability from the ring at all
void checkRingReach(const SelectJob& job, const RobotModel& robot, const GraspList& list) {
  std::vector<Vec3> flanges;
  const Pose X_PF = robot.X_FP.inverse();
  for (const Grasp& g : list.grasps) flanges.push_back((job.X_WO * g.X_OP * X_PF).translation());
  const double gap = ringReachGap(robot, job.ring, job.X_WO.translation(), flanges);
  if (gap > robot.reach)
    throw Error(job.path, "key 'ring'",
                "the object is out of reach from every ring pose: the arm reaches " + std::to_string(robot.reach) +
                    " m from its first joint, the nearest grasp is at least " + std::to_string(gap) + " m away",
                "bring the ring closer to the object (smaller radii) or the object closer to the ring");
}

void writeOutputs(const SelectRunReport& rep, const RobotModel& robot, const Scene& scene, const TriangleMesh& object,
                  OutputSet& outputs) {
  const SelectJob& job = rep.job;
  SelectOutputInfo info;
  info.selection = job.path;
  info.grasps = job.grasps;
  info.robot = job.robot;
  info.scene = job.scene;
  info.hand_name = robot.hand->name;
  info.hand_digest = robot.hand->digest;
  info.seed = job.seed;
  info.message = rep.message;
  writeFileAtomic(outputs.stage(".yaml"), solutionsYaml(rep.result, info));
  writeFileAtomic(outputs.stage(".csv"), solutionsCsv(rep.result));
  writeFileAtomic(outputs.stage(".summary.json"), summaryJson(rep.result, info));
  if (!rep.result.solutions.empty())
    writePly(outputs.stage(".scene.ply"), sceneMesh(robot, scene, object, job.X_WO, rep.result.solutions.front()));
}

}  // namespace

SelectRunReport runSelection(const std::string& selection_path, const SelectOverrides& ov, const std::atomic<bool>* cancel) {
  SelectRunReport rep;
  SelectJob& job = rep.job;
  job = readSelectJob(selection_path);
  if (ov.threads) job.threads = *ov.threads;
  if (ov.seed) job.seed = *ov.seed;
  if (ov.out_dir) job.out_dir = *ov.out_dir;
  if (job.threads <= 0) job.threads = int(std::max(1u, std::thread::hardware_concurrency()));

  // the output folder is checked before any heavy work; the outputs replace the previous set
  OutputSet outputs(job.out_dir, job.out_name, [](const std::string& s) {
    return s == ".yaml" || s == ".csv" || s == ".summary.json" || s == ".scene.ply";
  });
  const auto robot = loadRobot(job.robot);
  const GraspList list = readListFor(job, *robot->hand);
  const Scene scene = loadScene(job.scene);
  const LoadedMesh object = loadListObject(list);
  checkRingReach(job, *robot, list);

  SelectProblem P;
  P.robot = robot;
  P.scene = &scene;
  P.grasps = &list;
  P.grasps_path = job.grasps;
  P.object = meshShape(object.mesh);
  P.X_WO = job.X_WO;
  SelectOptions O = job;  // the selection's keys are the selector's options
  O.cancel = cancel;
  rep.result = selectGrasps(P, O);
  rep.message = verdict(rep.result);

  writeOutputs(rep, *robot, scene, object.mesh, outputs);
  rep.outputs = outputs.commit();
  return rep;
}

}  // namespace graspgen
