// Validation and repair: each defect is built by hand on a box (12 triangles, 8 vertices, 18
// edges) so the expected counts are known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "graspgen/core/error.hpp"
#include "graspgen/mesh/mesh_topology.hpp"
#include "graspgen/mesh/mesh_validation.hpp"
#include "graspgen/mesh/primitives.hpp"

using namespace graspgen;

namespace {
// every manifold edge seen in opposite directions by its two faces
int inconsistentEdges(const TriangleMesh& m) {
  const EdgeTopology topo = buildEdgeTopology(m);
  int bad = 0;
  for (int e = 0; e < topo.edgeCount(); ++e) {
    if (topo.faceCount(e) != 2) continue;
    const auto [a, b] = topo.edges[e];
    const bool f = directedEdgeSlot(m.triangles[topo.faces[topo.face_begin[e]]], a, b) >= 0;
    const bool g = directedEdgeSlot(m.triangles[topo.faces[topo.face_begin[e] + 1]], a, b) >= 0;
    bad += f == g;
  }
  return bad;
}
}  // namespace

TEST(Topology, BoxHas18ManifoldEdges) {
  const EdgeTopology t = buildEdgeTopology(makeBox(Vec3::Ones()));
  EXPECT_EQ(t.edgeCount(), 18);  // 12 cube edges + 6 face diagonals
  for (int e = 0; e < t.edgeCount(); ++e) EXPECT_EQ(t.faceCount(e), 2);
}

TEST(Validation, CleanBoxIsClosedAndUntouched) {
  TriangleMesh m = makeBox(Vec3(1, 2, 3));
  const TriangleMesh before = m;
  const MeshReport r = validateAndRepair(m, "box");
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(r.triangles, 12);
  EXPECT_EQ(r.vertices, 8);
  EXPECT_EQ(r.boundary_edges, 0);
  EXPECT_EQ(r.non_manifold_edges, 0);
  EXPECT_EQ(r.flipped_triangles, 0);
  EXPECT_EQ(r.inward_patches_flipped, 0);
  EXPECT_EQ(r.patches, 1);
  EXPECT_EQ(r.closed_patches, 1);
  EXPECT_NEAR(r.signed_volume, 6.0, 1e-12);
  EXPECT_TRUE(r.notes.empty());
  EXPECT_EQ(m.triangles, before.triangles);
}

TEST(Validation, DropsDegenerateDuplicateAndUnused) {
  TriangleMesh m = makeBox(Vec3::Ones());
  m.vertices.push_back(Vec3(5, 5, 5));                  // unused vertex 8
  m.vertices.push_back(0.5 * (m.vertices[0] + m.vertices[7]));  // 9: on the diagonal 0-7
  m.triangles.push_back({0, 0, 1});                     // repeated index
  m.triangles.push_back({0, 7, 9});                     // collinear: zero area
  m.triangles.push_back(m.triangles[3]);                // duplicate, same winding
  const auto f = m.triangles[5];
  m.triangles.push_back({f[0], f[2], f[1]});            // duplicate, reversed
  const MeshReport r = validateAndRepair(m, "box");
  EXPECT_EQ(r.repeated_index_triangles, 1);
  EXPECT_EQ(r.zero_area_triangles, 1);
  EXPECT_EQ(r.duplicate_triangles, 2);
  EXPECT_EQ(r.unused_vertices, 2);  // 8 and 9 (9 only used by the dropped face)
  EXPECT_EQ(r.triangles, 12);
  EXPECT_EQ(r.vertices, 8);
  EXPECT_TRUE(r.closed);
  EXPECT_NEAR(r.signed_volume, 1.0, 1e-12);
  EXPECT_EQ(r.notes.size(), 4u);
}

TEST(Validation, KeepsAThinTriangleOfNonZeroArea) {
  // height 1e-6 m on a 1 m base: an area of 5e-7 m^2, far from zero (a degenerate face is one
  // whose height is below 1e-10 of its length); a sliver of a long cylinder side looks like this
  TriangleMesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1e-6, 0)};
  m.triangles = {{0, 1, 2}};
  const MeshReport r = validateAndRepair(m, "sliver");
  EXPECT_EQ(r.zero_area_triangles, 0);
  EXPECT_EQ(r.triangles, 1);
  EXPECT_EQ(r.boundary_edges, 3);
}

TEST(Validation, MakesWindingConsistentAndOutward) {
  TriangleMesh m = makeBox(Vec3::Ones());
  std::swap(m.triangles[2][1], m.triangles[2][2]);  // one face reversed: 3 inconsistent edges
  MeshReport r = validateAndRepair(m, "box");
  EXPECT_EQ(r.inconsistent_edges, 3);
  EXPECT_EQ(r.flipped_triangles, 1);  // the minority side
  EXPECT_EQ(inconsistentEdges(m), 0);
  EXPECT_NEAR(r.signed_volume, 1.0, 1e-12);

  TriangleMesh inv = makeBox(Vec3::Ones());
  for (auto& t : inv.triangles) std::swap(t[1], t[2]);  // all inward
  r = validateAndRepair(inv, "box");
  EXPECT_EQ(r.inconsistent_edges, 0);
  EXPECT_EQ(r.inward_patches_flipped, 1);
  EXPECT_NEAR(r.signed_volume, 1.0, 1e-12);
}

TEST(Validation, CavityWallFacesInward) {
  // a hollow box: outer shell 2 m, inner shell 1 m given outward too; the inner one must end
  // up facing into the cavity, so the volume is 8 - 1 = 7
  TriangleMesh m = makeBox(Vec3::Constant(2.0));
  m.append(makeBox(Vec3::Ones()));
  const MeshReport r = validateAndRepair(m, "hollow");
  EXPECT_EQ(r.closed_patches, 2);
  EXPECT_EQ(r.inward_patches_flipped, 1);
  EXPECT_NEAR(r.signed_volume, 7.0, 1e-12);
  EXPECT_TRUE(r.closed);
}

TEST(Validation, OverlappingPartsStayOutward) {
  // the mug: the handle's ends are sunk into the wall; it is no cavity
  TriangleMesh m = makeMug();
  const MeshReport r = validateAndRepair(m, "mug");
  EXPECT_EQ(r.closed_patches, 2);
  EXPECT_EQ(r.inward_patches_flipped, 0);
  EXPECT_TRUE(r.closed);
}

TEST(Validation, ReportsBoundaryAndNonManifold) {
  TriangleMesh open = makeBox(Vec3::Ones());
  open.triangles.pop_back();  // one triangle missing: 3 boundary edges
  MeshReport r = validateAndRepair(open, "open");
  EXPECT_EQ(r.boundary_edges, 3);
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.closed_patches, 0);

  // a fin: a third face on a box edge
  TriangleMesh fin = makeBox(Vec3::Ones());
  const auto e = fin.triangles[0];
  fin.vertices.push_back(Vec3(3, 3, 3));
  fin.triangles.push_back({e[0], e[1], 8});
  r = validateAndRepair(fin, "fin");
  EXPECT_EQ(r.non_manifold_edges, 1);
  EXPECT_EQ(r.boundary_edges, 2);
  EXPECT_FALSE(r.closed);
}

TEST(Validation, MoebiusStripIsNonOrientable) {
  // a strip of 5 quads whose ends are joined with a half twist
  TriangleMesh m;
  const int n = 5;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * 3.14159265358979 * i / n;
    m.vertices.push_back(Vec3(std::cos(a), std::sin(a), -0.2));
    m.vertices.push_back(Vec3(std::cos(a), std::sin(a), 0.2));
  }
  for (int i = 0; i < n; ++i) {
    int a = 2 * i, b = 2 * i + 1, c = 2 * ((i + 1) % n), d = c + 1;
    if (i == n - 1) std::swap(c, d);  // the twist
    m.triangles.push_back({a, c, d});
    m.triangles.push_back({a, d, b});
  }
  const MeshReport r = validateAndRepair(m, "moebius");
  EXPECT_EQ(r.non_orientable_patches, 1);
  EXPECT_FALSE(r.closed);
}

TEST(Validation, RefusesWhatCannotBeUsed) {
  TriangleMesh empty;
  EXPECT_THROW(validateAndRepair(empty, "e.stl"), Error);
  TriangleMesh nan = makeBox(Vec3::Ones());
  nan.vertices[3].x() = std::numeric_limits<double>::quiet_NaN();
  try {
    validateAndRepair(nan, "nan.obj");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "nan.obj");
    EXPECT_EQ(e.where(), "vertex 3");
  }
  TriangleMesh inf = makeBox(Vec3::Ones());
  inf.vertices[0].z() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(validateAndRepair(inf, "inf.obj"), Error);
  TriangleMesh bad_index = makeBox(Vec3::Ones());
  bad_index.triangles[4][2] = 8;
  EXPECT_THROW(validateAndRepair(bad_index, "idx.obj"), Error);
  TriangleMesh flat;
  flat.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)};
  flat.triangles = {{0, 1, 2}, {0, 0, 1}};
  try {
    validateAndRepair(flat, "flat.ply");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "flat.ply");
    EXPECT_NE(std::string(e.what()).find("degenerate"), std::string::npos);
  }
}

// the topology validation hands back is the repaired mesh's, flips and removals included
TEST(Validation, ReturnsTheRepairedMeshTopology) {
  TriangleMesh flipped = makeBox(Vec3::Ones());
  std::swap(flipped.triangles[2][1], flipped.triangles[2][2]);  // one face reversed
  TriangleMesh inward = makeBox(Vec3::Constant(2.0));
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);  // the whole patch reversed
  inward.append(makeBox(Vec3::Ones()));                     // and a cavity wall
  TriangleMesh dropped = makeBox(Vec3::Ones());
  dropped.triangles.push_back(dropped.triangles[0]);        // a duplicate face
  dropped.vertices.push_back(Vec3(5, 5, 5));                // an unused vertex
  for (TriangleMesh m : {flipped, inward, dropped}) {
    EdgeTopology topo;
    const MeshReport r = validateAndRepair(m, "box", &topo);
    EXPECT_GT(r.flipped_triangles + r.inward_patches_flipped + r.duplicate_triangles, 0);
    const EdgeTopology want = buildEdgeTopology(m);
    EXPECT_EQ(topo.edges, want.edges);
    EXPECT_EQ(topo.face_begin, want.face_begin);
    EXPECT_EQ(topo.faces, want.faces);
    EXPECT_EQ(topo.face_edges, want.face_edges);
  }
}
