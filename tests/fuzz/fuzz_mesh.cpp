// libFuzzer harness: the mesh loader (mesh_io.cpp, mesh_precheck.cpp, assimp in its child process)
// and the validation of the object model, for every format graspgen accepts: the first byte picks
// the extension, the rest is the file. assimp's own crashes and hangs end its child process and
// come back as BadInput errors; with GRASPGEN_FUZZ_CHILD_FAILURES=DIR set, each such input is also
// written to DIR (they are kept as regression inputs: tests/fuzz/regressions/mesh/child_*).
#include <cstdlib>
#include <cstring>
#include <functional>

#include "fuzz_common.hpp"
#include "graspgen/mesh/mesh_io.hpp"
#include "graspgen/mesh/mesh_validation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* kExt[] = {".stl", ".obj", ".ply", ".off", ".3ds", ".dae", ".gltf", ".glb"};
  if (size == 0) return 0;
  const std::string ext = kExt[data[0] % 8];
  const std::string p = fuzz::writeFile("mesh" + ext, reinterpret_cast<const char*>(data) + 1, size - 1);
  fuzz::expectReturnOrBadInput([&] {
    try {
      graspgen::LoadedMesh m = graspgen::loadMesh(p);
      graspgen::validateAndRepair(m.mesh, p);
    } catch (const graspgen::Error& e) {
      const char* dir = std::getenv("GRASPGEN_FUZZ_CHILD_FAILURES");
      if (dir && *dir && (e.problem().rfind("assimp crashed", 0) == 0 || e.problem().rfind("assimp exceeded", 0) == 0)) {
        const std::string name = std::string(dir) + "/child_" +
                                 std::to_string(std::hash<std::string>{}(std::string(reinterpret_cast<const char*>(data), size))) +
                                 ext + ".bin";
        if (std::FILE* f = std::fopen(name.c_str(), "wb")) {
          std::fwrite(data, 1, size, f);
          std::fclose(f);
        }
        std::fprintf(stderr, "fuzz: %s\n", e.problem().c_str());
      }
      throw;
    }
  });
  return 0;
}
