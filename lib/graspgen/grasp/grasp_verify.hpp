#pragma once
// An after-the-fact check of a written grasp, from its stored numbers alone (joints by name,
// palm pose, contacts): what an independent checker will ask of every grasp graspgen writes.
#include <string>
#include <vector>

#include "graspgen/io/grasp_list.hpp"

namespace graspgen {

struct ObjectModel;
struct HandModel;

struct VerifyOptions {
  double contact_tolerance = 1e-3;  // |fingertip centre - contact| may differ from the radius by this (m)
  double friction = 0.5;
  int cone_edges = 8;
  int min_contacts = 3;
};

struct GraspCheck {
  bool ok = true;
  std::vector<std::string> problems;  // one line per failed check
};

GraspCheck verifyGrasp(const ObjectModel& object, const HandModel& hand, const Grasp& g, const VerifyOptions& options);

}  // namespace graspgen
