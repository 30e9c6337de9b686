#include "object_shell.hpp"

#include <algorithm>
#include <map>

namespace replay {
namespace {

// volume, centroid and second moment of the solid a closed triangle mesh bounds (tetrahedra from
// the origin, signed); an inside-out mesh gives the same with the sign flipped back
void massProperties(const TriMesh& mesh, double mass, ObjectShell& out) {
  double vol = 0.0;
  Vec3 first = Vec3::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // integral of x x^T
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    const double v = a.dot(b.cross(c)) / 6.0;
    vol += v;
    first += v * (a + b + c) / 4.0;
    const Vec3 s = a + b + c;
    second += v / 20.0 * (s * s.transpose() + a * a.transpose() + b * b.transpose() + c * c.transpose());
  }
  if (vol < 0) vol = -vol, first = -first, second = -second;
  Vec3 lo = mesh.vertices[0], hi = mesh.vertices[0];
  for (const auto& v : mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const Vec3 ext = hi - lo;
  if (vol < 1e-3 * ext.prod() || !std::isfinite(vol)) {  // not closed: the bounding box's solid
    out.volume = 0.0;
    out.com = (lo + hi) / 2;
    out.inertia = Eigen::Matrix3d::Zero();
    out.inertia.diagonal() << mass / 12 * (ext.y() * ext.y() + ext.z() * ext.z()),
        mass / 12 * (ext.x() * ext.x() + ext.z() * ext.z()), mass / 12 * (ext.x() * ext.x() + ext.y() * ext.y());
    return;
  }
  const double rho = mass / vol;
  out.volume = vol;
  out.com = first / vol;
  const Eigen::Matrix3d c_com = rho * (second - vol * out.com * out.com.transpose());
  out.inertia = c_com.trace() * Eigen::Matrix3d::Identity() - c_com;
}


// triangles grown into convex caps (greedy, in triangle order: deterministic): a neighbour across
// a shared edge joins when its normal is within kCapAngle of the seed's and the cap stays convex
// (every vertex on or below every triangle's plane, within kCapTolerance); a cap then is exactly
// the outer face of its piece, so fewer pieces (fewer geom pairs per step) and the same surface
constexpr double kCapCos = 0.9063;          // cos 25 deg
constexpr double kCapTolerance = 2e-5;      // m
constexpr std::size_t kCapMax = 48;         // triangles per cap

struct Face {
  Vec3 n;
  Vec3 v[3];
};

// area of the convex hull of 2D points (monotone chain)
double hullArea(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); h[k++] = p[i++])
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; h[k++] = p[--i])
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < k; ++i) area += h[i].x() * h[i + 1].y() - h[i + 1].x() * h[i].y();
  return std::abs(area) / 2;
}

// t may join the cap: the surface stays convex (every vertex on or below every triangle's plane)
// and so does its outline seen along the seed's normal (a flat ring, the mug's rim, is convex as
// a surface but its hull would close the opening: the outline's hull must be the cap's own area)
bool fitsCap(const std::vector<int>& cap, const Face& t, const std::vector<Face>& faces, const Vec3& seed_n) {
  for (int i : cap) {
    const Face& c = faces[i];
    for (const Vec3& v : t.v)
      if (c.n.dot(v - c.v[0]) > kCapTolerance) return false;
    for (const Vec3& v : c.v)
      if (t.n.dot(v - t.v[0]) > kCapTolerance) return false;
  }
  const Vec3 u = seed_n.unitOrthogonal(), w = seed_n.cross(u);
  std::vector<Eigen::Vector2d> pts;
  double area = 0.0;
  auto add = [&](const Face& f) {
    for (const Vec3& v : f.v) pts.emplace_back(v.dot(u), v.dot(w));
    area += std::abs((f.v[1] - f.v[0]).cross(f.v[2] - f.v[0]).dot(seed_n)) / 2;
  };
  for (int i : cap) add(faces[i]);
  add(t);
  return hullArea(pts) <= area * (1.0 + 1e-3) + 1e-10;
}

std::vector<std::vector<int>> convexCaps(const TriMesh& mesh, const std::vector<Face>& faces, const std::vector<int>& tri_of_face) {
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& t = mesh.triangles[tri_of_face[f]];
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(f));
    }
  }
  std::vector<int> cap_of(faces.size(), -1);
  std::vector<std::vector<int>> caps;
  for (std::size_t seed = 0; seed < faces.size(); ++seed) {
    if (cap_of[seed] >= 0) continue;
    std::vector<int> cap = {static_cast<int>(seed)};
    cap_of[seed] = static_cast<int>(caps.size());
    for (std::size_t k = 0; k < cap.size() && cap.size() < kCapMax; ++k) {
      const auto& t = mesh.triangles[tri_of_face[cap[k]]];
      for (int e = 0; e < 3 && cap.size() < kCapMax; ++e) {
        const int a = t[e], b = t[(e + 1) % 3];
        for (int nb : edge_faces[{std::min(a, b), std::max(a, b)}]) {
          if (cap_of[nb] >= 0 || faces[nb].n.dot(faces[seed].n) < kCapCos || !fitsCap(cap, faces[nb], faces, faces[seed].n)) continue;
          cap_of[nb] = static_cast<int>(caps.size());
          cap.push_back(nb);
          if (cap.size() >= kCapMax) break;
        }
      }
    }
    caps.push_back(cap);
  }
  return caps;
}

}  // namespace

ObjectShell objectShell(const TriMesh& mesh, double depth, double mass) {
  ObjectShell out;
  massProperties(mesh, mass, out);
  // the prisms go inward: against the winding's normal when the mesh is inside out
  double signed_volume = 0.0;
  for (const auto& t : mesh.triangles)
    signed_volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  const double outward = signed_volume < 0 ? -1.0 : 1.0;
  std::vector<Face> faces;
  std::vector<int> tri_of_face;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    const Vec3 n = (b - a).cross(c - a);
    // a sliver (shortest altitude under 10 um) has no room for a contact and breaks the hull
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    if (n.norm() < 1e-12 || n.norm() / longest < 1e-5) continue;
    faces.push_back({n * (outward / n.norm()), {a, b, c}});
    tri_of_face.push_back(static_cast<int>(i));
  }
  for (const auto& cap : convexCaps(mesh, faces, tri_of_face)) {
    Vec3 n = Vec3::Zero();
    for (int f : cap) n += faces[f].n;
    const Vec3 d = -depth * n.normalized();
    std::string verts;
    for (int f : cap)
      for (const Vec3& v : faces[f].v)
        for (const Vec3& w : {v, Vec3(v + d)}) verts += num(w.x()) + " " + num(w.y()) + " " + num(w.z()) + " ";
    const std::string name = "obj" + std::to_string(out.pieces++);
    out.assets += "<mesh name=\"" + name + "\" vertex=\"" + verts + "\"/>\n";
    out.geoms += "<geom class=\"object\" type=\"mesh\" mesh=\"" + name + "\"/>\n";
  }
  if (out.pieces == 0) throw InputError("the object mesh has no triangle large enough for a contact");
  return out;
}

}  // namespace replay
