#include "graspgen/grasp/ranking.hpp"

#include <algorithm>

#include "graspgen/grasp/grasp_diversity.hpp"

namespace graspgen {
namespace {

std::vector<double> sortedScores(const Grasp& g) {
  std::vector<double> s;
  for (const FingerContact& f : g.fingers)
    if (f.in_contact) s.push_back(f.curvature_score);
  std::sort(s.begin(), s.end());
  return s;
}

}  // namespace

int compareCurvature(const Grasp& a, const Grasp& b) {
  const std::vector<double> sa = sortedScores(a), sb = sortedScores(b);
  if (sa.empty() || sb.empty()) return sa.size() > sb.size() ? 1 : (sa.size() < sb.size() ? -1 : 0);
  double ca, cb;
  if (sa.size() <= sb.size()) {
    ca = sa.front();
    cb = sb[sb.size() - sa.size()];  // the (n2 - n1 + 1)-th smallest, 0-based n2 - n1
  } else {
    cb = sb.front();
    ca = sa[sa.size() - sb.size()];
  }
  return ca > cb ? 1 : (ca < cb ? -1 : 0);
}

bool rankedBefore(const Grasp& a, const Grasp& b) {
  if (const int c = compareCurvature(a, b)) return c > 0;
  if (a.epsilon != b.epsilon) return a.epsilon > b.epsilon;
  if (a.contact_count != b.contact_count) return a.contact_count > b.contact_count;
  return a.frame_index < b.frame_index;
}

void rankGrasps(std::vector<Grasp>& grasps) {
  // bottom-up merge sort; stable, and only ever asks rankedBefore(right, left)
  std::vector<Grasp> buf(grasps.size());
  for (size_t width = 1; width < grasps.size(); width *= 2) {
    for (size_t lo = 0; lo < grasps.size(); lo += 2 * width) {
      const size_t mid = std::min(lo + width, grasps.size()), hi = std::min(lo + 2 * width, grasps.size());
      size_t i = lo, j = mid, k = lo;
      while (i < mid && j < hi) buf[k++] = rankedBefore(grasps[j], grasps[i]) ? std::move(grasps[j++]) : std::move(grasps[i++]);
      while (i < mid) buf[k++] = std::move(grasps[i++]);
      while (j < hi) buf[k++] = std::move(grasps[j++]);
    }
    grasps.swap(buf);
  }
  for (size_t i = 0; i < grasps.size(); ++i) grasps[i].rank = static_cast<int>(i + 1);
}

void removeDuplicateGrasps(std::vector<Grasp>& grasps, double tol, double angle) {
  const std::vector<size_t> keep = palmPoseCover(grasps, tol, angle);
  std::vector<Grasp> kept;
  kept.reserve(keep.size());
  for (size_t i : keep) kept.push_back(std::move(grasps[i]));
  grasps.swap(kept);
  for (size_t i = 0; i < grasps.size(); ++i) grasps[i].rank = static_cast<int>(i + 1);
}

}  // namespace graspgen
