#pragma once
// Checking a loaded mesh and repairing what can be repaired, with a report of both.
// Refused (Error naming the file): no triangles, indices out of range, non-finite coordinates,
// nothing left after removing degenerate faces.
// Repaired: degenerate faces (repeated index or zero area) and duplicate faces (same three
// vertices, either winding) are dropped, unused vertices removed, the winding made consistent in
// every patch of faces joined by manifold edges, and closed patches turned outward (inward when
// nested an odd number of times in other closed patches: the wall of a cavity).
// Reported only: boundary edges, non-manifold edges (> 2 faces), non-orientable patches.
#include <string>
#include <vector>

#include "graspgen/mesh/triangle_mesh.hpp"

namespace graspgen {
struct EdgeTopology;  // mesh/mesh_topology.hpp
}

namespace graspgen {

struct MeshReport {
  int input_vertices = 0, input_triangles = 0;
  int vertices = 0, triangles = 0;          // after repair
  int repeated_index_triangles = 0;         // removed: a vertex used twice
  int zero_area_triangles = 0;              // removed: collinear corners
  int duplicate_triangles = 0;              // removed: same vertex set as an earlier face
  int unused_vertices = 0;                  // removed
  int welded_vertices = 0;                  // merged by the loader's exact-position weld
  int boundary_edges = 0;                   // edges with one face
  int non_manifold_edges = 0;               // edges with more than two faces
  int inconsistent_edges = 0;               // manifold edges whose faces disagreed on winding (before repair)
  int flipped_triangles = 0;                // faces flipped to make patches consistent
  int patches = 0;                          // face sets joined by manifold edges
  int closed_patches = 0;                   // patches with only manifold edges inside the patch
  int inward_patches_flipped = 0;           // closed patches turned outward
  int non_orientable_patches = 0;           // patches no flip makes consistent (e.g. Moebius)
  bool closed = false;                      // no boundary or non-manifold edge, consistently wound
  double signed_volume = 0.0;               // after repair (meaningful when closed)
  std::vector<std::string> notes;           // one line per finding or fix
};

// validates and repairs mesh in place; path names the file in errors and notes
MeshReport validateAndRepair(TriangleMesh& mesh, const std::string& path, EdgeTopology* topology = nullptr);

}  // namespace graspgen
