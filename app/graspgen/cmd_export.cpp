// graspgen export LIST.yaml --format moveit|dexgraspbench --out FILE: a list's grasps with their
// motions for a robot stack (lib/graspgen/io/format/exports.md). moveit: a YAML list of
// moveit_msgs/Grasp (io/export_moveit.hpp); dexgraspbench: the benchmark's .npy (a pickled dict),
// written by the Python module (python3 -m graspgen.export) with numpy, which this runs.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "common/command.hpp"
#include "graspgen/core/atomic_file.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/core/output_set.hpp"
#include "graspgen/io/export_moveit.hpp"
#include "graspgen/io/grasp_list.hpp"

namespace {

namespace fs = std::filesystem;

struct ExportArgs {
  std::string list, format, out, object_path;
  graspgen::MoveitExportOptions moveit;
};

int moveit(const ExportArgs& a) {
  if (fs::path(a.out).extension() != ".yaml" && fs::path(a.out).extension() != ".yml")
    throw graspgen::Error(a.out, "--out", "expected a .yaml file name", "write e.g. --out mug_sah.moveit.yaml");
  const graspgen::GraspList list = graspgen::readGraspList(a.list);
  const std::string text = graspgen::moveitGraspsYaml(list, a.list, a.moveit);
  const auto lock = graspgen::lockOutputsOf(a.out);
  graspgen::writeFileAtomic(a.out, text);
  std::cout << a.out << ": " << list.grasps.size() << " moveit_msgs/Grasp (frame '" << a.moveit.frame_id << "')\n";
  return 0;
}

// the folder of the Python module beside this executable: the build tree's build/python, or the
// installed lib[/ARCH]/python3/dist-packages; "" when neither holds graspgen/__init__.py
std::string modulePath() {
  std::error_code ec;
  const fs::path bin = fs::read_symlink("/proc/self/exe", ec).parent_path();
  if (ec) return {};
  std::vector<fs::path> candidates = {bin / ".." / "python", bin / ".." / "lib" / "python3" / "dist-packages"};
  for (const auto& e : fs::directory_iterator(bin / ".." / "lib", ec)) candidates.push_back(e.path() / "python3" / "dist-packages");
  for (const fs::path& c : candidates)
    if (fs::is_regular_file(c / "graspgen" / "__init__.py", ec)) return fs::weakly_canonical(c, ec).string();
  return {};
}

// replaces this process by python3 -m graspgen.export (its exit code: 0, 2 bad input, 1 internal)
int dexgraspbench(const ExportArgs& a) {
  const std::string module = modulePath();
  if (!module.empty()) {
    const char* old = std::getenv("PYTHONPATH");
    const std::string path = module + (old && *old ? std::string(":") + old : std::string());
    setenv("PYTHONPATH", path.c_str(), 1);
  }
  // GRASPGEN_PYTHON, else Debian's interpreter (numpy from python3-numpy belongs to it), else PATH's
  const char* env = std::getenv("GRASPGEN_PYTHON");
  const std::string python = env && *env ? env : fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::vector<std::string> args = {python, "-m", "graspgen.export", a.list, "--format", "dexgraspbench", "--out", a.out};
  if (!a.object_path.empty()) args.insert(args.end(), {"--object-path", a.object_path});
  std::vector<char*> argv;
  for (std::string& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  std::cout.flush();
  execvp(argv[0], argv.data());
  throw graspgen::Error(python, "", std::string("cannot run the Python interpreter: ") + std::strerror(errno),
                        "install python3 and python3-numpy (scripts/setup.sh), build the Python module, or set GRASPGEN_PYTHON",
                        graspgen::ErrorKind::Internal);
}

int run(const ExportArgs& a) {
  if (fs::absolute(a.out).lexically_normal() == fs::absolute(a.list).lexically_normal())
    throw graspgen::Error(a.out, "--out", "the output would overwrite the input list", "give another file name");
  return a.format == "moveit" ? moveit(a) : dexgraspbench(a);
}

graspgen::app::Register reg({"export", "write a list's grasps and motions for MoveIt (moveit_msgs/Grasp) or DexGraspBench (.npy)", [](CLI::App& app) {
  auto a = std::make_shared<ExportArgs>();
  app.add_option("list", a->list, "grasp list (YAML of format /3 with motions, written by graspgen)")->required();
  app.add_option("--format", a->format, "moveit or dexgraspbench")->required()->check(CLI::IsMember({"moveit", "dexgraspbench"}));
  app.add_option("--out", a->out, "moveit: FILE.yaml; dexgraspbench: FILE.npy (all grasps) or a folder (one .npy per grasp)")->required();
  app.add_option("--frame-id", a->moveit.frame_id, "moveit: the object's frame id and collision object id (default object)");
  app.add_option("--posture-seconds", a->moveit.posture_seconds, "moveit: time_from_start of each posture point (s, default 1)");
  app.add_option("--min-fraction", a->moveit.min_fraction, "moveit: min_distance / desired_distance of approach and retreat (default 1)");
  app.add_option("--object-path", a->object_path, "dexgraspbench: obj_path (the object's MeshProcess folder; default: the list's mesh)");
  return [a] { return run(*a); };
}});

}  // namespace
