// mujoco_replay: the independent full-hand replay of a grasp list in MuJoCo, DexGraspBench-style
// (README.md beside this file). Shares no code with lib/graspgen.
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include <CLI/CLI.hpp>
#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include "grasp_list.hpp"
#include "replay.hpp"

namespace {

using namespace replay;

struct Options {
  std::string list, start = "grasp", csv, json, hand_yaml, urdf, object, protocol = "main", model_out;
  int first = 0, threads = 1;
  bool unsealed = false, multiccd = false;
  double shell_depth = 0.002;
  std::vector<double> probe;  // x y z r: report the object pieces this sphere overlaps, replay nothing
};

std::string startName(Start s) { return s == Start::Grasp ? "grasp" : s == Start::Pregrasp ? "pregrasp" : "made-pregrasp"; }

// written beside and renamed over: a reader never sees half a file; "-" is stdout, and a path
// that exists but is no regular file (a pipe, /dev/stdout) is written in place, never replaced
void writeAtomically(const std::string& path, const std::string& text) {
  std::error_code ec;
  if (path == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return;
  }
  const bool in_place = std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec);
  const std::string tmp = in_place ? path : path + ".part";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw InputError(path + ": cannot write the output (does its folder exist?)");
    out << text;
    if (!out.flush()) throw std::runtime_error(path + ": write failed");
  }
  if (!in_place) std::filesystem::rename(tmp, path);
}

std::string csvText(const std::vector<GraspResult>& rs) {
  std::string s = "rank,held,start_penetration,moved_in_mm,squeezed_mm,drift_mm,drift_deg,failed_direction,made_squeeze,warnings\n";
  char buf[256];
  for (const auto& r : rs) {
    std::snprintf(buf, sizeof buf, "%d,%d,%d,%.3f,%.3f,%.3f,%.3f,%s,%d,%d\n", r.rank, r.held ? 1 : 0, r.start_penetration ? 1 : 0,
                  r.moved_in_mm, r.squeezed_mm, r.drift_mm, r.drift_deg, r.failed_direction < 0 ? "" : kLoadDirections[r.failed_direction],
                  r.made_squeeze ? 1 : 0, r.warnings);
    s += buf;
  }
  return s;
}

double round3(double v) { return std::round(v * 1000.0) / 1000.0; }

std::string jsonText(const Options& o, const std::vector<GraspResult>& rs, int held, int moved) {
  nlohmann::ordered_json j;
  j["list"] = o.list;
  j["start"] = o.start;
  j["protocol"] = o.protocol;
  j["grasps"] = nlohmann::ordered_json::array();
  for (const auto& r : rs)
    j["grasps"].push_back({{"rank", r.rank}, {"held", r.held}, {"start_penetration", r.start_penetration},
                           {"moved_in_mm", round3(r.moved_in_mm)}, {"squeezed_mm", round3(r.squeezed_mm)},
                           {"drift_mm", round3(r.drift_mm)}, {"drift_deg", round3(r.drift_deg)},
                           {"failed_direction", r.failed_direction < 0 ? "" : kLoadDirections[r.failed_direction]},
                           {"made_squeeze", r.made_squeeze}, {"warnings", r.warnings}});
  j["summary"] = {{"replayed", rs.size()}, {"held", held}, {"moved_over_10mm", moved}};
  return j.dump(1) + "\n";
}

Protocol protocolFor(const Options& o) {
  Protocol p;
  if (o.protocol == "paper") {  // the BODex paper's version (DexGraspBench branch baseline)
    p.mass = 0.03;
    p.gains.kp = 1.0;
  } else if (o.protocol != "main") {
    throw InputError("--protocol " + o.protocol + ": expected main or paper");
  }
  p.shell_depth = o.shell_depth;
  p.multiccd = o.multiccd;
  return p;
}

int run(const Options& o) {
  const Start start = o.start == "grasp" ? Start::Grasp : o.start == "pregrasp" ? Start::Pregrasp : Start::MadePregrasp;
  GraspListFile list = readGraspList(o.list, o.unsealed);
  if (o.first > 0 && static_cast<std::size_t>(o.first) < list.grasps.size()) list.grasps.resize(o.first);
  if (start == Start::Pregrasp)
    for (const auto& g : list.grasps)
      if (!g.motion.present)
        throw InputError(o.list + ": grasp " + std::to_string(g.rank) +
                         " has no motion (a list of format /2): --start pregrasp replays the list's own pre-grasp; use "
                         "--start made-pregrasp or --start grasp");
  const std::string hand_yaml = o.hand_yaml.empty() ? list.hand_yaml : o.hand_yaml;
  const HandYaml hand = hand_yaml.empty() ? HandYaml{} : readHandYaml(hand_yaml);
  const Replayer replayer(list, hand, o.urdf.empty() ? list.hand_urdf : o.urdf, o.object.empty() ? list.object_mesh : o.object,
                          protocolFor(o));
  if (!o.model_out.empty()) writeAtomically(o.model_out, replayer.modelXml());
  if (!o.probe.empty()) {
    std::printf("probe touches %d object pieces\n", replayer.probe(Vec3(o.probe[0], o.probe[1], o.probe[2]), o.probe[3]));
    return 0;
  }
  std::vector<GraspResult> results(list.grasps.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (std::size_t i; (i = next++) < list.grasps.size();) {
      try {
        results[i] = replayer.run(list.grasps[i], start);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, o.threads); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  int held = 0, moved = 0;
  for (const auto& r : results) held += r.held ? 1 : 0, moved += r.moved_in_mm > 10.0 ? 1 : 0;
  if (!o.csv.empty()) writeAtomically(o.csv, csvText(results));
  if (!o.json.empty()) writeAtomically(o.json, jsonText(o, results, held, moved));
  std::printf("mujoco_replay: %s, MuJoCo %s, start %s, protocol %s%s, object %d prisms\n", o.list.c_str(), mj_versionString(),
              startName(start).c_str(), o.protocol.c_str(), o.multiccd ? " + multiccd" : "", replayer.objectPieces());
  std::printf("held %d/%zu replayed, moved>10mm %d\n", held, results.size(), moved);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"Replays each grasp of a graspgen list in MuJoCo, DexGraspBench-style (independent of graspgen)"};
  app.add_option("list", o.list, "grasp list (.yaml)")->required();
  app.add_option("--start", o.start, "grasp: at the grasp posture; pregrasp: the list's own motion (format /3); "
                                     "made-pregrasp: flexion joints opened 70 %, palm backed 3 cm")
      ->check(CLI::IsMember({"grasp", "pregrasp", "made-pregrasp"}));
  app.add_option("--first", o.first, "replay only the first N grasps");
  app.add_option("--csv", o.csv, "per-grasp results (CSV; - for stdout)");
  app.add_option("--json", o.json, "per-grasp results and the summary (JSON)");
  app.add_option("--threads", o.threads, "grasps replayed at once (results do not depend on it)");
  app.add_option("--protocol", o.protocol, "main: DexGraspBench main (0.1 kg, kp 5); paper: the BODex paper (0.03 kg, kp 1)");
  app.add_option("--hand-yaml", o.hand_yaml, "hand.yaml (default: the list header's)");
  app.add_option("--urdf", o.urdf, "hand URDF (default: the list header's)");
  app.add_option("--object", o.object, "object mesh (default: the list header's; scaled by the header's scale)");
  app.add_option("--shell-depth", o.shell_depth, "object prisms' depth below the surface (m)");
  app.add_option("--model-out", o.model_out, "write the MJCF model built (for a look in MuJoCo's viewer)");
  app.add_option("--probe", o.probe, "X Y Z R: count the object pieces a sphere (object frame) overlaps, replay nothing")
      ->expected(4);
  app.add_flag("--multiccd", o.multiccd, "MuJoCo's multi-point convex collision (several contacts where a flat pad lies on a facet)");
  app.add_flag("--unsealed", o.unsealed, "read a list whose seal does not match (edited on purpose)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    return run(o);
  } catch (const InputError& e) {
    std::fprintf(stderr, "mujoco_replay: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mujoco_replay: internal error: %s\n", e.what());
    return 1;
  }
}
