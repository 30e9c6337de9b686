#pragma once
// The hand and object a grasp list was planned with, for the commands that re-check a list.
#include <memory>
#include <string>

#include "graspgen/hand/hand_model.hpp"
#include "graspgen/io/grasp_list.hpp"
#include "graspgen/mesh/object_model.hpp"

namespace graspgen::app {

struct ListModels {
  std::shared_ptr<const HandModel> hand;
  std::shared_ptr<const ObjectModel> object;
};

// loads the hand and the object the list's header names (object at the list's scale); a hand
// whose files changed since the list was made (its digest differs) is refused (Error, bad input)
ListModels loadListModels(const GraspList& list, const std::string& list_path);

}  // namespace graspgen::app
