// loadMesh runs assimp in a child process: a file that makes assimp block or spin ends the child
// at its budget and comes back as a BadInput error naming the file; graspgen goes on.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <optional>

#include "../test_temp.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/mesh/mesh_io.hpp"

using namespace graspgen;

namespace {
void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// loadMesh(path) must fail with a BadInput Error naming path; returns it (nothing if none came)
std::optional<Error> loadMeshError(const std::string& path, const char* if_accepted) {
  try {
    loadMesh(path);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_EQ(e.file(), path);
    return e;
  }
  ADD_FAILURE() << if_accepted;
  return std::nullopt;
}
}  // namespace

TEST(MeshIsolation, ObjWhoseMaterialFileIsAFifoIsRefusedWithinTheBudget) {
  // the OBJ itself is a plain regular file; assimp opens its material library, a FIFO that no one
  // writes: in-process this blocks forever
  ASSERT_EQ(::setenv("GRASPGEN_MESH_CPU_SECONDS", "1", 1), 0);
  const auto d = test::scratchDir("mesh_fifo");
  ASSERT_EQ(::mkfifo((d / "pipe.mtl").c_str(), 0600), 0);
  const std::string obj = (d / "tri.obj").string();
  writeText(obj, "mtllib pipe.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const auto t0 = std::chrono::steady_clock::now();
  const auto e = loadMeshError(obj, "a blocked assimp was not stopped");
  ASSERT_TRUE(e);
  EXPECT_NE(e->problem().find("assimp exceeded its wall-time budget"), std::string::npos) << e->what();
  // budget: 2 x (1 s + 2 s/MiB) + 2 s of wall time
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
  ::unsetenv("GRASPGEN_MESH_CPU_SECONDS");
  // the same OBJ without the material line loads (the child answers normally)
  writeText(obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const LoadedMesh m = loadMesh(obj);
  EXPECT_EQ(m.mesh.triangles.size(), 1u);
  EXPECT_EQ(m.mesh.vertices.size(), 3u);
}

TEST(MeshIsolation, ErrorsRaisedInTheChildKeepTheirMessage) {
  // assimp refuses the file inside the child; the Error (file, problem, fix) arrives intact
  const auto d = test::scratchDir("mesh_junk");
  const std::string path = (d / "junk.3ds").string();
  writeText(path, "this is no 3DS file at all, just text\n");
  const auto e = loadMeshError(path, "junk was accepted");
  ASSERT_TRUE(e);
  EXPECT_NE(e->problem().find("expected a mesh file assimp can read"), std::string::npos) << e->what();
  EXPECT_NE(e->fix().find("convert it to"), std::string::npos) << e->what();
}
