// The object model bundle and the object descriptors: fields consistent with their sources,
// buried samples of the mug (where handle and wall overlap) found exactly, descriptor errors
// naming file and line, and the shipped objects/ loading as closed meshes of the stated size.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>

#include "graspgen/core/error.hpp"
#include "graspgen/mesh/object_collision.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/mesh/object_queries.hpp"
#include "graspgen/mesh/object_spec.hpp"
#include "graspgen/mesh/primitives.hpp"
#include "mesh_test_util.hpp"

using namespace graspgen;
namespace fs = std::filesystem;

namespace {
fs::path tmpDir() {
  auto d = fs::path(GRASPGEN_BINARY_DIR) / "test_tmp" / "mesh_object_model";
  fs::create_directories(d);
  return d;
}
void writeText(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }

}  // namespace

TEST(ObjectModel, BoxFieldsAreConsistent) {
  const double side = 0.06;
  auto m = buildObjectModel(makeBox(Vec3(side, side, 0.10)), "box", ObjectModelOptions{});
  EXPECT_TRUE(m->report.closed);
  EXPECT_EQ(m->sharp_edges().size(), 12);
  ASSERT_GT(m->samples.size(), 100u);
  EXPECT_EQ(m->tree().points().size(), m->samples.size());
  EXPECT_EQ(m->buried_samples_removed, 0);
  EXPECT_TRUE(m->buried_filter_applied);
  ASSERT_TRUE(m->collision);
  // a 12-triangle mesh is queried through FCL's own tree; its box is the mesh's
  EXPECT_EQ(m->collision->aabb().min_, m->mesh.bounds().lo);
  EXPECT_EQ(m->collision->aabb().max_, m->mesh.bounds().hi);
  for (std::size_t i = 0; i < m->samples.size(); ++i) {
    const SurfaceSample& s = m->samples[i];
    EXPECT_EQ(m->tree().points()[i], s.p);
    EXPECT_GE(s.curvature, 0.0);
    EXPECT_LE(s.curvature, 1.0);
    EXPECT_DOUBLE_EQ(s.curvature_score, 1.0 - s.curvature);
    EXPECT_DOUBLE_EQ(s.curvature_score, m->curvatureScore(s.triangle, s.bary));
    // on a box face the nearest sharp edge is the nearest face border
    const Vec3 h(0.5 * side, 0.5 * side, 0.05);
    int axis;
    (s.p.cwiseAbs() - h).maxCoeff(&axis);  // the face the sample is on
    double want = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k)
      if (k != axis) want = std::min(want, h[k] - std::abs(s.p[k]));
    // measured on the sample's own surface patch up to the reach; +inf beyond
    if (want <= m->options.sharp_edge_reach) EXPECT_NEAR(s.sharp_edge_distance, want, 1e-12);
    else EXPECT_EQ(s.sharp_edge_distance, std::numeric_limits<double>::infinity());
  }
  // all 8 vertices are alike (corners): one curvature value up to rounding, so curv = 0
  EXPECT_NEAR(m->curvature().abs_hi, m->curvature().abs_lo, 1e-9 * m->curvature().abs_hi);
  for (double c : m->curvature().normalized) EXPECT_EQ(c, 0.0);
}

TEST(ObjectModel, DeterministicAndSeedDependent) {
  ObjectModelOptions o;
  o.sample_step = 0.01;
  auto a = buildObjectModel(makeMug(), "mug", o), b = buildObjectModel(makeMug(), "mug", o);
  ASSERT_EQ(a->samples.size(), b->samples.size());
  for (std::size_t i = 0; i < a->samples.size(); ++i) EXPECT_EQ(a->samples[i].p, b->samples[i].p);
  o.seed = 2;
  auto c = buildObjectModel(makeMug(), "mug", o);
  EXPECT_NE(a->samples.front().p, c->samples.front().p);
}

TEST(ObjectModel, MugBuriedSamplesAreExactlyTheOverlap) {
  const TriangleMesh mug = makeMug();
  const auto parts = test::connectedPieces(mug);
  ASSERT_EQ(parts.size(), 2u);  // cup and handle
  std::vector<SurfaceQuery> part_query;
  for (const auto& p : parts) part_query.emplace_back(p);
  ObjectModelOptions keep;
  keep.drop_buried_samples = false;
  auto all = buildObjectModel(mug, "mug", keep);
  auto kept = buildObjectModel(mug, "mug", ObjectModelOptions{});
  // a sample is buried when, moved a little along its normal, it is inside the other part
  const double probe = keep.buried_probe * keep.sample_step;
  int buried = 0;
  for (const auto& s : all->samples) {
    bool in_other = false;
    for (const auto& q : part_query) in_other = in_other || q.inside(s.p + probe * s.n);
    buried += in_other;
  }
  EXPECT_GT(buried, 0);
  EXPECT_EQ(kept->buried_samples_removed, buried);
  EXPECT_EQ(kept->samples.size() + buried, all->samples.size());
  for (const auto& s : kept->samples) EXPECT_FALSE(kept->surface().inside(s.p + probe * s.n));
}

TEST(ObjectModel, OpenSurfaceKeepsAllSamples) {
  // a tray: an open-top box (5 faces) whose normals face into it. Every ray vote from above its
  // floor hits a wall or the floor from the front, so the probes would all count as inside
  // (all samples dropped); but a surface that has no inside buries nothing
  TriangleMesh m = makeBox(Vec3(0.1, 0.1, 0.1));
  std::vector<std::array<int, 3>> kept;
  for (int t = 0; t < 12; ++t)
    if (m.faceNormal(t).z() < 0.5) kept.push_back({m.triangles[t][0], m.triangles[t][2], m.triangles[t][1]});
  m.triangles = kept;
  ObjectModelOptions off;
  off.drop_buried_samples = false;
  auto a = buildObjectModel(m, "open box", ObjectModelOptions{});
  auto b = buildObjectModel(m, "open box", off);
  EXPECT_FALSE(a->buried_filter_applied);
  EXPECT_EQ(a->samples.size(), b->samples.size());
  EXPECT_EQ(a->report.boundary_edges, 4);
  int probes_inside = 0;
  for (const auto& x : b->samples) probes_inside += b->surface().inside(x.p + off.buried_probe * off.sample_step * x.n);
  EXPECT_GT(probes_inside, static_cast<int>(b->samples.size()) / 2);  // what the filter would have done
}

TEST(ObjectModel, BadOptionsThrow) {
  ObjectModelOptions o;
  o.sample_step = 0.0;
  EXPECT_THROW(buildObjectModel(makeBox(Vec3::Ones()), "b", o), Error);
  o = {};
  o.leaf_size = 0;
  EXPECT_THROW(buildObjectModel(makeBox(Vec3::Ones()), "b", o), Error);
  o = {};
  o.sharp_edge_angle = 4.0;
  EXPECT_THROW(buildObjectModel(makeBox(Vec3::Ones()), "b", o), Error);
}

TEST(ObjectSpec, ReadsAndResolvesRelativePaths) {
  const fs::path d = tmpDir();
  saveMesh((d / "b.obj").string(), makeBox(Vec3(1, 2, 4)));
  writeText(d / "b.yaml", "mesh: b.obj\ntarget_size: 0.2\ndescription: a test box\n");
  const ObjectSpec s = readObjectSpec((d / "b.yaml").string());
  EXPECT_EQ(fs::path(s.mesh_path), fs::absolute(d / "b.obj").lexically_normal());
  EXPECT_DOUBLE_EQ(s.load.target_size, 0.2);
  EXPECT_EQ(s.description, "a test box");
  auto m = loadObjectModel((d / "b.yaml").string(), {}, ObjectModelOptions{});
  EXPECT_NEAR(m->bounds.size().z(), 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(m->applied_scale, 0.05);
  MeshLoadOptions over;
  over.scale = 0.01;  // an explicit scale overrides the descriptor
  EXPECT_NEAR(loadObjectModel((d / "b.yaml").string(), over, ObjectModelOptions{})->bounds.size().z(), 0.04, 1e-12);
}

TEST(ObjectSpec, ErrorsNameFileAndLine) {
  const fs::path d = tmpDir();
  auto expectError = [&](const std::string& text, const std::string& where_part) {
    writeText(d / "bad.yaml", text);
    try {
      readObjectSpec((d / "bad.yaml").string());
      ADD_FAILURE() << "no error for: " << text;
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), (d / "bad.yaml").string());
      EXPECT_NE(e.where().find(where_part), std::string::npos) << e.what();
    }
  };
  expectError("mesh: b.obj\ncolour: red\n", "line 2");
  expectError("mesh: b.obj\nscale: big\n", "line 2");
  expectError("mesh: b.obj\nscale: 2\ntarget_size: 0.1\n", "line 3");
  expectError("description: no mesh\n", "line 1");
  expectError("mesh: [a, b]\n", "line 1");
  EXPECT_THROW(readObjectSpec((d / "missing.yaml").string()), Error);
}

TEST(ObjectSpec, ShippedObjectsLoad) {
  const fs::path dir = fs::path(GRASPGEN_SOURCE_DIR) / "objects";
  struct Expect { const char* name; Vec3 size; bool generated; };
  const Expect objects[] = {{"box", Vec3(0.06, 0.06, 0.10), true},
                            {"cylinder", Vec3(0.07, 0.07, 0.12), true},
                            {"sphere", Vec3(0.08, 0.08, 0.08), true},
                            {"mug", Vec3(0.0, 0.08, 0.10), true}};
  for (const auto& o : objects) {
    const auto path = (dir / (std::string(o.name) + ".yaml")).string();
    ASSERT_TRUE(fs::exists(path)) << path;
    ObjectModelOptions opt;
    opt.sample_step = 0.01;
    auto m = loadObjectModel(path, {}, opt);
    EXPECT_TRUE(m->report.closed) << o.name;
    EXPECT_EQ(m->report.flipped_triangles + m->report.inward_patches_flipped, 0) << o.name;
    const Vec3 size = m->bounds.size();
    for (int k = 0; k < 3; ++k)
      if (o.size[k] > 0) {
        EXPECT_NEAR(size[k], o.size[k], 0.002) << o.name << " axis " << k;
      }
  }
  for (const char* name : {"horse", "bunny"}) {
    const auto path = (dir / (std::string(name) + ".yaml")).string();
    ASSERT_TRUE(fs::exists(path)) << path;
    const ObjectSpec s = readObjectSpec(path);
    EXPECT_GT(s.load.target_size, 0.1) << name;
  }
}
