// graspgen make-object KIND OUT.obj [size options]: writes a closed, outward primitive mesh
// (box, cylinder, sphere, capsule, mug) for objects/ or for tests. Sizes in metres.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "common/command.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/mesh/mesh_io.hpp"
#include "graspgen/mesh/mesh_validation.hpp"
#include "graspgen/mesh/primitives.hpp"

namespace {

struct MakeArgs {
  std::string kind, out;
  std::vector<double> size{0.06, 0.06, 0.10};
  double radius = -1.0, height = -1.0;
  int segments = 64, subdivisions = 4;
  graspgen::MugShape mug;
};

int makeObject(const MakeArgs& a) {
  using namespace graspgen;
  TriangleMesh m;
  if (a.kind == "box") {
    if (a.size.size() != 3) throw Error("", "--size", "expected 3 side lengths, got " + std::to_string(a.size.size()), "--size X Y Z");
    m = makeBox(Vec3(a.size[0], a.size[1], a.size[2]));
  } else if (a.kind == "cylinder") {
    m = makeCylinder(a.radius > 0 ? a.radius : 0.035, a.height > 0 ? a.height : 0.12, a.segments);
  } else if (a.kind == "sphere") {
    m = makeIcosphere(a.radius > 0 ? a.radius : 0.04, a.subdivisions);
  } else if (a.kind == "capsule") {
    m = makeCapsule(a.radius > 0 ? a.radius : 0.02, a.height > 0 ? a.height : 0.08, a.segments);
  } else if (a.kind == "mug") {
    MugShape s = a.mug;
    if (a.radius > 0) s.outer_radius = a.radius;
    if (a.height > 0) s.height = a.height;
    m = makeMug(s);
  } else {
    throw Error("", "KIND", "expected box, cylinder, sphere, capsule or mug, got '" + a.kind + "'", "pick one of those");
  }
  // what we ship must need no repair: closed and outward as built
  TriangleMesh check = m;
  const MeshReport r = validateAndRepair(check, a.out);
  ensure(r.closed && r.notes.empty(), "generated " + a.kind + " is not a clean closed mesh");
  saveMesh(a.out, m);
  const Aabb b = m.bounds();
  std::printf("%s: %s, %zu triangles, %zu vertices, size %.4f x %.4f x %.4f m, volume %.6g m^3\n", a.out.c_str(),
              a.kind.c_str(), m.triangles.size(), m.vertices.size(), b.size().x(), b.size().y(), b.size().z(),
              m.signedVolume());
  return 0;
}

const graspgen::app::Register reg{{"make-object", "write a primitive object mesh (box, cylinder, sphere, capsule, mug)",
                                   [](CLI::App& app) {
                                     auto a = std::make_shared<MakeArgs>();
                                     app.add_option("KIND", a->kind, "box | cylinder | sphere | capsule | mug")->required();
                                     app.add_option("OUT", a->out, "output mesh (.obj, .ply, .stl, .glb)")->required();
                                     app.add_option("--size", a->size, "box: full side lengths X Y Z (m)")->expected(3);
                                     app.add_option("--radius", a->radius, "cylinder 0.035, sphere 0.04, capsule 0.02, mug 0.04 (m)");
                                     app.add_option("--height", a->height, "cylinder 0.12, capsule length 0.08, mug 0.10 (m)");
                                     app.add_option("--segments", a->segments, "cylinder/capsule segments around")->capture_default_str();
                                     app.add_option("--subdivisions", a->subdivisions, "sphere: icosphere subdivisions")->capture_default_str();
                                     app.add_option("--wall", a->mug.wall, "mug wall thickness")->capture_default_str();
                                     app.add_option("--bottom", a->mug.bottom, "mug bottom thickness")->capture_default_str();
                                     app.add_option("--handle-radius", a->mug.handle_radius, "mug handle arc radius")->capture_default_str();
                                     app.add_option("--handle-thickness", a->mug.handle_thickness, "mug handle tube radius")->capture_default_str();
                                     app.add_option("--handle-offset", a->mug.handle_offset, "mug handle arm length")->capture_default_str();
                                     app.add_option("--mug-segments", a->mug.segments, "mug segments around")->capture_default_str();
                                     return [a] { return makeObject(*a); };
                                   }}};

}  // namespace
