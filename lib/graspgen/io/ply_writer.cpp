#include "graspgen/io/ply_writer.hpp"

#include <sstream>

#include "graspgen/core/atomic_file.hpp"
#include "graspgen/core/error.hpp"

namespace graspgen {

void writePly(const std::filesystem::path& path, const PlyPoints& pts) {
  const size_t n = pts.positions.size();
  ensure(pts.normals.empty() || pts.normals.size() == n, "ply normals size");
  ensure(pts.colors.empty() || pts.colors.size() == n, "ply colors size");
  for (const auto& f : pts.fields) ensure(f.second.size() == n, "ply field size: " + f.first);
  std::ostringstream s;
  s.precision(9);
  s << "ply\nformat ascii 1.0\nelement vertex " << n << "\nproperty double x\nproperty double y\nproperty double z\n";
  if (!pts.normals.empty()) s << "property double nx\nproperty double ny\nproperty double nz\n";
  if (!pts.colors.empty()) s << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  for (const auto& f : pts.fields) s << "property double " << f.first << "\n";
  s << "end_header\n";
  for (size_t i = 0; i < n; ++i) {
    const Vec3& p = pts.positions[i];
    s << p.x() << ' ' << p.y() << ' ' << p.z();
    if (!pts.normals.empty()) s << ' ' << pts.normals[i].x() << ' ' << pts.normals[i].y() << ' ' << pts.normals[i].z();
    if (!pts.colors.empty())
      s << ' ' << int(pts.colors[i][0]) << ' ' << int(pts.colors[i][1]) << ' ' << int(pts.colors[i][2]);
    for (const auto& f : pts.fields) s << ' ' << f.second[i];
    s << '\n';
  }
  writeFileAtomic(path, s.str());
}

void writePly(const std::filesystem::path& path, const PlyMesh& m) {
  ensure(m.colors.empty() || m.colors.size() == m.vertices.size(), "ply mesh colors size");
  std::ostringstream s;
  s.precision(9);
  s << "ply\nformat ascii 1.0\nelement vertex " << m.vertices.size()
    << "\nproperty double x\nproperty double y\nproperty double z\n";
  if (!m.colors.empty()) s << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  s << "element face " << m.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const Vec3& p = m.vertices[i];
    s << p.x() << ' ' << p.y() << ' ' << p.z();
    if (!m.colors.empty()) s << ' ' << int(m.colors[i][0]) << ' ' << int(m.colors[i][1]) << ' ' << int(m.colors[i][2]);
    s << '\n';
  }
  for (const auto& t : m.triangles) s << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  writeFileAtomic(path, s.str());
}

void appendMesh(PlyMesh& a, const PlyMesh& b, std::array<std::uint8_t, 3> c) {
  const int off = static_cast<int>(a.vertices.size());
  if (a.colors.size() != a.vertices.size()) a.colors.resize(a.vertices.size(), {200, 200, 200});
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  a.colors.resize(a.vertices.size(), c);
  for (const auto& t : b.triangles) a.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
}

}  // namespace graspgen
