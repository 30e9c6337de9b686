#include "object_shell.hpp"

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

}  // namespace

ObjectShell objectShell(const TriMesh& mesh, double depth, double mass) {
  ObjectShell out;
  massProperties(mesh, mass, out);
  // the prisms go inward: against the winding's normal when the mesh is inside out
  double signed_volume = 0.0;
  for (const auto& t : mesh.triangles)
    signed_volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  const double outward = signed_volume < 0 ? -1.0 : 1.0;
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    Vec3 n = (b - a).cross(c - a);
    const double area2 = n.norm();
    // a sliver (shortest altitude under 10 um) has no room for a contact and breaks the hull
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    if (area2 < 1e-12 || area2 / longest < 1e-5) continue;
    n *= outward / area2;
    const Vec3 d = -depth * n;
    std::string verts;
    for (const Vec3& v : {a, b, c, Vec3(a + d), Vec3(b + d), Vec3(c + d)})
      verts += num(v.x()) + " " + num(v.y()) + " " + num(v.z()) + " ";
    const std::string name = "obj" + std::to_string(out.pieces++);
    out.assets += "<mesh name=\"" + name + "\" vertex=\"" + verts + "\"/>\n";
    out.geoms += "<geom class=\"object\" type=\"mesh\" mesh=\"" + name + "\"/>\n";
  }
  if (out.pieces == 0) throw InputError("the object mesh has no triangle large enough for a contact");
  return out;
}

}  // namespace replay
