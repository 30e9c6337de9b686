#include "graspgen/mesh/object_spec.hpp"

#include <filesystem>

#include "graspgen/core/error.hpp"
#include "graspgen/io/yaml_reader.hpp"

namespace graspgen {

bool isObjectSpecPath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".yaml" || ext == ".yml";
}

ObjectSpec readObjectSpec(const std::string& path) {
  namespace fs = std::filesystem;
  YamlMap y = YamlMap::load(path);
  ObjectSpec spec;
  spec.path = path;
  const std::string mesh = y.requiredText("mesh");
  if (mesh.empty()) throw Error(path, y.where("mesh"), "expected a mesh path, got an empty value", "write mesh: <file>");
  fs::path p(mesh);
  if (p.is_relative()) p = fs::absolute(fs::path(path)).parent_path() / p;
  spec.mesh_path = p.lexically_normal().string();
  if (y.has("scale") && y.has("target_size"))
    throw Error(path, y.where("target_size"), "expected either scale or target_size, got both", "keep one of them");
  spec.load.scale = y.number("scale", 1.0, 1e-12, 1e12);
  spec.load.target_size = y.number("target_size", 0.0, 1e-6, 1e3);
  if (y.has("scale") && !(spec.load.scale > 0.0))
    throw Error(path, y.where("scale"), "expected a positive scale", "write e.g. scale: 0.001");
  spec.description = y.text("description", "");
  y.rejectUnknown();
  return spec;
}

}  // namespace graspgen
