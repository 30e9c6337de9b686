#include "graspgen/mesh/surface_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

#include "graspgen/core/error.hpp"
#include "graspgen/core/rng.hpp"

namespace graspgen {
namespace {

// beyond this the candidate set would not fit comfortably in memory: the step is too small
constexpr double kMaxCandidates = 2e7;
// longest edge^2 / (2 area) beyond which a triangle is cut in strips rather than bisected (the
// shipped objects' triangles stay below: the cylinder's side faces are at 35)
constexpr double kSliverAspect = 64.0;  // docs/robustness.md, 'Input limits'

struct Candidate {
  int triangle;
  Vec3 bary;
};

// strips of a sliver: cells in (s, u) with P = a + s ((b - a) + u (c - b)), a the corner facing
// the shortest edge; rows of s-length <= L/2 along the long sides, each row cut into cells of
// width <= L/2 (the row's cross-section grows with s): every cell's diameter is <= L and the
// count grows with length / L + area / L^2, whatever the aspect ratio. Appends the cell centres.
void stripTriangle(const TriangleMesh& m, int t, double max_edge, std::vector<Candidate>& out) {
  const auto& f = m.triangles[t];
  const Vec3 p[3] = {m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]};
  int ia = 0;  // corner facing the shortest edge
  double shortest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double e = (p[(k + 2) % 3] - p[(k + 1) % 3]).norm();
    if (e < shortest) { shortest = e; ia = k; }
  }
  const int ib = (ia + 1) % 3, ic = (ia + 2) % 3;
  const double half = 0.5 * max_edge;
  const double side = std::max((p[ib] - p[ia]).norm(), (p[ic] - p[ia]).norm());
  const auto rows = static_cast<long long>(std::ceil(side / half));
  for (long long i = 0; i < std::max(1LL, rows); ++i) {
    const double s0 = double(i) / double(rows), s1 = double(i + 1) / double(rows);
    const auto cells = std::max(1LL, static_cast<long long>(std::ceil(s1 * shortest / half)));
    for (long long j = 0; j < cells; ++j) {
      const double s = 0.5 * (s0 + s1), u = (double(j) + 0.5) / double(cells);
      Vec3 w;
      w[ia] = 1.0 - s;
      w[ib] = s * (1.0 - u);
      w[ic] = s * u;
      out.push_back({t, w});
    }
  }
}

// a corner of a piece: barycentric point w and its position pos(w), computed once per corner
struct Corner {
  Vec3 w, p;
};
struct Piece {
  Corner c[3];
};

// longest-edge bisection of triangle t down to pieces whose longest edge is <= max_edge; appends
// the pieces' centroids (barycentric). On a sliver bisection makes about (length / max_edge)^1.6
// pieces: beyond budget pieces the triangle is cut in strips instead (stripTriangle), so the work
// stays linear in its size. stack: the caller's scratch (no allocation per triangle).
void splitTriangle(const TriangleMesh& m, int t, double max_edge, std::vector<Candidate>& out, double budget,
                   std::vector<Piece>& stack) {
  const std::size_t first = out.size();
  const auto& f = m.triangles[t];
  const Vec3 &a = m.vertices[f[0]], &b = m.vertices[f[1]], &c = m.vertices[f[2]];
  auto corner = [&](const Vec3& w) { return Corner{w, Vec3(w[0] * a + w[1] * b + w[2] * c)}; };
  const double max2 = max_edge * max_edge;
  // a sliver (longest edge^2 over twice the area above kSliverAspect) goes to strips at once
  const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  if (longest2 > max2 && longest2 > kSliverAspect * (b - a).cross(c - a).norm()) {
    stripTriangle(m, t, max_edge, out);
    return;
  }
  stack.clear();
  stack.push_back({{corner(Vec3::UnitX()), corner(Vec3::UnitY()), corner(Vec3::UnitZ())}});
  while (!stack.empty()) {
    if (double(out.size() - first) > budget) {
      out.resize(first);
      stripTriangle(m, t, max_edge, out);
      return;
    }
    const Piece q = stack.back();
    stack.pop_back();
    int longest = 0;  // edge k joins corners k and k+1
    double l2 = -1.0;
    for (int k = 0; k < 3; ++k) {
      const double e2 = (q.c[(k + 1) % 3].p - q.c[k].p).squaredNorm();
      if (e2 > l2) { l2 = e2; longest = k; }
    }
    if (l2 <= max2) {
      out.push_back({t, (q.c[0].w + q.c[1].w + q.c[2].w) / 3.0});
      continue;
    }
    const int i = longest, j = (longest + 1) % 3, k = (longest + 2) % 3;
    const Corner mid = corner(0.5 * (q.c[i].w + q.c[j].w));
    stack.push_back({{q.c[i], mid, q.c[k]}});
    stack.push_back({{mid, q.c[j], q.c[k]}});
  }
}

struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& c) const {
    // splitmix64 finaliser over a mix of the three cell coordinates
    std::uint64_t x = static_cast<std::uint64_t>(c[0]) * 0x9E3779B97F4A7C15ull ^
                      static_cast<std::uint64_t>(c[1]) * 0xC2B2AE3D27D4EB4Full ^
                      static_cast<std::uint64_t>(c[2]) * 0x165667B19E3779F9ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return static_cast<std::size_t>(x ^ (x >> 31));
  }
};

// the candidate points: every triangle cut into pieces of longest edge <= piece, their centres.
// A piece of longest edge L has area <= L^2 sqrt(3)/4, and at least half of that after bisection
// on well-shaped triangles; a sliver (long and thin) is cut into about its length / L pieces
// whatever its area: both are estimated before allocating, per triangle
std::vector<Candidate> makeCandidates(const TriangleMesh& mesh, double step, double piece) {
  double estimate = 0.0;
  std::vector<double> per_triangle(mesh.triangles.size());
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    const auto& f = mesh.triangles[t];
    const Vec3 &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]], &c = mesh.vertices[f[2]];
    const double longest = std::sqrt(std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()}));
    // strips: (2 longest / L + 1) rows of at most (2 shortest / L + 1) cells
    per_triangle[t] = 0.5 * (b - a).cross(c - a).norm() / (0.2 * piece * piece) + 2.0 * longest / piece + 1.0;
    estimate += per_triangle[t];
  }
  if (!(estimate <= kMaxCandidates))
    throw Error("", "sample_step", "expected a step giving at most " + std::to_string(static_cast<long long>(kMaxCandidates)) +
                                       " sampling candidates, the step " + std::to_string(step) + " m on a surface of " +
                                       std::to_string(mesh.area()) + " m^2 needs about " + std::to_string(static_cast<long long>(std::min(estimate, 1e18))),
                "use a larger step or check the mesh scale (units)");
  std::vector<Candidate> cand;
  // bisection pieces may be smaller than the estimate assumes (up to 2.2x as many on the shipped
  // objects): reserving 3x saves the copies of a growing vector, and untouched pages cost no memory
  cand.reserve(static_cast<std::size_t>(std::min(3.0 * estimate, 8e6)));
  std::vector<Piece> stack;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    splitTriangle(mesh, t, piece, cand, 8.0 * per_triangle[t], stack);
    ensure(double(cand.size()) <= 8.0 * kMaxCandidates, "sampling candidates beyond the estimate");
  }
  return cand;
}

using Cell = std::array<std::int64_t, 3>;

// the samples of each grid cell of side step, as linked lists (head per cell, next per sample):
// a dense array over the bounding box when it has few enough cells (the usual case; a hash
// lookup per neighbour cell cost most of the sampling), else a hash map of the heads
class SampleGrid {
 public:
  SampleGrid(const TriangleMesh& mesh, double step, std::size_t candidates)
      : origin_(mesh.bounds().lo), step_(step) {
    const Vec3 extent = (mesh.bounds().hi - origin_) / step;
    nx_ = static_cast<std::int64_t>(std::floor(extent.x())) + 1;
    ny_ = static_cast<std::int64_t>(std::floor(extent.y())) + 1;
    nz_ = static_cast<std::int64_t>(std::floor(extent.z())) + 1;
    dense_ = extent.allFinite() && double(nx_) * double(ny_) * double(nz_) <= std::max(1e6, 4.0 * double(candidates));
    dense_head_.assign(dense_ ? std::size_t(nx_ * ny_ * nz_) : 0, -1);
  }

  Cell cellOf(const Vec3& p) const {
    const Vec3 c = (p - origin_) / step_;
    return Cell{static_cast<std::int64_t>(std::floor(c.x())), static_cast<std::int64_t>(std::floor(c.y())),
                static_cast<std::int64_t>(std::floor(c.z()))};
  }

  // the first sample of cell c, -1 when it has none
  int head(const Cell& c) const {
    if (dense_) {
      if (c[0] < 0 || c[1] < 0 || c[2] < 0 || c[0] >= nx_ || c[1] >= ny_ || c[2] >= nz_) return -1;
      return dense_head_[std::size_t((c[0] * ny_ + c[1]) * nz_ + c[2])];
    }
    const auto it = sparse_head_.find(c);
    return it == sparse_head_.end() ? -1 : it->second;
  }
  // the sample after s in its cell, -1 at the end
  int next(int s) const { return next_[std::size_t(s)]; }

  // adds sample id (the next one: ids count up from 0) to cell c
  void insert(const Cell& cell, int id) {
    if (dense_) {
      // a point on the mesh lies in its bounding box: its cell is in range (clamped for rounding)
      const std::int64_t x = std::clamp<std::int64_t>(cell[0], 0, nx_ - 1), y = std::clamp<std::int64_t>(cell[1], 0, ny_ - 1),
                         z = std::clamp<std::int64_t>(cell[2], 0, nz_ - 1);
      int& h = dense_head_[std::size_t((x * ny_ + y) * nz_ + z)];
      next_.push_back(h);
      h = id;
    } else {
      const auto it = sparse_head_.try_emplace(cell, -1).first;
      next_.push_back(it->second);
      it->second = id;
    }
  }

 private:
  Vec3 origin_;
  double step_;
  std::int64_t nx_ = 0, ny_ = 0, nz_ = 0;
  bool dense_ = false;
  std::vector<int> dense_head_;
  std::unordered_map<Cell, int, CellHash> sparse_head_;
  std::vector<int> next_;
};

// whether a sample closer than step, facing the same side (normals not opposite), lies in the 27
// cells around p: the candidate's own cell first, where the sample that rejects it usually is
// (most candidates are rejected once the surface is covered; the verdict does not depend on the
// order)
bool nearSample(const SampleGrid& grid, const std::vector<SurfaceSample>& out, const Vec3& p, const Vec3& n, double step) {
  const Cell cell = grid.cellOf(p);
  const double h2 = step * step;
  auto tooClose = [&](int dx, int dy, int dz) {
    for (int s = grid.head({cell[0] + dx, cell[1] + dy, cell[2] + dz}); s >= 0; s = grid.next(s))
      if ((out[s].p - p).squaredNorm() < h2 && out[s].n.dot(n) > kOppositeCos) return true;
    return false;
  };
  bool free = !tooClose(0, 0, 0);
  for (int dx = -1; dx <= 1 && free; ++dx)
    for (int dy = -1; dy <= 1 && free; ++dy)
      for (int dz = -1; dz <= 1 && free; ++dz)
        if ((dx || dy || dz) && tooClose(dx, dy, dz)) free = false;
  return !free;
}

}  // namespace

std::vector<SurfaceSample> sampleSurface(const TriangleMesh& mesh, double step, std::uint64_t seed) {
  if (!(step > 0.0) || !std::isfinite(step))
    throw Error("", "sample_step", "expected a positive sampling step, got " + std::to_string(step), "use e.g. 0.0065 m");
  std::vector<Candidate> cand = makeCandidates(mesh, step, 1.5 * step / kCandidateRatio);
  Rng rng(seed);
  for (std::size_t i = cand.size(); i > 1; --i) std::swap(cand[i - 1], cand[rng.below(i)]);
  // dart throwing over the shuffled candidates: each kept unless a kept sample is too close
  SampleGrid grid(mesh, step, cand.size());
  std::vector<SurfaceSample> out;
  for (const Candidate& c : cand) {
    const auto& f = mesh.triangles[c.triangle];
    const Vec3 p = c.bary[0] * mesh.vertices[f[0]] + c.bary[1] * mesh.vertices[f[1]] + c.bary[2] * mesh.vertices[f[2]];
    const Vec3 n = mesh.faceNormal(c.triangle);
    if (nearSample(grid, out, p, n, step)) continue;
    grid.insert(grid.cellOf(p), static_cast<int>(out.size()));
    SurfaceSample s;
    s.p = p;
    s.n = n;
    s.triangle = c.triangle;
    s.bary = c.bary;
    out.push_back(s);
  }
  return out;
}

}  // namespace graspgen
