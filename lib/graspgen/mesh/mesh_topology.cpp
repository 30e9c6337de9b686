#include "graspgen/mesh/mesh_topology.hpp"

#include <algorithm>
#include <cstdint>

namespace graspgen {

EdgeTopology buildEdgeTopology(const TriangleMesh& mesh) {
  struct Corner {
    std::int64_t key;  // v0 * nv + v1 with v0 < v1
    int face, slot;
  };
  const std::int64_t nv = static_cast<std::int64_t>(mesh.vertices.size());
  const int nt = static_cast<int>(mesh.triangles.size());
  std::vector<Corner> corners;
  corners.reserve(3 * static_cast<std::size_t>(nt));
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      corners.push_back({std::min(a, b) * nv + std::max(a, b), t, k});
    }
  std::sort(corners.begin(), corners.end(), [](const Corner& x, const Corner& y) {
    return x.key != y.key ? x.key < y.key : (x.face != y.face ? x.face < y.face : x.slot < y.slot);
  });
  EdgeTopology topo;
  topo.face_edges.assign(nt, {-1, -1, -1});
  topo.faces.reserve(corners.size());
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (i == 0 || corners[i].key != corners[i - 1].key) {
      topo.face_begin.push_back(static_cast<int>(topo.faces.size()));
      topo.edges.push_back({static_cast<int>(corners[i].key / nv), static_cast<int>(corners[i].key % nv)});
    }
    topo.faces.push_back(corners[i].face);
    topo.face_edges[corners[i].face][corners[i].slot] = static_cast<int>(topo.edges.size()) - 1;
  }
  topo.face_begin.push_back(static_cast<int>(topo.faces.size()));
  return topo;
}

int directedEdgeSlot(const std::array<int, 3>& f, int a, int b) {
  for (int k = 0; k < 3; ++k)
    if (f[k] == a && f[(k + 1) % 3] == b) return k;
  return -1;
}

}  // namespace graspgen
