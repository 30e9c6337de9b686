// graspgen shake LIST.yaml [--out LIST2.yaml] [--keep] [--threads N] [--mass KG] ...: the shake test
// of every grasp of a written list (physics/shake.hpp); writes the list with the verdicts (YAML, and
// CSV beside it) and a summary NAME.shake.json.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <limits>
#include <filesystem>
#include <iostream>

#include "common/command.hpp"
#include "common/list_models.hpp"
#include "graspgen/core/atomic_file.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/core/output_set.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/io/grasp_list.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/physics/shake.hpp"

namespace {

namespace fs = std::filesystem;

// the defaults are the preset's (graspgen: ShakeOptions), as a job's are; a number not given (NaN), time_step
// 0, iterations 0 and settle < 0 leave the preset's value (friction: the list's, unless the preset has its own)
struct ShakeArgs {
  std::string list, out, preset = "graspgen";
  bool keep = false, quiet = false, no_csv = false, details = false, from_grasp = false, fast = false;
  int threads = graspgen::ShakeOptions{}.threads, first = 0;
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  double mass = kUnset, friction = kUnset, torque = kUnset, force = kUnset, stiffness = kUnset, squeeze = kUnset, acceleration = kUnset,
         time_step = 0, approach_speed = kUnset;
  int iterations = 0, settle = -1;
};

// the options: the preset's, the list's friction unless the preset brings its own, then the flags given
graspgen::ShakeOptions shakeOptions(const ShakeArgs& a, const graspgen::GraspList& list) {
  graspgen::ShakeOptions o = graspgen::shakePreset(a.preset, "command line");
  if (!o.preset_friction) {
    o.friction = graspgen::listFriction(list, o.friction);
    o.torsional_friction = graspgen::listTorsionalFriction(list);
  }
  const auto set = [](double& v, double given) {
    if (!std::isnan(given)) v = given;
  };
  set(o.mass, a.mass);
  set(o.friction, a.friction);
  set(o.max_torque, a.torque);
  set(o.max_force, a.force);
  set(o.stiffness, a.stiffness);
  set(o.squeeze_force, a.squeeze);
  set(o.acceleration, a.acceleration);
  set(o.approach_speed, a.approach_speed);
  o.threads = a.threads;
  if (a.time_step > 0) o.time_step = a.time_step;
  if (a.iterations > 0) o.solver_iterations = a.iterations;
  if (a.settle >= 0) o.settle_checks = a.settle;
  o.all_directions = a.details;
  o.from_grasp = a.from_grasp;
  o.fast = a.fast;
  return o;
}

int run(const ShakeArgs& a) {
  fs::path out = a.out.empty() ? fs::path(a.list).replace_extension(".shaken.yaml") : fs::path(a.out);
  if (out.extension() != ".yaml" && out.extension() != ".yml")
    throw graspgen::Error("command line", "--out", "expected a .yaml file, got '" + out.string() + "'",
                          "write e.g. --out list.shaken.yaml (the CSV and summary go beside it)");
  graspgen::GraspList list = graspgen::readGraspList(a.list);
  const graspgen::app::ListModels models = graspgen::app::loadListModels(list, a.list);
  const auto& hand = models.hand;
  const auto& object = models.object;
  const graspgen::ShakeOptions o = shakeOptions(a, list);
  graspgen::checkShakeOptions(o, "command line");
  // the inputs are good (no folder is made for bad ones); one writer of the list, CSV and summary
  // at a time, before the heavy part
  const auto lock = graspgen::lockOutputsOf(out.string());
  const auto t0 = std::chrono::steady_clock::now();
  if (a.first > 0 && list.grasps.size() > size_t(a.first)) list.grasps.resize(size_t(a.first));
  const auto model = graspgen::makeShakeModel(hand, *object, o.mass, o.link_mass);
  const auto outcomes = graspgen::shakeGrasps(*model, list.grasps, o);
  if (a.details)  // per grasp and direction, before --keep drops any
    for (size_t i = 0; i < outcomes.size(); ++i) {
      std::cout << "grasp " << list.grasps[i].rank << " (frame " << list.grasps[i].frame_index << "):";
      if (outcomes[i].replayed)
        std::cout << "  replayed, pushed " << outcomes[i].pushed_mm << " mm on the way in"
                  << (outcomes[i].penetrating ? " (starts in the object)" : "");
      for (size_t d = 0; d < outcomes[i].trials.size(); ++d) {
        const graspgen::ShakeTrial& t = outcomes[i].trials[d];
        if (!t.run) continue;
        std::cout << "  " << graspgen::kShakeDirections[d] << " " << (t.pass ? "hold" : "SLIP") << " " << t.drift_mm
                  << " mm " << t.drift_deg << " deg " << t.speed_mm_s << " mm/s " << t.spin_deg_s << " deg/s " << t.contacts
                  << " pts" << (t.left ? " (left)" : "") << (t.settled ? " (settled)" : "");
      }
      std::cout << "\n";
    }
  const bool replay = graspgen::replaysMotions(list.grasps, o);
  graspgen::ShakeSummary s = graspgen::applyShake(list, outcomes, a.keep);
  s.pushed_limit_mm = o.pushed_limit_mm;
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.threads = o.threads;
  const auto options = graspgen::shakeOptionList(o, replay);
  for (const auto& kv : options) list.header.parameters.emplace_back("shake." + kv.first, kv.second);
  const fs::path csv = fs::path(out).replace_extension(".csv");
  const fs::path json = fs::path(out).replace_extension(".shake.json");
  graspgen::writeFileAtomic(out, graspgen::graspListYaml(list));
  if (!a.no_csv) graspgen::writeFileAtomic(csv, graspgen::graspListCsv(list));
  graspgen::writeFileAtomic(json, graspgen::shakeSummaryJson(s, options, a.list, out.string()));
  if (!a.quiet)
    std::cerr << "graspgen shake: " << s.shaken << " grasps, " << s.passed << " hold, " << s.failed << " slip ("
              << o.mass << " kg, friction " << o.friction << ", " << s.seconds << " s; object " << model->indices.size() / 3
              << " of " << model->triangles_mesh << " triangles, deviation " << 1000 * model->simplify_deviation << " mm)\n";
  if (!a.quiet && s.replayed > 0)
    std::cerr << "graspgen shake: " << s.replayed << " replayed from their motion, " << s.pushed << " pushed the object more than "
              << o.pushed_limit_mm << " mm on the way in\n";
  std::cout << a.list << ": " << s.passed << " of " << s.shaken << " grasps hold\nwrote:\n  " << out.string() << "\n";
  if (!a.no_csv) std::cout << "  " << csv.string() << "\n";
  std::cout << "  " << json.string() << "\n";
  return 0;
}

graspgen::app::Register reg({"shake", "physics test of every grasp of a list: does it hold the object?", [](CLI::App& app) {
  auto a = std::make_shared<ShakeArgs>();
  app.add_option("list", a->list, "grasp list (YAML written by graspgen)")->required();
  app.add_option("--out", a->out, "output list (YAML; CSV and .shake.json beside it); default LIST.shaken.yaml");
  app.add_flag("--keep", a->keep, "write only the grasps that hold (ranks renumbered)");
  app.add_option("--threads", a->threads, "worker threads (0 = all cores)")->capture_default_str();
  app.add_option("--preset", a->preset, "load protocol: graspgen or dexgraspbench (docs/physics-check.md); the options below override it")
      ->capture_default_str();
  app.add_option("--mass", a->mass, "object mass in kg (graspgen: 0.2)");
  app.add_option("--friction", a->friction, "friction coefficient (default: the list's; dexgraspbench: 0.6)");
  app.add_option("--torque", a->torque, "torque limit of the revolute joints' springs in N m (graspgen: 1)");
  app.add_option("--force", a->force, "force limit of the prismatic joints' springs (a gripper's fingers) in N (graspgen: 20)");
  app.add_option("--stiffness", a->stiffness, "joint spring of the finger drives in N m/rad (graspgen: 10)");
  app.add_option("--squeeze", a->squeeze, "squeeze force per touching finger in N, grasps without a squeeze posture (graspgen: 5)");
  app.add_option("--acceleration", a->acceleration, "load in m/s^2 (graspgen: 9.81)");
  app.add_option("--approach-speed", a->approach_speed, "palm speed of a replayed approach in m/s (graspgen: 0.25)");
  app.add_flag("--from-grasp", a->from_grasp, "start every grasp at its grasp posture, as lists without motions (no replay)");
  app.add_flag("--fast", a->fast, "the fast protocol: trials weakest direction first, a trial ends at its first calm check (docs/physics-check.md)");
  app.add_option("--time-step", a->time_step, "simulation time step in s (default: ShakeOptions)");
  app.add_option("--iterations", a->iterations, "constraint solver iterations per step (default: ShakeOptions)");
  app.add_option("--settle", a->settle, "end a trial after N calm checks in a row under the full load (0 = never)");
  app.add_option("--first", a->first, "shake (and write) only the first N grasps of the list (0 = all)")->check(CLI::NonNegativeNumber);
  app.add_flag("--no-csv", a->no_csv, "write no CSV");
  app.add_flag("--details", a->details, "run and print every trial (direction, verdict, drift, contact points); without it a grasp stops at its first failed direction");
  app.add_flag("--quiet", a->quiet, "no summary on stderr");
  return [a] { return run(*a); };
}});

}  // namespace
