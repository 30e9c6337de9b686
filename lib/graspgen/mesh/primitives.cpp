// Primitive shapes. Convex shapes are oriented by a test against their centre; the mug (not
// convex) is built from surfaces of revolution and sweeps whose orientation is fixed by their
// signed volume, so no winding is hand-derived.
#include "graspgen/mesh/primitives.hpp"

#include <cmath>
#include <map>
#include <string>

#include "graspgen/core/error.hpp"

namespace graspgen {
namespace {

constexpr double kPi = 3.14159265358979323846;

void require(bool ok, const char* where, const std::string& what) {
  if (!ok) throw Error("", where, "expected " + what, "pass sensible shape dimensions");
}

// makes every triangle of a convex mesh face away from the centre c
void orientConvex(TriangleMesh& m, const Vec3& c) {
  for (auto& f : m.triangles) {
    const Vec3& a = m.vertices[f[0]];
    const Vec3 n = (m.vertices[f[1]] - a).cross(m.vertices[f[2]] - a);
    const Vec3 centroid = (a + m.vertices[f[1]] + m.vertices[f[2]]) / 3.0;
    if (n.dot(centroid - c) < 0.0) std::swap(f[1], f[2]);
  }
}

// flips a closed component built with a consistent winding so that its volume is positive
void orientBySignedVolume(TriangleMesh& m) {
  if (m.signedVolume() < 0.0)
    for (auto& f : m.triangles) std::swap(f[1], f[2]);
}

void addQuad(TriangleMesh& m, int a, int b, int c, int d) {
  m.triangles.push_back({a, b, c});
  m.triangles.push_back({a, c, d});
}

// surface of revolution about z of a profile polyline (r, z); points with r == 0 become poles.
// consecutive profile points are joined by bands; the winding is consistent along the profile.
TriangleMesh revolve(const std::vector<std::pair<double, double>>& profile, int segments) {
  TriangleMesh m;
  std::vector<std::vector<int>> rings;  // per profile point: segments indices, or 1 for a pole
  for (const auto& [r, z] : profile) {
    std::vector<int> ring;
    if (r == 0.0) {
      ring.push_back(static_cast<int>(m.vertices.size()));
      m.vertices.emplace_back(0.0, 0.0, z);
    } else {
      for (int s = 0; s < segments; ++s) {
        const double a = 2.0 * kPi * s / segments;
        ring.push_back(static_cast<int>(m.vertices.size()));
        m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z);
      }
    }
    rings.push_back(ring);
  }
  for (std::size_t k = 0; k + 1 < rings.size(); ++k) {
    const auto& A = rings[k];
    const auto& B = rings[k + 1];
    for (int s = 0; s < segments; ++s) {
      const int s1 = (s + 1) % segments;
      if (A.size() == 1 && B.size() == 1) continue;
      if (A.size() == 1) m.triangles.push_back({A[0], B[s], B[s1]});
      else if (B.size() == 1) m.triangles.push_back({A[s], B[0], A[s1]});
      else addQuad(m, A[s], B[s], B[s1], A[s1]);
    }
  }
  return m;
}

}  // namespace

TriangleMesh makeBox(const Vec3& size) {
  require(size.allFinite() && (size.array() > 0.0).all(), "makeBox", "positive side lengths");
  TriangleMesh m;
  const Vec3 h = 0.5 * size;
  for (int i = 0; i < 8; ++i)  // bit 0: x, bit 1: y, bit 2: z
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  // each face: the four corners in cyclic order; orientation fixed below
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
  for (const auto& f : faces) addQuad(m, f[0], f[1], f[2], f[3]);
  orientConvex(m, Vec3::Zero());
  return m;
}

TriangleMesh makeIcosphere(double radius, int subdivisions) {
  require(radius > 0.0 && std::isfinite(radius), "makeIcosphere", "radius > 0");
  require(subdivisions >= 0 && subdivisions <= 8, "makeIcosphere", "0 <= subdivisions <= 8");
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  const double base[12][3] = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0}, {0, -1, p}, {0, 1, p},
                              {0, -1, -p}, {0, 1, -p}, {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
  for (const auto& v : base) m.vertices.push_back(Vec3(v[0], v[1], v[2]).normalized());
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      const int i = static_cast<int>(m.vertices.size());
      m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      mid.emplace(key, i);
      return i;
    };
    std::vector<std::array<int, 3>> next;
    next.reserve(m.triangles.size() * 4);
    for (const auto& f : m.triangles) {
      const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    m.triangles = std::move(next);
  }
  for (Vec3& v : m.vertices) v *= radius;
  orientConvex(m, Vec3::Zero());
  return m;
}

TriangleMesh makeCylinder(double radius, double length, int segments) {
  require(radius > 0.0 && std::isfinite(radius), "makeCylinder", "radius > 0");
  require(length > 0.0 && std::isfinite(length), "makeCylinder", "length > 0");
  require(segments >= 3, "makeCylinder", "segments >= 3");
  TriangleMesh m = revolve({{0.0, -0.5 * length}, {radius, -0.5 * length}, {radius, 0.5 * length}, {0.0, 0.5 * length}},
                           segments);
  orientConvex(m, Vec3::Zero());
  return m;
}

TriangleMesh makeCapsule(double radius, double length, int segments) {
  require(radius > 0.0 && std::isfinite(radius), "makeCapsule", "radius > 0");
  require(length >= 0.0 && std::isfinite(length), "makeCapsule", "length >= 0");
  require(segments >= 4, "makeCapsule", "segments >= 4");
  const int rings = std::max(2, segments / 4);  // latitude rings per half sphere, pole excluded
  std::vector<std::pair<double, double>> profile;
  profile.emplace_back(0.0, -0.5 * length - radius);
  for (int k = 1; k <= rings; ++k) {
    const double a = 0.5 * kPi * k / rings;  // polar angle from the bottom pole
    profile.emplace_back(radius * std::sin(a), -0.5 * length - radius * std::cos(a));
  }
  for (int k = rings; k >= 1; --k) {
    if (k == rings && length == 0.0) continue;  // a sphere: the two equators coincide
    const double a = 0.5 * kPi * k / rings;
    profile.emplace_back(radius * std::sin(a), 0.5 * length + radius * std::cos(a));
  }
  profile.emplace_back(0.0, 0.5 * length + radius);
  TriangleMesh m = revolve(profile, segments);
  orientConvex(m, Vec3::Zero());
  return m;
}

namespace {

// a closed tube of radius t swept along a planar centreline in the xz plane (y = 0), with flat
// end caps; the centreline must bend with a radius larger than t
TriangleMesh sweepTube(const std::vector<Vec3>& line, double t, int around) {
  TriangleMesh m;
  const Vec3 B = Vec3::UnitY();
  const int n = static_cast<int>(line.size());
  for (int i = 0; i < n; ++i) {
    // tangent by central differences; the binormal is y for a curve in the xz plane
    const Vec3 T = (line[std::min(i + 1, n - 1)] - line[std::max(i - 1, 0)]).normalized();
    const Vec3 N = B.cross(T);
    for (int s = 0; s < around; ++s) {
      const double a = 2.0 * kPi * s / around;
      m.vertices.push_back(line[i] + t * (std::cos(a) * N + std::sin(a) * B));
    }
  }
  for (int i = 0; i + 1 < n; ++i)
    for (int s = 0; s < around; ++s) {
      const int s1 = (s + 1) % around;
      addQuad(m, i * around + s, (i + 1) * around + s, (i + 1) * around + s1, i * around + s1);
    }
  const int c0 = static_cast<int>(m.vertices.size());
  m.vertices.push_back(line.front());
  const int c1 = static_cast<int>(m.vertices.size());
  m.vertices.push_back(line.back());
  for (int s = 0; s < around; ++s) {
    const int s1 = (s + 1) % around;
    m.triangles.push_back({c0, s, s1});
    m.triangles.push_back({c1, (n - 1) * around + s1, (n - 1) * around + s});
  }
  orientBySignedVolume(m);
  return m;
}

}  // namespace

TriangleMesh makeMug(const MugShape& s) {
  const double R = s.outer_radius, Ri = s.outer_radius - s.wall, t = s.handle_thickness, Rh = s.handle_radius;
  require(R > 0.0 && s.wall > 0.0 && Ri > 0.0, "makeMug", "0 < wall < outer_radius");
  require(s.height > s.bottom && s.bottom > 0.0, "makeMug", "0 < bottom < height");
  require(s.segments >= 8, "makeMug", "segments >= 8");
  require(t > 0.0 && Rh > t, "makeMug", "0 < handle_thickness < handle_radius");
  require(s.handle_offset >= 0.0, "makeMug", "handle_offset >= 0");
  // the handle's end caps (discs of radius t facing the axis) must lie inside the wall:
  // their rim reaches sqrt(x0^2 + t^2) from the axis, their centre x0
  require(std::sqrt(R * R - std::min(R * R, t * t)) > Ri, "makeMug", "a handle tube thin enough to end inside the wall");
  const double x0 = 0.5 * (Ri + std::sqrt(R * R - t * t));
  const double zm = 0.5 * s.height, xc = R + s.handle_offset;
  require(zm + Rh + t < s.height && zm - Rh - t > 0.0, "makeMug", "a handle that fits the height (handle_radius + thickness < height / 2)");

  // the cup: outer bottom centre -> outer rim -> inner rim -> inner bottom centre
  TriangleMesh mug = revolve({{0.0, 0.0}, {R, 0.0}, {R, s.height}, {Ri, s.height}, {Ri, s.bottom}, {0.0, s.bottom}},
                             s.segments);
  orientBySignedVolume(mug);

  // the handle centreline: top arm from inside the wall out to xc, a half circle, bottom arm back
  std::vector<Vec3> line;
  const int arm_steps = 4, arc_steps = std::max(8, s.segments / 2);
  for (int i = 0; i < arm_steps; ++i) line.emplace_back(x0 + (xc - x0) * i / arm_steps, 0.0, zm + Rh);
  for (int i = 0; i <= arc_steps; ++i) {
    const double a = 0.5 * kPi - kPi * i / arc_steps;
    line.emplace_back(xc + Rh * std::cos(a), 0.0, zm + Rh * std::sin(a));
  }
  for (int i = 1; i <= arm_steps; ++i) line.emplace_back(xc + (x0 - xc) * i / arm_steps, 0.0, zm - Rh);
  mug.append(sweepTube(line, t, std::max(12, s.segments / 2)));
  return mug;
}

}  // namespace graspgen
