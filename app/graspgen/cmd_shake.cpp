// graspgen shake LIST.yaml [--out LIST2.yaml] [--keep] [--threads N] [--mass KG] ...: the shake test
// of every grasp of a written list (physics/shake.hpp); writes the list with the verdicts (YAML, and
// CSV beside it) and a summary NAME.shake.json.
#include <CLI/CLI.hpp>
#include <chrono>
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

// the defaults are the shake test's (ShakeOptions), as a job's are; friction < 0, time_step 0,
// iterations 0 and settle < 0 leave the list's friction and ShakeOptions' own values
struct ShakeArgs {
  std::string list, out;
  bool keep = false, quiet = false, no_csv = false, details = false;
  int threads = graspgen::ShakeOptions{}.threads, first = 0;
  double mass = graspgen::ShakeOptions{}.mass, friction = -1, torque = graspgen::ShakeOptions{}.max_torque,
         stiffness = graspgen::ShakeOptions{}.stiffness, squeeze = graspgen::ShakeOptions{}.squeeze_force,
         acceleration = graspgen::ShakeOptions{}.acceleration, time_step = 0;
  int iterations = 0, settle = -1;
};

int run(const ShakeArgs& a) {
  fs::path out = a.out.empty() ? fs::path(a.list).replace_extension(".shaken.yaml") : fs::path(a.out);
  if (out.extension() != ".yaml" && out.extension() != ".yml")
    throw graspgen::Error("command line", "--out", "expected a .yaml file, got '" + out.string() + "'",
                          "write e.g. --out list.shaken.yaml (the CSV and summary go beside it)");
  graspgen::GraspList list = graspgen::readGraspList(a.list);
  const graspgen::app::ListModels models = graspgen::app::loadListModels(list, a.list);
  const auto& hand = models.hand;
  const auto& object = models.object;
  graspgen::ShakeOptions o;
  o.mass = a.mass;
  o.friction = a.friction >= 0 ? a.friction : graspgen::listFriction(list, o.friction);
  o.torsional_friction = graspgen::listTorsionalFriction(list);
  o.max_torque = a.torque;
  o.stiffness = a.stiffness;
  o.squeeze_force = a.squeeze;
  o.acceleration = a.acceleration;
  o.threads = a.threads;
  if (a.time_step > 0) o.time_step = a.time_step;
  if (a.iterations > 0) o.solver_iterations = a.iterations;
  if (a.settle >= 0) o.settle_checks = a.settle;
  o.all_directions = a.details;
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
      for (size_t d = 0; d < outcomes[i].trials.size(); ++d) {
        const graspgen::ShakeTrial& t = outcomes[i].trials[d];
        if (!t.run) continue;
        std::cout << "  " << graspgen::kShakeDirections[d] << " " << (t.pass ? "hold" : "SLIP") << " " << t.drift_mm
                  << " mm " << t.drift_deg << " deg " << t.speed_mm_s << " mm/s " << t.spin_deg_s << " deg/s " << t.contacts
                  << " pts" << (t.left ? " (left)" : "") << (t.settled ? " (settled)" : "");
      }
      std::cout << "\n";
    }
  graspgen::ShakeSummary s = graspgen::applyShake(list, outcomes, a.keep);
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.threads = o.threads;
  for (const auto& kv : graspgen::shakeOptionList(o)) list.header.parameters.emplace_back("shake." + kv.first, kv.second);
  const fs::path csv = fs::path(out).replace_extension(".csv");
  const fs::path json = fs::path(out).replace_extension(".shake.json");
  graspgen::writeFileAtomic(out, graspgen::graspListYaml(list));
  if (!a.no_csv) graspgen::writeFileAtomic(csv, graspgen::graspListCsv(list));
  graspgen::writeFileAtomic(json, graspgen::shakeSummaryJson(s, graspgen::shakeOptionList(o), a.list, out.string()));
  if (!a.quiet)
    std::cerr << "graspgen shake: " << s.shaken << " grasps, " << s.passed << " hold, " << s.failed << " slip ("
              << o.mass << " kg, friction " << o.friction << ", " << s.seconds << " s; object " << model->indices.size() / 3
              << " of " << model->triangles_mesh << " triangles, deviation " << 1000 * model->simplify_deviation << " mm)\n";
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
  app.add_option("--mass", a->mass, "object mass in kg")->capture_default_str();
  app.add_option("--friction", a->friction, "friction coefficient (default: the list's)");
  app.add_option("--torque", a->torque, "torque limit of the joint springs in N m")->capture_default_str();
  app.add_option("--stiffness", a->stiffness, "joint spring of the finger drives in N m/rad")->capture_default_str();
  app.add_option("--squeeze", a->squeeze, "squeeze force per touching finger in N")->capture_default_str();
  app.add_option("--acceleration", a->acceleration, "load in m/s^2")->capture_default_str();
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
