#pragma once
// The mesh a query structure reads (SurfaceQuery, SharpEdges): a copy of its own, or the
// caller's mesh read in place (BorrowMesh), which saves a copy per structure where a long-lived
// owner holds the mesh (ObjectModel: 31 MB each on a 1.3M-triangle mesh).
#include <memory>

#include "graspgen/mesh/triangle_mesh.hpp"

namespace graspgen {

// tag: read the caller's mesh in place; it must outlive the structure and not move
struct BorrowMesh {};

class MeshRef {
 public:
  MeshRef() = default;
  explicit MeshRef(const TriangleMesh& mesh)  // a copy of its own
      : owned_(std::make_shared<const TriangleMesh>(mesh)), mesh_(owned_.get()) {}
  MeshRef(const TriangleMesh& mesh, BorrowMesh) : mesh_(&mesh) {}
  const TriangleMesh& operator*() const { return *mesh_; }
  const TriangleMesh* operator->() const { return mesh_; }

 private:
  std::shared_ptr<const TriangleMesh> owned_;  // shared by copies of the structure
  const TriangleMesh* mesh_ = nullptr;
};

}  // namespace graspgen
