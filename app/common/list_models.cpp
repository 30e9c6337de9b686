#include "common/list_models.hpp"

#include "graspgen/core/error.hpp"

namespace graspgen::app {

ListModels loadListModels(const GraspList& list, const std::string& list_path) {
  ListModels m;
  m.hand = loadHand(list.header.hand_yaml);
  if (!list.header.hand_digest.empty() && m.hand->digest != list.header.hand_digest)
    throw Error(list_path, "header.hand.digest",
                "the list was made for other hand files than " + list.header.hand_yaml + " holds now",
                "regenerate the list with graspgen");
  m.object = loadObjectModel(list.header.object_mesh, {list.header.object_scale, 0.0}, {});
  return m;
}

}  // namespace graspgen::app
