// graspgen verify LIST.yaml: re-checks every grasp of a written list from its stored numbers
// (joints by name, FK, contacts on the surface, no collision or buried link, force closure).
#include <CLI/CLI.hpp>
#include <iostream>

#include "common/command.hpp"
#include "common/list_models.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/grasp/grasp_verify.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/io/grasp_list.hpp"
#include "graspgen/job/job_file.hpp"
#include "graspgen/io/number_format.hpp"
#include "graspgen/mesh/object_model.hpp"

namespace {

struct VerifyArgs {
  std::string list;
  bool quiet = false;
  bool unsealed = false;
};

int run(const VerifyArgs& a) {
  const graspgen::GraspList list = graspgen::readGraspList(a.list, a.unsealed);
  const graspgen::app::ListModels models = graspgen::app::loadListModels(list, a.list);
  const auto& hand = models.hand;
  const auto& object = models.object;
  // the list's stability parameters (checked by the reader with the job's ranges); a list without
  // them was planned with the planner's defaults
  const graspgen::StabilityKeys k = graspgen::listStability(list.header, a.list, graspgen::plannerStability());
  graspgen::VerifyOptions o;
  o.friction = k.friction;
  o.cone_edges = k.cone_edges;
  o.min_contacts = k.min_contacts;
  o.torsional_friction = k.torsional_friction;
  int bad = 0;
  for (const auto& g : list.grasps) {
    const graspgen::GraspCheck c = graspgen::verifyGrasp(*object, *hand, g, o);
    if (c.ok) continue;
    ++bad;
    if (!a.quiet)
      for (const auto& p : c.problems) std::cout << "grasp " << g.rank << " (frame " << g.frame_index << "): " << p << "\n";
  }
  std::cout << a.list << ": " << list.grasps.size() - bad << " of " << list.grasps.size() << " grasps pass\n";
  return bad ? 3 : 0;
}

graspgen::app::Register reg({"verify", "re-check every grasp of a list (exit 3 if any fails)", [](CLI::App& app) {
  auto a = std::make_shared<VerifyArgs>();
  app.add_option("list", a->list, "grasp list (YAML written by graspgen)")->required();
  app.add_flag("--quiet", a->quiet, "only the final count");
  app.add_flag("--unsealed", a->unsealed, "re-check a list edited after graspgen wrote it (its digest no longer matches)");
  return [a] { return run(*a); };
}});

}  // namespace
