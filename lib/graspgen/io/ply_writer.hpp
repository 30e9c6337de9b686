#pragma once
// Small PLY writers for things a person wants to look at (samples with scalar fields, sphere sets,
// posed scenes). ASCII PLY: every viewer opens it, and custom per-point fields survive, which
// assimp's exporter drops.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "graspgen/core/types.hpp"

namespace graspgen {

struct PlyPoints {
  std::vector<Vec3> positions;                                     // [n]
  std::vector<Vec3> normals;                                       // [n] or empty
  std::vector<std::array<std::uint8_t, 3>> colors;                 // [n] or empty
  std::vector<std::pair<std::string, std::vector<double>>> fields;  // name -> [n]
};

struct PlyMesh {
  std::vector<Vec3> vertices;                        // [nv]
  std::vector<std::array<int, 3>> triangles;         // [nt]
  std::vector<std::array<std::uint8_t, 3>> colors;   // [nv] or empty
};

// write a point cloud; throws Error on inconsistent sizes or write failure
void writePly(const std::filesystem::path& path, const PlyPoints& points);
// write a triangle mesh with optional per-vertex colours
void writePly(const std::filesystem::path& path, const PlyMesh& mesh);
// append mesh b to mesh a (offsets indices), painting b's vertices with colour c
void appendMesh(PlyMesh& a, const PlyMesh& b, std::array<std::uint8_t, 3> c);

}  // namespace graspgen
