// libFuzzer harness: the mesh loader (mesh_io.cpp, mesh_precheck.cpp, assimp) and the
// validation of the object model, for every format graspgen accepts: the first byte picks the
// extension, the rest is the file.
#include "fuzz_common.hpp"
#include "graspgen/mesh/mesh_io.hpp"
#include "graspgen/mesh/mesh_validation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* kExt[] = {".stl", ".obj", ".ply", ".off", ".3ds", ".dae", ".gltf", ".glb"};
  if (size == 0) return 0;
  const std::string ext = kExt[data[0] % 8];
  const std::string p = fuzz::writeFile("mesh" + ext, reinterpret_cast<const char*>(data) + 1, size - 1);
  fuzz::expectReturnOrBadInput([&] {
    graspgen::LoadedMesh m = graspgen::loadMesh(p);
    graspgen::validateAndRepair(m.mesh, p);
  });
  return 0;
}
