// graspgen inspect MESH_OR_DESCRIPTOR [--scale S | --target-size L] [--step H] [--sharp-angle DEG]
//                  [--seed N] [--leaf-size N] [--samples-ply OUT.ply]
// Prints the object surface model: size, validation findings and fixes, samples, curvature range,
// sharp edges. Bad meshes: the error on stderr, exit code 2.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "common/command.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/io/ply_writer.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/object_queries.hpp"
#include "graspgen/mesh/object_spec.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

// the sampling defaults are the object model's (ObjectModelOptions); the sharp-edge angle stays
// in radians unless --sharp-angle is given (no degree round trip)
struct InspectArgs {
  std::string path, samples_ply;
  double scale = 0.0, target_size = 0.0, step = graspgen::ObjectModelOptions{}.sample_step;
  std::optional<double> sharp_deg;
  std::string seed = std::to_string(graspgen::ObjectModelOptions{}.seed);
  int leaf_size = graspgen::ObjectModelOptions{}.leaf_size;
};

// blue (low curvature, good contact) to red (high)
std::array<std::uint8_t, 3> ramp(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return {static_cast<std::uint8_t>(std::lround(255 * c)), static_cast<std::uint8_t>(std::lround(255 * (1 - std::abs(2 * c - 1)))),
          static_cast<std::uint8_t>(std::lround(255 * (1 - c)))};
}

int inspect(const InspectArgs& a) {
  using namespace graspgen;
  if (a.scale != 0.0 && a.target_size != 0.0)
    throw Error("", "--scale/--target-size", "expected one of --scale and --target-size, got both", "keep one");
  MeshLoadOptions load;
  if (a.scale != 0.0) load.scale = a.scale;
  if (a.target_size != 0.0) load.target_size = a.target_size;
  ObjectModelOptions opt;
  opt.sample_step = a.step;
  if (a.sharp_deg) opt.sharp_edge_angle = *a.sharp_deg * kPi / 180.0;
  opt.seed = static_cast<std::uint64_t>(app::flagInteger("--seed", a.seed, 0, 1LL << 62));
  opt.leaf_size = a.leaf_size;
  opt.collision_geometry = false;  // nothing here collides: skip the collision tree
  if (isObjectSpecPath(a.path)) {
    const ObjectSpec spec = readObjectSpec(a.path);
    std::printf("descriptor: %s\n", a.path.c_str());
    if (!spec.description.empty()) std::printf("description: %s\n", spec.description.c_str());
  }
  const auto t0 = std::chrono::steady_clock::now();
  const auto m = loadObjectModel(a.path, load, opt);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const MeshReport& r = m->report;
  const Vec3 lo = m->bounds.lo, hi = m->bounds.hi, size = m->bounds.size();
  std::printf("mesh: %s\n", m->source.c_str());
  std::printf("scale applied: %.9g\n", m->applied_scale);
  std::printf("triangles: %d (loaded %d)\n", r.triangles, r.input_triangles);
  std::printf("vertices: %d (loaded %d, welded %d)\n", r.vertices, r.input_vertices, r.welded_vertices);
  std::printf("bounding box: [%.6f %.6f %.6f] .. [%.6f %.6f %.6f] m, size %.6f x %.6f x %.6f m\n", lo.x(), lo.y(), lo.z(),
              hi.x(), hi.y(), hi.z(), size.x(), size.y(), size.z());
  std::printf("closed: %s\n", r.closed ? "yes" : "no");
  std::printf("surface area: %.6g m^2\n", m->mesh.area());
  if (r.closed) std::printf("volume: %.6g m^3\n", r.signed_volume);
  std::printf("edges: %d boundary, %d non-manifold\n", r.boundary_edges, r.non_manifold_edges);
  std::printf("patches: %d (%d closed)\n", r.patches, r.closed_patches);
  if (r.notes.empty()) std::printf("validation: no problem found\n");
  else std::printf("validation: %zu finding%s\n", r.notes.size(), r.notes.size() == 1 ? "" : "s");
  for (const auto& n : r.notes) std::printf("  - %s\n", n.c_str());
  std::printf("sample step: %.6g m (seed %llu)\n", opt.sample_step, static_cast<unsigned long long>(opt.seed));
  std::printf("surface samples: %zu", m->samples.size());
  if (m->buried_samples_removed) std::printf(" (%d buried samples dropped)", m->buried_samples_removed);
  if (!m->buried_filter_applied) std::printf(" (no buried-sample filter: the surface is open)");
  std::printf("\n");
  std::printf("contact point tree: %zu nodes, depth %d, leaf size %d\n", m->tree().nodes().size(), m->tree().depth(),
              m->tree().leafSize());
  const auto& H = m->curvature().mean;
  const auto [hmin, hmax] = std::minmax_element(H.begin(), H.end());
  std::printf("mean curvature H: min %.6g, max %.6g 1/m (|H| normalised over [%.6g, %.6g]; %d boundary/non-manifold vertices filled)\n",
              *hmin, *hmax, m->curvature().abs_lo, m->curvature().abs_hi, m->curvature().irregular_vertices);
  double smin = 1.0, smax = 0.0, emin = std::numeric_limits<double>::infinity();
  for (const auto& s : m->samples) {
    smin = std::min(smin, s.curvature_score);
    smax = std::max(smax, s.curvature_score);
    emin = std::min(emin, s.sharp_edge_distance);
  }
  if (m->samples.empty()) smin = smax = 0.0;
  std::printf("curvature score (1 - curv) of samples: min %.4f, max %.4f\n", smin, smax);
  const auto& se = m->sharp_edges();
  std::printf("sharp edges (> %.4g deg): %d (%d dihedral, %d boundary, %d non-manifold)\n", a.sharp_deg.value_or(opt.sharp_edge_angle * 180.0 / kPi), se.size(),
              se.count(SharpEdgeKind::Dihedral), se.count(SharpEdgeKind::Boundary), se.count(SharpEdgeKind::NonManifold));
  if (std::isfinite(emin)) std::printf("nearest sample to a sharp edge: %.6g m\n", emin);
  std::printf("model built in %.3f s\n", seconds);
  if (!a.samples_ply.empty()) {
    PlyPoints ply;
    std::vector<double> score, curv, sharp;
    for (const auto& s : m->samples) {
      ply.positions.push_back(s.p);
      ply.normals.push_back(s.n);
      ply.colors.push_back(ramp(s.curvature));
      score.push_back(s.curvature_score);
      curv.push_back(s.curvature);
      // -1 stands for "no sharp edge on this mesh" (viewers choke on inf)
      sharp.push_back(std::isfinite(s.sharp_edge_distance) ? s.sharp_edge_distance : -1.0);
    }
    ply.fields = {{"curvature_score", score}, {"curvature", curv}, {"sharp_edge_distance", sharp}};
    writePly(a.samples_ply, ply);
    std::printf("samples written: %s\n", a.samples_ply.c_str());
  }
  return 0;
}

const graspgen::app::Register reg{{"inspect", "object surface model: validation, samples, curvature, sharp edges",
                                   [](CLI::App& app) {
                                     auto a = std::make_shared<InspectArgs>();
                                     app.add_option("MESH", a->path, "mesh file or object descriptor (.yaml)")->required();
                                     auto* s = app.add_option("--scale", a->scale, "multiply coordinates by S")->check(CLI::PositiveNumber);
                                     app.add_option("--target-size", a->target_size, "scale so the largest box side is L (m)")
                                         ->check(CLI::PositiveNumber)
                                         ->excludes(s);
                                     app.add_option("--step", a->step, "sampling step h (m)")->capture_default_str()->check(CLI::PositiveNumber);
                                     char sharp_help[96];
                                     std::snprintf(sharp_help, sizeof sharp_help, "sharp-edge dihedral threshold (deg), default %g",
                                                   graspgen::ObjectModelOptions{}.sharp_edge_angle * 180.0 / kPi);
                                     app.add_option("--sharp-angle", a->sharp_deg, sharp_help)->check(CLI::Range(0.0, 180.0));
                                     app.add_option("--seed", a->seed, "sampling seed")->capture_default_str();
                                     app.add_option("--leaf-size", a->leaf_size, "contact point tree leaf size")->capture_default_str()->check(CLI::PositiveNumber);
                                     app.add_option("--samples-ply", a->samples_ply, "write the samples (normals, curvature score, colour)");
                                     return [a] { return inspect(*a); };
                                   }}};

}  // namespace
