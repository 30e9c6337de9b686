// bench_load_capacity LIST.yaml [REPEAT]: the load capacity (grasp/load_capacity.hpp) of every grasp
// of a list under the variants of scripts/quality_study.sh, with the list's shake verdict, one
// line per grasp (TSV), and the CPU per grasp of the default variant on stderr. The load and the
// torque limit are the list's shake.* parameters (else the shake's defaults), the centre of mass
// the shake's.
#include <algorithm>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <string>

#include "graspgen/grasp/load_capacity.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/io/grasp_list.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/physics/mass_properties.hpp"
#include "graspgen/physics/shake.hpp"

using namespace graspgen;

namespace {

double parameter(const GraspList& list, const std::string& key, double fallback) {
  for (const auto& [k, v] : list.header.parameters)
    if (k == key) return std::stod(v);
  return fallback;
}

double cpuSeconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

int run(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: bench_load_capacity LIST.yaml [REPEAT]\n";
    return 2;
  }
  const GraspList list = readGraspList(argv[1]);
  const int repeat = argc > 2 ? std::max(1, std::stoi(argv[2])) : 1;
  const auto hand = loadHand(list.header.hand_yaml);
  const auto object = loadObjectModel(list.header.object_mesh, {list.header.object_scale, 0.0}, {});
  const ShakeOptions so;
  LoadCapacityOptions base;
  base.friction = listFriction(list, so.friction);
  base.torsional_friction = listTorsionalFriction(list);
  base.mass = parameter(list, "shake.mass", so.mass);
  base.acceleration = parameter(list, "shake.acceleration", so.acceleration);
  base.max_torque = parameter(list, "shake.max_torque", so.max_torque);
  base.has_com = true;
  base.com_O = massProperties(object->mesh, object->report.closed, base.mass).com_O;
  // the variants: name and options
  std::vector<std::pair<std::string, LoadCapacityOptions>> variants{{"base", base}};
  auto add = [&](const std::string& name, auto change) {
    LoadCapacityOptions o = base;
    change(o);
    variants.emplace_back(name, o);
  };
  add("cone8", [](LoadCapacityOptions& o) { o.cone_edges = 8; });
  add("fn10", [](LoadCapacityOptions& o) { o.max_normal_force = 10.0; });
  add("box_com", [](LoadCapacityOptions& o) { o.has_com = false; });
  add("torque05", [](LoadCapacityOptions& o) { o.max_torque *= 0.5; });
  std::cout << "rank\tframe\tshaken\tpass\tdrift_mm\tepsilon_fine\tcurvature_quality\trobustness\tcontacts";
  for (const auto& v : variants) std::cout << "\t" << v.first;
  std::cout << "\n";
  std::vector<std::vector<double>> values(variants.size());
  double cpu = 0;
  for (size_t k = 0; k < variants.size(); ++k) {
    const double t0 = cpuSeconds();
    for (int r = 0; r < repeat; ++r)
      for (const Grasp& g : list.grasps) {
        const double a = loadCapacity(*hand, *object, g, variants[k].second);
        if (r == 0) values[k].push_back(a);
      }
    if (k == 0) cpu = cpuSeconds() - t0;
  }
  for (size_t i = 0; i < list.grasps.size(); ++i) {
    const Grasp& g = list.grasps[i];
    const GraspHolding& h = g.holding;
    std::cout << g.rank << "\t" << g.frame_index << "\t" << h.shaken << "\t" << h.shake_pass << "\t" << h.shake_drift_mm << "\t"
              << h.epsilon_fine << "\t" << g.curvature_quality << "\t" << h.robustness << "\t" << g.contact_count;
    for (const auto& v : values) std::cout << "\t" << v[i];
    std::cout << "\n";
  }
  std::cerr << argv[1] << ": " << list.grasps.size() << " grasps, load capacity " << std::fixed << std::setprecision(1)
            << 1e6 * cpu / double(std::max<size_t>(1, list.grasps.size()) * size_t(repeat)) << " us CPU per grasp\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "bench_load_capacity: " << e.what() << "\n";
    return 2;
  }
}
