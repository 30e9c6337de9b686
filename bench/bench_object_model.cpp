// bench_object_model: the object surface model on the horse (0.20 m) and the bunny (0.15 m) at
// step 0.0065 m: load + validate, sampling, contact point tree, 10k sphere queries (radius
// 0.02-0.04 m, centres within 1 cm of the surface), curvature, sharp edges, inside / distance
// queries. Prints one line per figure. usage: bench_object_model [MESH TARGET_SIZE]...
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "graspgen/core/rng.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/object_queries.hpp"

using namespace graspgen;
using Clock = std::chrono::steady_clock;

namespace {
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void bench(const std::string& path, double target) {
  if (!std::filesystem::exists(path)) {
    std::printf("%s: missing (install glmark2-data)\n", path.c_str());
    return;
  }
  const double step = 0.0065;
  std::printf("== %s (target size %.3f m, step %.4f m)\n", path.c_str(), target, step);
  MeshLoadOptions lo;
  lo.target_size = target;
  auto t = Clock::now();
  LoadedMesh l = loadMesh(path, lo);
  const double t_load = since(t);
  t = Clock::now();
  MeshReport rep = validateAndRepair(l.mesh, path);
  const double t_validate = since(t);
  std::printf("load: %.2f ms, validate: %.2f ms (%d triangles, %d vertices, closed %s)\n", 1e3 * t_load,
              1e3 * t_validate, rep.triangles, rep.vertices, rep.closed ? "yes" : "no");
  const TriangleMesh& mesh = l.mesh;

  t = Clock::now();
  const EdgeTopology topo = buildEdgeTopology(mesh);
  const double t_topo = since(t);
  t = Clock::now();
  const VertexCurvature curv = computeMeanCurvature(mesh, topo);
  const double t_curv = since(t);
  t = Clock::now();
  const SharpEdges sharp(mesh, topo, 80.0 * 3.14159265358979323846 / 180.0);
  const double t_sharp = since(t);
  std::printf("edge topology: %.2f ms, curvature: %.2f ms, sharp edges: %.2f ms (%d sharp)\n", 1e3 * t_topo,
              1e3 * t_curv, 1e3 * t_sharp, sharp.size());

  t = Clock::now();
  const auto samples = sampleSurface(mesh, step, 1);
  const double t_sample = since(t);
  std::printf("sampling: %zu samples in %.2f ms\n", samples.size(), 1e3 * t_sample);
  std::vector<Vec3> pts;
  for (const auto& s : samples) pts.push_back(s.p);
  for (int leaf : {1, 8}) {
    t = Clock::now();
    const ContactPointTree tree(pts, leaf);
    const double t_tree = since(t);
    Rng rng(42);
    const int n = 10000;
    std::vector<Vec3> c(n);
    std::vector<double> r(n);
    for (int i = 0; i < n; ++i) {
      c[i] = pts[rng.below(pts.size())] + 0.01 * rng.uniform01() * rng.unitVector();
      r[i] = rng.uniform(0.02, 0.04);
    }
    std::vector<int> out;
    TreeQueryStats st;
    std::size_t found = 0;
    t = Clock::now();
    for (int i = 0; i < n; ++i) {
      tree.querySphere(c[i], r[i], out, st);
      found += out.size();
    }
    const double t_q = since(t);
    TreeQueryStats sa;
    int any = 0;
    t = Clock::now();
    for (int i = 0; i < n; ++i) any += tree.anyInSphere(c[i], r[i], sa);
    const double t_any = since(t);
    std::printf("tree leaf %d: build %.3f ms (%zu nodes); 10k querySphere %.2f ms total, %.2f us mean, "
                "%.1f points and %.1f nodes per query; 10k anyInSphere %.2f ms (%.1f nodes per query, %d hits)\n",
                leaf, 1e3 * t_tree, tree.nodes().size(), 1e3 * t_q, 1e6 * t_q / n, double(found) / n,
                double(st.nodes_visited) / n, 1e3 * t_any, double(sa.nodes_visited) / n, any);
  }

  t = Clock::now();
  const SurfaceQuery q(mesh);
  const double t_sq = since(t);
  Rng rng(7);
  const Aabb b = mesh.bounds();
  const int n = 10000;
  std::vector<Vec3> p(n);
  for (Vec3& x : p)
    x = Vec3(rng.uniform(b.lo.x(), b.hi.x()), rng.uniform(b.lo.y(), b.hi.y()), rng.uniform(b.lo.z(), b.hi.z()));
  int inside = 0;
  t = Clock::now();
  for (const Vec3& x : p) inside += q.inside(x);
  const double t_in = since(t);
  double sum = 0.0;
  t = Clock::now();
  for (const Vec3& x : p) sum += q.surfaceDistance(x);
  const double t_d = since(t);
  std::printf("surface query: build %.2f ms; inside %.2f us mean (%d of %d box points inside); "
              "surfaceDistance %.2f us mean (mean %.4f m)\n",
              1e3 * t_sq, 1e6 * t_in / n, inside, n, 1e6 * t_d / n, sum / n);
  t = Clock::now();
  ObjectModelOptions opt;
  opt.sample_step = step;
  const auto model = buildObjectModel(mesh, rep, opt);
  std::printf("buildObjectModel total: %.2f ms (%zu samples, %d buried dropped)\n", 1e3 * since(t), model->samples.size(),
              model->buried_samples_removed);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc > 1) {
    for (int i = 1; i + 1 < argc; i += 2) bench(argv[i], std::atof(argv[i + 1]));
    return 0;
  }
  bench("/usr/share/glmark2/models/horse.3ds", 0.20);
  bench("/usr/share/glmark2/models/bunny.obj", 0.15);
  return 0;
}
