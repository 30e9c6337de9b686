#include "graspgen/io/stability_keys.hpp"

#include "graspgen/io/grasp_list.hpp"
#include "graspgen/io/yaml_reader.hpp"

namespace graspgen {

StabilityKeys readStabilityKeys(YamlMap& m, const StabilityKeys& fallback) {
  StabilityKeys k;
  k.friction = m.number("friction", fallback.friction, 0.0, kFrictionMax);
  k.cone_edges = int(m.integer("cone_edges", fallback.cone_edges, kConeEdgesMin, kConeEdgesMax));
  k.min_contacts = int(m.integer("min_contacts", fallback.min_contacts, kMinContactsMin, kMinContactsMax));
  k.torsional_friction = m.number("torsional_friction", fallback.torsional_friction, 0.0, kTorsionalFrictionMax);
  return k;
}

StabilityKeys listStability(const GraspListHeader& header, const std::string& file, const StabilityKeys& fallback) {
  YAML::Node keys(YAML::NodeType::Map);
  for (const auto& [k, v] : header.parameters)
    if (!keys[k]) keys[k] = v;
  YamlMap m(keys, file, "header.parameters");
  return readStabilityKeys(m, fallback);
}

}  // namespace graspgen
