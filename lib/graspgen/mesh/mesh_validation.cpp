#include "graspgen/mesh/mesh_validation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "graspgen/core/error.hpp"
#include "graspgen/mesh/mesh_topology.hpp"

namespace graspgen {
namespace {

// a face whose cross product is below this fraction of its longest edge squared is flat: its
// height is below 1e-10 of its length, far below any modelling precision
constexpr double kZeroAreaRatio = 1e-10;
// nesting tests compare every pair of closed patches: beyond this many, assume none is nested
constexpr int kMaxNestingPatches = 64;

std::string plural(int n, const std::string& what) {
  std::string s = std::to_string(n) + " " + what;
  if (n == 1) return s;
  if (s.size() >= 2 && s.compare(s.size() - 2, 2, "ex") == 0) return s.substr(0, s.size() - 2) + "ices";
  if (s.size() >= 2 && s.compare(s.size() - 2, 2, "ch") == 0) return s + "es";
  return s + "s";
}

// ray parity of point p against the faces listed, along a fixed direction with irrational
// components (rarely parallel to anything a modeller draws)
bool insideByParity(const TriangleMesh& m, const std::vector<int>& faces, const Vec3& p) {
  const Vec3 d = Vec3(0.5773502691896258, 0.6289942438165917, 0.5206736203014735).normalized();
  int crossings = 0;
  for (int t : faces) {
    const auto& f = m.triangles[t];
    const Vec3 &a = m.vertices[f[0]], &b = m.vertices[f[1]], &c = m.vertices[f[2]];
    const Vec3 e1 = b - a, e2 = c - a, q = d.cross(e2);
    const double det = e1.dot(q);
    if (det == 0.0) continue;
    const Vec3 s = p - a;
    const double u = s.dot(q) / det;
    if (u < 0.0 || u > 1.0) continue;
    const Vec3 r = s.cross(e1);
    const double v = d.dot(r) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    if (e2.dot(r) / det > 0.0) ++crossings;
  }
  return crossings % 2 == 1;
}

void checkInput(const TriangleMesh& mesh, const std::string& path, const MeshReport& rep) {
  if (mesh.triangles.empty() || mesh.vertices.empty())
    throw Error(path, "", "expected a mesh with triangles, got " + plural(rep.input_triangles, "triangle") + " and " +
                              plural(rep.input_vertices, "vertex"), "export the object as a triangle surface");
  const int nv0 = rep.input_vertices;
  for (int t = 0; t < rep.input_triangles; ++t)
    for (int i : mesh.triangles[t])
      if (i < 0 || i >= nv0)
        throw Error(path, "triangle " + std::to_string(t),
                    "expected vertex indices in [0, " + std::to_string(nv0) + "), got " + std::to_string(i),
                    "re-export the mesh");
  for (int i = 0; i < nv0; ++i)
    if (!mesh.vertices[i].allFinite())
      throw Error(path, "vertex " + std::to_string(i), "expected finite coordinates, got NaN or infinity",
                  "re-export the mesh (the exporter wrote invalid numbers)");
}

// degenerate and duplicate faces (a duplicate: the same three vertices as an earlier face, in
// any order; the first is kept). Sorted keys, not a std::set: a tenth of the time and memory on
// a million faces
void removeBadFaces(TriangleMesh& mesh, const std::string& path, MeshReport& rep) {
  std::vector<char> keep(mesh.triangles.size(), 0);
  std::vector<std::pair<std::array<int, 3>, int>> keys;
  keys.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& f = mesh.triangles[t];
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) { ++rep.repeated_index_triangles; continue; }
    const Vec3 &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]], &c = mesh.vertices[f[2]];
    const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (!((b - a).cross(c - a).norm() > kZeroAreaRatio * longest2)) { ++rep.zero_area_triangles; continue; }
    std::array<int, 3> key = f;
    std::sort(key.begin(), key.end());
    keys.push_back({key, static_cast<int>(t)});
  }
  std::sort(keys.begin(), keys.end());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (i > 0 && keys[i].first == keys[i - 1].first) { ++rep.duplicate_triangles; continue; }
    keep[static_cast<std::size_t>(keys[i].second)] = 1;
  }
  keys = {};
  std::vector<std::array<int, 3>> kept;
  kept.reserve(mesh.triangles.size() - static_cast<std::size_t>(rep.duplicate_triangles));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (keep[t]) kept.push_back(mesh.triangles[t]);
  if (rep.repeated_index_triangles)
    rep.notes.push_back("removed " + plural(rep.repeated_index_triangles, "triangle") + " with a repeated vertex");
  if (rep.zero_area_triangles)
    rep.notes.push_back("removed " + plural(rep.zero_area_triangles, "zero-area triangle"));
  if (rep.duplicate_triangles)
    rep.notes.push_back("removed " + plural(rep.duplicate_triangles, "duplicate triangle"));
  if (kept.empty())
    throw Error(path, "", "expected triangles with a non-zero area, got none (all " + std::to_string(rep.input_triangles) +
                              " are degenerate or duplicates)", "check the mesh in a viewer; re-export it");
  mesh.triangles = std::move(kept);
}

// unused vertices (the others keep their order)
void removeUnusedVertices(TriangleMesh& mesh, MeshReport& rep) {
  std::vector<int> remap(mesh.vertices.size(), -1);
  for (const auto& f : mesh.triangles)
    for (int i : f) remap[i] = 0;
  std::vector<Vec3> used;
  for (std::size_t i = 0; i < remap.size(); ++i)
    if (remap[i] == 0) { remap[i] = static_cast<int>(used.size()); used.push_back(mesh.vertices[i]); }
  for (auto& f : mesh.triangles)
    for (int& i : f) i = remap[i];
  rep.unused_vertices = static_cast<int>(mesh.vertices.size() - used.size());
  if (rep.unused_vertices) rep.notes.push_back("removed " + plural(rep.unused_vertices, "unused vertex"));
  mesh.vertices = std::move(used);
}

// boundary, non-manifold and inconsistently wound edges
void countEdges(const TriangleMesh& mesh, const EdgeTopology& topo, MeshReport& rep) {
  for (int e = 0; e < topo.edgeCount(); ++e) {
    const int n = topo.faceCount(e);
    if (n == 1) ++rep.boundary_edges;
    if (n > 2) ++rep.non_manifold_edges;
    if (n == 2) {
      const auto [a, b] = topo.edges[e];
      const auto& f = mesh.triangles[topo.faces[topo.face_begin[e]]];
      const auto& g = mesh.triangles[topo.faces[topo.face_begin[e] + 1]];
      if ((directedEdgeSlot(f, a, b) >= 0) == (directedEdgeSlot(g, a, b) >= 0)) ++rep.inconsistent_edges;
    }
  }
  if (rep.boundary_edges)
    rep.notes.push_back(plural(rep.boundary_edges, "boundary edge") + " (the surface has holes or is open)");
  if (rep.non_manifold_edges)
    rep.notes.push_back(plural(rep.non_manifold_edges, "non-manifold edge") + " (shared by more than two faces)");
  if (rep.inconsistent_edges)
    rep.notes.push_back(plural(rep.inconsistent_edges, "edge") + " between faces of inconsistent winding");
}

// the faces connected over manifold edges; flip[t] = t must be reversed to agree with its
// patch's first face
struct Patches {
  std::vector<std::vector<int>> faces;
  std::vector<char> closed, orientable;
  std::vector<char> flip;
};

// patches by breadth-first search over manifold edges
Patches findPatches(const TriangleMesh& mesh, const EdgeTopology& topo) {
  const int nt = static_cast<int>(mesh.triangles.size());
  Patches P;
  std::vector<int> patch(nt, -1);
  P.flip.assign(nt, 0);
  for (int seed = 0; seed < nt; ++seed) {
    if (patch[seed] >= 0) continue;
    const int id = static_cast<int>(P.faces.size());
    P.faces.emplace_back();
    bool closed = true, orientable = true;
    std::vector<int> queue{seed};
    patch[seed] = id;
    for (std::size_t qi = 0; qi < queue.size(); ++qi) {
      const int f = queue[qi];
      P.faces[id].push_back(f);
      for (int k = 0; k < 3; ++k) {
        const int e = topo.face_edges[f][k];
        if (topo.faceCount(e) != 2) { closed = false; continue; }
        const int g = topo.faces[topo.face_begin[e]] == f ? topo.faces[topo.face_begin[e] + 1] : topo.faces[topo.face_begin[e]];
        const int a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
        // same direction in both faces means they disagree (as stored)
        const char disagree = directedEdgeSlot(mesh.triangles[g], a, b) >= 0;
        const char want = P.flip[f] ^ disagree;
        if (patch[g] < 0) {
          patch[g] = id;
          P.flip[g] = want;
          queue.push_back(g);
        } else if (P.flip[g] != want) {
          orientable = false;
        }
      }
    }
    P.closed.push_back(closed && orientable);
    P.orientable.push_back(orientable);
  }
  return P;
}

// reverses a face, keeping the topology's face-edge slots in step (a flip swaps a face's first
// and last edge)
void reverseFace(TriangleMesh& mesh, EdgeTopology& topo, int t) {
  std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
  std::swap(topo.face_edges[t][0], topo.face_edges[t][2]);
}

// makes each orientable patch's winding consistent
void orientPatches(TriangleMesh& mesh, EdgeTopology& topo, Patches& P, MeshReport& rep) {
  for (std::size_t p = 0; p < P.faces.size(); ++p) {
    if (!P.orientable[p]) {  // leave a non-orientable patch as it came
      ++rep.non_orientable_patches;
      for (int t : P.faces[p]) P.flip[t] = 0;
      continue;
    }
    // flip the smaller side, so a mostly right patch keeps its faces
    int flips = 0;
    for (int t : P.faces[p]) flips += P.flip[t];
    if (2 * flips > static_cast<int>(P.faces[p].size()))
      for (int t : P.faces[p]) P.flip[t] ^= 1;
  }
  const int nt = static_cast<int>(mesh.triangles.size());
  for (int t = 0; t < nt; ++t)
    if (P.flip[t]) {
      reverseFace(mesh, topo, t);
      ++rep.flipped_triangles;
    }
  if (rep.flipped_triangles)
    rep.notes.push_back("flipped " + plural(rep.flipped_triangles, "triangle") + " to make the winding consistent");
  if (rep.non_orientable_patches)
    rep.notes.push_back(plural(rep.non_orientable_patches, "non-orientable patch") + " left as loaded");
}

// how many of the other closed patches hold patch p: nested in q when every probe vertex of p is
// inside q (an overlapping patch, like a mug handle sunk into the wall, has probes outside)
int nestingDepth(const TriangleMesh& mesh, const Patches& P, const std::vector<int>& closed_ids, int p) {
  std::vector<int> probes;
  const std::size_t step = std::max<std::size_t>(1, P.faces[p].size() / 8);
  for (std::size_t i = 0; i < P.faces[p].size(); i += step) probes.push_back(mesh.triangles[P.faces[p][i]][0]);
  int depth = 0;
  for (int q : closed_ids) {
    if (q == p) continue;
    bool all = true;
    for (int v : probes) all = all && insideByParity(mesh, P.faces[q], mesh.vertices[v]);
    depth += all;
  }
  return depth;
}

// signed volume of a patch alone (tetrahedra against its first vertex)
double patchVolume(const TriangleMesh& mesh, const std::vector<int>& faces) {
  const Vec3 o = mesh.vertices[mesh.triangles[faces[0]][0]];
  double vol = 0.0;
  for (int t : faces) {
    const auto& f = mesh.triangles[t];
    vol += (mesh.vertices[f[0]] - o).dot((mesh.vertices[f[1]] - o).cross(mesh.vertices[f[2]] - o));
  }
  return vol;
}

// closed patches outward, or inward when nested an odd number of times (cavity walls)
void turnClosedPatchesOutward(TriangleMesh& mesh, EdgeTopology& topo, const Patches& P, MeshReport& rep) {
  std::vector<int> closed_ids;
  for (std::size_t p = 0; p < P.faces.size(); ++p)
    if (P.closed[p]) closed_ids.push_back(static_cast<int>(p));
  rep.closed_patches = static_cast<int>(closed_ids.size());
  const bool nesting = rep.closed_patches <= kMaxNestingPatches;
  if (!nesting)
    rep.notes.push_back(plural(rep.closed_patches, "closed patch") + ": too many to test nesting, all turned outward");
  for (int p : closed_ids) {
    const int depth = nesting ? nestingDepth(mesh, P, closed_ids, p) : 0;
    if ((patchVolume(mesh, P.faces[p]) < 0.0) != (depth % 2 == 1)) {
      for (int t : P.faces[p]) reverseFace(mesh, topo, t);
      ++rep.inward_patches_flipped;
    }
  }
  if (rep.inward_patches_flipped)
    rep.notes.push_back("reversed " + plural(rep.inward_patches_flipped, "closed patch") +
                        " that faced inward (outward, or inward for the wall of a cavity)");
}

}  // namespace

MeshReport validateAndRepair(TriangleMesh& mesh, const std::string& path, EdgeTopology* topology) {
  MeshReport rep;
  rep.input_vertices = static_cast<int>(mesh.vertices.size());
  rep.input_triangles = static_cast<int>(mesh.triangles.size());
  checkInput(mesh, path, rep);
  removeBadFaces(mesh, path, rep);
  removeUnusedVertices(mesh, rep);
  // kept up to date through the flips below, so the caller gets the repaired mesh's topology
  // without building it again
  EdgeTopology topo = buildEdgeTopology(mesh);
  countEdges(mesh, topo, rep);
  Patches patches = findPatches(mesh, topo);
  rep.patches = static_cast<int>(patches.faces.size());
  orientPatches(mesh, topo, patches, rep);
  turnClosedPatchesOutward(mesh, topo, patches, rep);
  rep.closed = rep.boundary_edges == 0 && rep.non_manifold_edges == 0 && rep.non_orientable_patches == 0;
  rep.vertices = static_cast<int>(mesh.vertices.size());
  rep.triangles = static_cast<int>(mesh.triangles.size());
  rep.signed_volume = mesh.signedVolume();
  if (rep.closed && !(rep.signed_volume > 0.0))
    rep.notes.push_back("closed but encloses no positive volume");
  if (topology) *topology = std::move(topo);
  return rep;
}

}  // namespace graspgen
