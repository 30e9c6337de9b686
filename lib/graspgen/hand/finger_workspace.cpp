#include "graspgen/hand/finger_workspace.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "graspgen/core/error.hpp"
#include "graspgen/core/rng.hpp"
#include "graspgen/hand/finger_ik.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/hand/point_kdtree.hpp"

namespace graspgen {
namespace {

// mixed-radix counter over a grid: idx[k] in [0, n_k)
bool nextIndex(std::vector<int>& idx, const std::vector<int>& n) {
  for (size_t k = 0; k < idx.size(); ++k) {
    if (++idx[k] < n[k]) return true;
    idx[k] = 0;
  }
  return false;
}

int autoSamples(int dof) {
  const double n = std::round(std::pow(64000.0, 1.0 / std::max(1, dof)));
  return static_cast<int>(std::clamp(n, 6.0, 400.0));
}

// the occupied voxels of side c of the samples and their boundary (an occupied voxel with an
// empty face neighbour): centres of the boundary voxels; occupied counts the occupied voxels
std::vector<Vec3> voxelBoundary(const FingerSamples& S, const Aabb& box, double c, std::size_t& occupied) {
  const Eigen::Vector3i n = ((box.size() / c).array().floor().cast<int>() + 3).matrix();  // one empty layer around
  std::vector<std::uint8_t> occ(static_cast<size_t>(n.x()) * static_cast<size_t>(n.y()) * static_cast<size_t>(n.z()), 0);
  auto cell = [&](const Vec3& p) -> Eigen::Vector3i {
    const Eigen::Vector3i i = (((p - box.lo) / c).array().floor().cast<int>() + 1).matrix();
    return i.cwiseMax(Eigen::Vector3i::Zero()).cwiseMin(n - Eigen::Vector3i::Ones());
  };
  auto at = [&](const Eigen::Vector3i& i) -> std::uint8_t& {
    return occ[(static_cast<size_t>(i.z()) * static_cast<size_t>(n.y()) + static_cast<size_t>(i.y())) * static_cast<size_t>(n.x()) + static_cast<size_t>(i.x())];
  };
  for (const Vec3& p : S.interior) at(cell(p)) = 1;
  for (const Vec3& p : S.envelope) at(cell(p)) = 1;
  std::vector<Vec3> env;
  occupied = 0;
  for (int z = 1; z + 1 < n.z(); ++z)
    for (int y = 1; y + 1 < n.y(); ++y)
      for (int x = 1; x + 1 < n.x(); ++x) {
        const Eigen::Vector3i i(x, y, z);
        if (!at(i)) continue;
        ++occupied;
        bool boundary = false;
        for (int k = 0; k < 6 && !boundary; ++k) {
          Eigen::Vector3i j = i;
          j[k / 2] += k % 2 ? 1 : -1;
          boundary = !at(j);
        }
        if (boundary) env.push_back(box.lo + (i.cast<double>() - Eigen::Vector3d::Constant(0.5)) * c);
      }
  return env;
}

// A redundant finger (more than 3 joints for a 3-D tip) maps joint-limit faces into the inside of
// its workspace, so they are no envelope there. Instead: voxels of side c holding a sample are the
// workspace; the centres of those with an empty face neighbour are the envelope; the true boundary
// is within c*sqrt(3)/2 of one of them (radial margin). c is 1/48 of the samples' box, coarser
// (up to 1/12) while the samples are too sparse to fill the voxels: a long 4-joint thumb on its
// grid leaves most voxels of 1/48 with an empty neighbour, and its workspace got no sphere.
void voxelEnvelope(FingerSamples& S) {
  Aabb box;
  for (const Vec3& p : S.interior) box.extend(p);
  for (const Vec3& p : S.envelope) box.extend(p);
  double c = 0;
  std::vector<Vec3> env;
  for (double cells : {48.0, 32.0, 24.0, 16.0, 12.0}) {
    c = std::max(box.size().maxCoeff() / cells, 1e-6);
    std::size_t occupied = 0;
    env = voxelBoundary(S, box, c, occupied);
    if (2 * env.size() <= occupied) break;  // most voxels are inside: the samples fill them
  }
  S.envelope.swap(env);
  S.envelope_spacing = 0;
  S.radial_margin = c * std::sqrt(3.0) / 2;
}

}  // namespace

double sphereSetDepth(const std::vector<WorkspaceSphere>& spheres, const Vec3& x) {
  double d = -std::numeric_limits<double>::infinity();
  for (const auto& s : spheres) d = std::max(d, s.radius - (x - s.centre_P).norm());
  return d;
}

FingerSamples sampleFinger(const HandModel& M, int f, int samples_per_joint) {
  const Finger& F = M.fingers[static_cast<size_t>(f)];
  const int dof = static_cast<int>(F.joints.size());
  const int n = samples_per_joint > 0 ? samples_per_joint : autoSamples(dof);
  if (n < 2) throw Error({}, "workspace", "expected at least 2 samples per joint, got " + std::to_string(n), "raise samples_per_joint");
  FingerSamples out;
  out.samples_per_joint = n;
  HandData d = makeHandData(M);
  VecX q = M.q_rest;
  auto tipAt = [&](const std::vector<double>& v) {
    for (int k = 0; k < dof; ++k) q[F.joints[static_cast<size_t>(k)]] = v[static_cast<size_t>(k)];
    fingerForwardKinematics(M, d, q, f);
    return fingertipCentre(M, d, f);
  };
  auto lo = [&](int k) { return M.ws_lower[F.joints[static_cast<size_t>(k)]]; };
  auto hi = [&](int k) { return M.ws_upper[F.joints[static_cast<size_t>(k)]]; };
  // W: n values strictly inside each reduced range
  std::vector<int> idx(static_cast<size_t>(dof), 0), nn(static_cast<size_t>(dof), n);
  std::vector<double> v(static_cast<size_t>(dof));
  do {
    for (int k = 0; k < dof; ++k) v[static_cast<size_t>(k)] = lo(k) + (hi(k) - lo(k)) * (idx[static_cast<size_t>(k)] + 1) / (n + 1);
    out.interior.push_back(tipAt(v));
  } while (nextIndex(idx, nn));
  // E: joint i at its lower then upper reduced limit, the others on n + 2 values including limits
  double spacing = 0;
  for (int i = 0; i < dof; ++i)
    for (int side = 0; side < 2; ++side) {
      std::vector<int> n2(static_cast<size_t>(std::max(dof - 1, 1)), dof > 1 ? n + 2 : 1);
      std::vector<int> id2(n2.size(), 0);
      const size_t face_begin = out.envelope.size();
      do {
        for (int k = 0, o = 0; k < dof; ++k) {
          if (k == i) { v[static_cast<size_t>(k)] = side == 0 ? lo(k) : hi(k); continue; }
          v[static_cast<size_t>(k)] = lo(k) + (hi(k) - lo(k)) * id2[static_cast<size_t>(o++)] / (n + 1);
        }
        out.envelope.push_back(tipAt(v));
      } while (nextIndex(id2, n2));
      // largest Cartesian step between grid neighbours on this face
      if (dof > 1) {
        const int m = n + 2;
        const size_t count = out.envelope.size() - face_begin;
        for (size_t a = 0; a < count; ++a) {
          size_t stride = 1;
          size_t rem = a;
          for (int k = 0; k < dof - 1; ++k) {
            const size_t digit = rem % static_cast<size_t>(m);
            rem /= static_cast<size_t>(m);
            if (digit + 1 < static_cast<size_t>(m))
              spacing = std::max(spacing, (out.envelope[face_begin + a + stride] - out.envelope[face_begin + a]).norm());
            stride *= static_cast<size_t>(m);
          }
        }
      }
    }
  // covering radius of a (dof-1)-dimensional grid cell with edges <= spacing
  out.envelope_spacing = spacing * std::sqrt(static_cast<double>(std::max(dof - 1, 0))) / 2;
  if (dof > 3) voxelEnvelope(out);
  return out;
}

namespace {

// dimension: the largest rank of the fingertip Jacobian over a subset of the interior grid
int fingertipDimension(const HandModel& M, int f, std::uint64_t seed) {
  const Finger& F = M.fingers[static_cast<size_t>(f)];
  HandData d = makeHandData(M);
  Rng rng(seed ^ 0x5eedULL);
  int rank = 0;
  for (int t = 0; t < 64 && rank < 3; ++t) {
    VecX q = M.q_rest;
    for (int a : F.joints) q[a] = rng.uniform(M.ws_lower[a], M.ws_upper[a]);
    fingerForwardKinematics(M, d, q, f);
    const Eigen::Matrix3Xd J = fingertipJacobian(M, d, f);
    if (J.cols() == 0) break;
    Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(J);
    const auto sv = svd.singularValues();
    int r = 0;
    for (Eigen::Index k = 0; k < sv.size(); ++k) r += sv[k] > 1e-6 * std::max(sv[0], 1e-300);
    rank = std::max(rank, r);
  }
  return rank;
}

// Algorithm 1: greedy largest empty spheres among the interior points, away from the envelope
void greedySpheres(const FingerSamples& S, const WorkspaceOptions& opt, FingerWorkspace& ws) {
  const PointKdTree tree(S.envelope);
  const double h2 = S.envelope_spacing * S.envelope_spacing;
  std::vector<double> dmin(S.interior.size());
  for (size_t i = 0; i < S.interior.size() && tree.size() > 0; ++i)  // no envelope: no sphere is safe
    dmin[i] = std::max(0.0, std::sqrt(std::max(0.0, tree.nearestSquaredDistance(S.interior[i]) - h2)) - S.radial_margin);
  std::vector<int> alive(S.interior.size());
  for (size_t i = 0; i < alive.size(); ++i) alive[i] = static_cast<int>(i);
  while (static_cast<int>(ws.spheres.size()) < opt.k_max && !alive.empty()) {
    int best = alive.front();
    for (int i : alive)
      if (dmin[static_cast<size_t>(i)] > dmin[static_cast<size_t>(best)]) best = i;
    const double r = dmin[static_cast<size_t>(best)];
    if (!(r >= opt.r_min) || !(r > 0)) break;
    const Vec3 c = S.interior[static_cast<size_t>(best)];
    ws.spheres.push_back({c, r});
    std::vector<int> keep;
    keep.reserve(alive.size());
    for (int i : alive) {
      const double dc = (S.interior[static_cast<size_t>(i)] - c).norm();
      if (dc <= r) continue;  // inside the new sphere: removed from W
      dmin[static_cast<size_t>(i)] = std::min(dmin[static_cast<size_t>(i)], dc - r);
      keep.push_back(i);
    }
    alive.swap(keep);
  }
  ws.coverage = S.interior.empty() ? 0.0 : 1.0 - static_cast<double>(alive.size()) / static_cast<double>(S.interior.size());
}

// soundness: uniform points in the union of spheres, reached by finger IK from rest?
void measureSoundness(const HandModel& M, int f, const WorkspaceOptions& opt, FingerWorkspace& ws) {
  Rng rng(opt.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(f));
  std::vector<double> cum;
  double total = 0;
  for (const auto& s : ws.spheres) cum.push_back(total += s.radius * s.radius * s.radius);
  HandData d = makeHandData(M);
  std::vector<double> errors;
  int reached = 0;
  while (static_cast<int>(errors.size()) < opt.soundness_samples) {
    const double u = rng.uniform01() * total;
    const size_t k = static_cast<size_t>(std::upper_bound(cum.begin(), cum.end(), u) - cum.begin());
    const WorkspaceSphere& s = ws.spheres[std::min(k, ws.spheres.size() - 1)];
    const Vec3 p = s.centre_P + s.radius * std::cbrt(rng.uniform01()) * rng.unitVector();
    int inside = 0;
    for (const auto& o : ws.spheres) inside += (p - o.centre_P).squaredNorm() <= o.radius * o.radius;
    if (inside > 1 && rng.uniform01() * inside >= 1.0) continue;  // uniform over the union
    VecX q = M.q_rest;
    const FingerIKResult res = solveFingerIK(M, d, f, p, q, {});
    reached += res.reached;
    errors.push_back(res.error);
  }
  ws.soundness_samples = static_cast<int>(errors.size());
  ws.soundness = static_cast<double>(reached) / static_cast<double>(errors.size());
  std::nth_element(errors.begin(), errors.begin() + static_cast<long>(errors.size() / 2), errors.end());
  ws.soundness_median_error = errors[errors.size() / 2];
}

}  // namespace

FingerWorkspace buildFingerWorkspace(const HandModel& M, int f, const WorkspaceOptions& opt) {
  if (opt.k_max < 1 || !(opt.r_min >= 0)) throw Error({}, "workspace options", "expected k_max >= 1 and r_min >= 0", "fix the options");
  FingerWorkspace ws;
  const FingerSamples S = sampleFinger(M, f, opt.samples_per_joint);
  ws.samples_per_joint = S.samples_per_joint;
  ws.interior_points = static_cast<int>(S.interior.size());
  ws.envelope_points = static_cast<int>(S.envelope.size());
  ws.envelope_spacing = S.envelope_spacing + S.radial_margin;
  ws.dimension = fingertipDimension(M, f, opt.seed);
  greedySpheres(S, opt, ws);
  if (!ws.spheres.empty() && opt.soundness_samples > 0) measureSoundness(M, f, opt, ws);
  return ws;
}

Vec3 compassMaximise(const std::function<double(const Vec3&)>& phi, Vec3 best, double& best_phi) {
  for (double step = 0.01; step > 1e-6; step *= 0.5) {
    for (bool improved = true; improved;) {
      improved = false;
      for (int k = 0; k < 6; ++k) {
        Vec3 x = best;
        x[k / 2] += (k % 2 ? -step : step);
        const double p = phi(x);
        if (p > best_phi + 1e-15) { best = x; best_phi = p; improved = true; }
      }
    }
  }
  return best;
}

namespace {
// argmax_x min_f depth_f(x): best sphere centre, then a deterministic compass search
void graspCentre(HandWorkspace& H) {
  auto phi = [&](const Vec3& x) {
    double m = std::numeric_limits<double>::infinity();
    for (const auto& f : H.fingers)
      if (!f.spheres.empty()) m = std::min(m, sphereSetDepth(f.spheres, x));
    return m;
  };
  Vec3 best = Vec3::Zero();
  double best_phi = -std::numeric_limits<double>::infinity();
  bool any = false;
  for (const auto& f : H.fingers)
    for (const auto& s : f.spheres) {
      any = true;
      const double p = phi(s.centre_P);
      if (p > best_phi) { best_phi = p; best = s.centre_P; }
    }
  if (!any) { H.grasp_centre_P = Vec3::Zero(); H.grasp_centre_depth = 0; return; }
  best = compassMaximise(phi, best, best_phi);
  H.grasp_centre_P = best;
  H.grasp_centre_depth = best_phi;
}
}  // namespace

// the cache (workspace_cache.cpp)
bool loadWorkspaceCache(const std::string& path, const std::string& key, HandWorkspace& out);
void saveWorkspaceCache(const std::string& path, const std::string& key, const HandWorkspace& ws);
std::string workspaceCacheKey(const HandModel& model, const WorkspaceOptions& options);

std::shared_ptr<const HandWorkspace> buildHandWorkspace(const HandModel& M, const WorkspaceOptions& opt) {
  auto H = std::make_shared<HandWorkspace>();
  const std::string key = workspaceCacheKey(M, opt);
  if (!opt.cache_dir.empty()) {
    H->cache_file = opt.cache_dir + "/" + M.digest + "-" + key.substr(0, 16) + ".txt";
    if (loadWorkspaceCache(H->cache_file, key, *H) && H->fingers.size() == M.fingers.size()) {
      H->from_cache = true;
      return H;
    }
    H->fingers.clear();
  }
  for (int f = 0; f < static_cast<int>(M.fingers.size()); ++f) H->fingers.push_back(buildFingerWorkspace(M, f, opt));
  graspCentre(*H);
  // the cache is an optimisation: a folder we cannot write is a warning, not a failed job
  if (!opt.cache_dir.empty()) {
    try {
      saveWorkspaceCache(H->cache_file, key, *H);
    } catch (const Error& e) {
      H->cache_warning = std::string("workspace cache not written: ") + e.what();
    }
  }
  return H;
}

}  // namespace graspgen
