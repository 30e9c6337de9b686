#include "graspgen/mesh/object_model.hpp"

#include <fcl/math/bv/OBB.h>

#include <cmath>

#include "graspgen/core/error.hpp"
#include "graspgen/mesh/mesh_topology.hpp"
#include "graspgen/mesh/object_collision.hpp"
#include "graspgen/mesh/object_queries.hpp"
#include "graspgen/mesh/object_spec.hpp"

namespace graspgen {
namespace {

void checkOptions(const ObjectModelOptions& o) {
  if (!(o.sample_step > 0.0) || !std::isfinite(o.sample_step))
    throw Error("", "sample_step", "expected a positive step in metres, got " + std::to_string(o.sample_step), "use e.g. 0.0065");
  if (!(o.sharp_edge_angle >= 0.0 && o.sharp_edge_angle <= 3.14159265358979323846))
    throw Error("", "sharp_edge_angle", "expected an angle in [0, pi] rad, got " + std::to_string(o.sharp_edge_angle),
                "use e.g. 80 deg = 1.396 rad");
  if (!(o.sharp_edge_reach >= 0.0 && o.sharp_edge_reach <= 1.0))
    throw Error("", "sharp_edge_distance", "expected a distance in [0, 1] m, got " + std::to_string(o.sharp_edge_reach), "use e.g. 0.004");
  if (o.leaf_size < 1) throw Error("", "leaf_size", "expected >= 1, got " + std::to_string(o.leaf_size), "use 1");
  if (!(o.buried_probe > 0.0 && o.buried_probe < 1.0))
    throw Error("", "buried_probe", "expected a fraction of the step in (0, 1), got " + std::to_string(o.buried_probe), "use 0.01");
}


// topo: the mesh's edge topology when validation made it (else built here)
std::shared_ptr<ObjectModel> build(TriangleMesh mesh, MeshReport report, const ObjectModelOptions& opt, EdgeTopology* topo_in) {
  checkOptions(opt);
  ensure(!mesh.triangles.empty(), "buildObjectModel needs a validated, non-empty mesh");
  auto m = std::make_shared<ObjectModel>();
  m->options = opt;
  m->mesh = std::move(mesh);
  m->report = std::move(report);
  m->bounds = m->mesh.bounds();
  // the structures read the model's mesh in place (m is not moved: ObjectModel is not copyable),
  // and the sharp edges take over the topology: no copies of a big mesh
  EdgeTopology topo = topo_in ? std::move(*topo_in) : buildEdgeTopology(m->mesh);
  auto q = std::make_shared<ObjectQueries>();
  q->curvature = computeMeanCurvature(m->mesh, topo);
  q->sharp_edges = SharpEdges(m->mesh, std::move(topo), opt.sharp_edge_angle, BorrowMesh{});
  q->surface = SurfaceQuery(m->mesh, BorrowMesh{});
  if (opt.collision_geometry) m->collision = std::make_shared<const ObjectCollision>(m->mesh);

  std::vector<SurfaceSample> samples = sampleSurface(m->mesh, opt.sample_step, opt.seed);
  // an open surface (boundary edges) has no inside to be buried in
  m->buried_filter_applied = opt.drop_buried_samples && m->report.boundary_edges == 0;
  if (m->buried_filter_applied) {
    std::vector<SurfaceSample> kept;
    kept.reserve(samples.size());
    const double probe = opt.buried_probe * opt.sample_step;
    for (const SurfaceSample& s : samples)
      if (!q->surface.inside(s.p + probe * s.n)) kept.push_back(s);
    m->buried_samples_removed = static_cast<int>(samples.size() - kept.size());
    samples = std::move(kept);
  }
  for (SurfaceSample& s : samples) {
    s.curvature = interpolateCurvature(q->curvature, m->mesh, s.triangle, s.bary);
    s.curvature_score = 1.0 - s.curvature;
    s.sharp_edge_distance = q->sharp_edges.patchDistance(s.p, s.triangle, opt.sharp_edge_reach);
  }
  std::vector<Vec3> points(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) points[i] = samples[i].p;
  m->samples = std::move(samples);
  q->tree = ContactPointTree(std::move(points), opt.leaf_size);
  m->queries = std::move(q);
  return m;
}

}  // namespace

const ContactPointTree& ObjectModel::tree() const { return queries->tree; }
const VertexCurvature& ObjectModel::curvature() const { return queries->curvature; }
const SharpEdges& ObjectModel::sharp_edges() const { return queries->sharp_edges; }
const SurfaceQuery& ObjectModel::surface() const { return queries->surface; }
double ObjectModel::curvatureScore(int t, const Vec3& bary) const {
  return 1.0 - interpolateCurvature(queries->curvature, mesh, t, bary);
}

template <class BV>
std::shared_ptr<fcl::BVHModel<BV>> makeBvhModel(const TriangleMesh& mesh) {
  auto bvh = std::make_shared<fcl::BVHModel<BV>>();
  std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> tris;
  tris.reserve(mesh.triangles.size());
  for (const auto& f : mesh.triangles) tris.emplace_back(f[0], f[1], f[2]);
  bvh->beginModel(static_cast<int>(tris.size()), static_cast<int>(points.size()));
  bvh->addSubModel(points, tris);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}
template std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> makeBvhModel<fcl::OBBRSSd>(const TriangleMesh&);
template std::shared_ptr<fcl::BVHModel<fcl::OBBd>> makeBvhModel<fcl::OBBd>(const TriangleMesh&);

std::shared_ptr<CollisionMesh> makeCollisionMesh(const TriangleMesh& mesh) { return makeBvhModel<fcl::OBBRSSd>(mesh); }

std::shared_ptr<const ObjectModel> buildObjectModel(TriangleMesh mesh, MeshReport report, const ObjectModelOptions& opt) {
  return build(std::move(mesh), std::move(report), opt, nullptr);
}

std::shared_ptr<const ObjectModel> buildObjectModel(TriangleMesh mesh, const std::string& name,
                                                    const ObjectModelOptions& opt) {
  EdgeTopology topo;
  MeshReport report = validateAndRepair(mesh, name, &topo);
  auto m = build(std::move(mesh), std::move(report), opt, &topo);
  m->source = name;
  return m;
}

std::shared_ptr<const ObjectModel> loadObjectModel(const std::string& path, const MeshLoadOptions& load,
                                                   const ObjectModelOptions& opt) {
  std::string mesh_path = path;
  MeshLoadOptions lo = load;
  if (isObjectSpecPath(path)) {
    const ObjectSpec spec = readObjectSpec(path);
    mesh_path = spec.mesh_path;
    if (load.scale == 1.0 && load.target_size == 0.0) lo = spec.load;
  }
  LoadedMesh l = loadMesh(mesh_path, lo);
  EdgeTopology topo;
  MeshReport report = validateAndRepair(l.mesh, mesh_path, &topo);
  report.welded_vertices = l.welded_vertices;
  auto m = build(std::move(l.mesh), std::move(report), opt, &topo);
  m->source = mesh_path;
  m->applied_scale = l.applied_scale;
  return m;
}

}  // namespace graspgen
