#pragma once
// The object surface model (paper 3.3, 3.6.1, 3.6.3) in one immutable bundle, built once and
// shared by all planning threads (shared_ptr<const ObjectModel>): the repaired mesh, its report,
// uniform surface samples with normals, curvature scores and sharp-edge distances, the contact
// point tree over the samples, the FCL collision geometry and the inside / distance structure.
// Everything is in the object frame (the mesh frame after scaling).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include "graspgen/mesh/mesh_io.hpp"
#include "graspgen/mesh/mesh_validation.hpp"
#include "graspgen/mesh/surface_sampling.hpp"

namespace graspgen {

// the search structures, defined in mesh/object_queries.hpp (not installed)
class ContactPointTree;
struct VertexCurvature;
class SharpEdges;
class SurfaceQuery;
struct ObjectQueries;
class ObjectCollision;  // mesh/object_collision.hpp

struct ObjectModelOptions {
  double sample_step = 0.0065;                              // h (m): half the SAH fingertip radius
  double sharp_edge_angle = 80.0 * 3.14159265358979323846 / 180.0;  // rad (paper 3.6.1)
  // samples record the distance to sharp edges on their own surface patch up to this reach (m),
  // +inf beyond (SharpEdges::patchDistance); the contact filter compares it with its threshold
  double sharp_edge_reach = 0.026;
  std::uint64_t seed = 1;                                   // sampling order
  int leaf_size = 1;                                        // contact point tree leaves (paper: 1)
  // drop samples on surface parts buried inside the solid (where closed parts overlap, e.g. the
  // mug handle's ends in the wall, or faces folded into the body): a sample whose point moved
  // buried_probe * h along its normal is inside is no reachable contact. Skipped on surfaces
  // with boundary edges (an open surface has no inside)
  bool drop_buried_samples = true;
  double buried_probe = 0.01;
  // build the collision geometry (ObjectModel::collision), which planning and verify need;
  // inspect does without it
  bool collision_geometry = true;
};

using CollisionMesh = fcl::BVHModel<fcl::OBBRSSd>;

// the FCL triangle BVH of a mesh (its frame)
// FCL's tree of the mesh with bounding volumes BV (fcl::OBBRSSd or fcl::OBBd)
template <class BV>
std::shared_ptr<fcl::BVHModel<BV>> makeBvhModel(const TriangleMesh& mesh);
std::shared_ptr<CollisionMesh> makeCollisionMesh(const TriangleMesh& mesh);

// built once by the functions below and shared: the queries and collision read its mesh in place,
// so it is neither copied nor moved
struct ObjectModel {
  ObjectModel() = default;
  ObjectModel(const ObjectModel&) = delete;
  ObjectModel& operator=(const ObjectModel&) = delete;

  std::string source;                  // the file it came from (may be empty)
  TriangleMesh mesh;                   // validated and repaired, object frame
  MeshReport report;                   // what validation found and fixed
  Aabb bounds;                         // of the mesh
  std::vector<SurfaceSample> samples;  // [ns] the contact point set
  std::shared_ptr<const ObjectQueries> queries;    // the search structures (accessors below)
  // hand shapes against mesh (object frame), reading mesh; null without options.collision_geometry
  std::shared_ptr<const ObjectCollision> collision;
  ObjectModelOptions options;          // as used
  double applied_scale = 1.0;          // scale applied when loading (1 if built from a mesh)
  int buried_samples_removed = 0;      // by drop_buried_samples
  bool buried_filter_applied = false;  // drop_buried_samples and no boundary edge

  const ContactPointTree& tree() const;    // over samples[i].p
  const VertexCurvature& curvature() const;  // per vertex of mesh
  const SharpEdges& sharp_edges() const;     // edges of mesh
  const SurfaceQuery& surface() const;       // inside test and closest points

  // curvature score c = 1 - curv at any point of triangle t (barycentric weights bary)
  double curvatureScore(int t, const Vec3& bary) const;
};

// mesh must have been through validateAndRepair, whose report is kept; throws Error on bad options
std::shared_ptr<const ObjectModel> buildObjectModel(TriangleMesh mesh, MeshReport report, const ObjectModelOptions& opt);
// validates and repairs mesh first (name is used in errors and as source)
std::shared_ptr<const ObjectModel> buildObjectModel(TriangleMesh mesh, const std::string& name,
                                                    const ObjectModelOptions& opt);
// loads a mesh file, or an object descriptor (.yaml/.yml, see object_spec.hpp) whose scale is used
// unless load sets a scale != 1 or a target size; then validates and builds
std::shared_ptr<const ObjectModel> loadObjectModel(const std::string& path, const MeshLoadOptions& load,
                                                   const ObjectModelOptions& opt);

}  // namespace graspgen
