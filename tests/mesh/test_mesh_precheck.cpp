// The checks before assimp (mesh/mesh_precheck.hpp) against the PLY format's own rules, on files
// written out by hand: a face's vertex indices lie in [0, vertex count); only a triangle strip
// may hold -1 (it separates strips); a body shorter than its header promises is refused.
#include <gtest/gtest.h>

#include <string>

#include "graspgen/core/error.hpp"
#include "graspgen/mesh/mesh_precheck.hpp"

using namespace graspgen;

namespace {

// an ASCII PLY of 3 vertices and one list element (face or tristrips) holding `indices`
std::string ply(const std::string& element, const std::string& indices, int count = 3) {
  return "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element " + element + " 1\nproperty list uchar int vertex_indices\nend_header\n"
         "0 0 0\n1 0 0\n0 1 0\n" + std::to_string(count) + " " + indices + "\n";
}

// the problem precheckMeshFile reports, "" when it accepts the bytes
std::string problem(const std::string& bytes) {
  try {
    precheckMeshFile("m.ply", bytes);
  } catch (const Error& e) {
    return e.problem();
  }
  return "";
}

}  // namespace

TEST(MeshPrecheck, FaceIndicesInRangeAreAccepted) {
  EXPECT_EQ(problem(ply("face", "0 1 2")), "");
  EXPECT_EQ(problem(ply("tristrips", "0 1 2")), "");
}

TEST(MeshPrecheck, AFaceIndexEqualToTheVertexCountIsRefused) {
  // 3 vertices: index 3 is one past the last
  EXPECT_NE(problem(ply("face", "0 1 3")).find("vertex indices in [0, 3)"), std::string::npos);
}

TEST(MeshPrecheck, MinusOneSeparatesStripsButIsNoFaceIndex) {
  EXPECT_EQ(problem(ply("tristrips", "0 1 2 -1 0 1 2", 7)), "");
  EXPECT_NE(problem(ply("face", "0 -1 2")).find("vertex indices in [0, 3)"), std::string::npos);
}

TEST(MeshPrecheck, ABodyShorterThanItsHeaderIsRefused) {
  std::string cut = ply("face", "0 1 2");
  cut.resize(cut.size() - 3);  // the face loses its last index
  EXPECT_NE(problem(cut).find("ends early"), std::string::npos);
}
