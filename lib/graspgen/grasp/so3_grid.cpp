#include "graspgen/grasp/so3_grid.hpp"

#include <algorithm>
#include <cmath>

#include "graspgen/core/error.hpp"
#include "graspgen/grasp/healpix.hpp"

namespace graspgen {
namespace {

// Base cell order of the reference sequence (Yershova et al.'s published grid): HEALPix base
// pixels in this order, each with its 6 psi cells in the order kBasePsi; psi cell k is centred
// at (2k + 1) * 30 deg. This order reproduces the reference q0 (pixel 6, psi 30 deg).
constexpr int kBasePixel[12] = {6, 4, 1, 11, 9, 3, 5, 7, 10, 0, 2, 8};
constexpr int kBasePsi[6] = {0, 3, 1, 4, 2, 5};

// A refined cell has 8 children: 4 HEALPix sub-pixels (nested index 4p + offset) x 2 psi halves
// (sign -1: lower half, +1: upper half). The order of the 8 children depends on which base pixel
// the cell descends from (four classes of base pixels, as in the reference sequence).
struct Child {
  int offset;
  int psi_sign;
};
constexpr Child kChildren[4][8] = {
    // base pixels 6, 7
    {{3, -1}, {0, +1}, {3, +1}, {0, -1}, {2, -1}, {1, +1}, {2, +1}, {1, -1}},
    // base pixels 1, 3, 9, 11
    {{3, -1}, {0, +1}, {3, +1}, {0, -1}, {1, -1}, {2, +1}, {1, +1}, {2, -1}},
    // base pixels 0, 2, 8, 10
    {{0, -1}, {3, +1}, {0, +1}, {3, -1}, {1, -1}, {2, +1}, {1, +1}, {2, -1}},
    // base pixels 4, 5
    {{0, -1}, {3, +1}, {0, +1}, {3, -1}, {2, -1}, {1, +1}, {2, +1}, {1, -1}},
};
constexpr int kPixelClass[12] = {2, 1, 2, 1, 3, 3, 0, 0, 2, 1, 2, 1};

constexpr double kDeg = M_PI / 180.0;
// deepest resolution whose cells still have 64-bit indices (72 * 8^19 < 2^64)
constexpr int kMaxResolution = 19;

}  // namespace

Quat hopfToQuat(const HopfAngles& h) {
  const double ct = std::cos(0.5 * h.theta), st = std::sin(0.5 * h.theta);
  return Quat(ct * std::cos(0.5 * h.psi), ct * std::sin(0.5 * h.psi),
              st * std::cos(h.phi + 0.5 * h.psi), st * std::sin(h.phi + 0.5 * h.psi));
}

std::uint64_t IncrementalSO3Grid::cellsAtResolution(int L) {
  ensure(L >= 0 && L <= kMaxResolution, "SO(3) grid resolution out of range");
  return kBaseCells << (3 * L);
}

std::uint64_t IncrementalSO3Grid::prefixThroughResolution(int L) {
  std::uint64_t n = 0;
  for (int l = 0; l <= L; ++l) n += cellsAtResolution(l);
  return n;
}

int IncrementalSO3Grid::resolutionOf(std::uint64_t i) {
  if (i < kBaseCells) return 0;
  // i = 72 + 72 c + b; c enumerates the children of one base cell, 8^L of them at level L
  std::uint64_t c = (i - kBaseCells) / kBaseCells;
  int level = 1;
  while (c >= 8) {
    c = c / 8 - 1;
    ++level;
  }
  return level;
}

HopfAngles IncrementalSO3Grid::hopfAt(std::uint64_t i) const {
  const std::uint64_t b = i < kBaseCells ? i : (i - kBaseCells) % kBaseCells;
  const int base_pixel = kBasePixel[b / 6];
  double psi_deg = (2 * kBasePsi[b % 6] + 1) * 30.0;
  std::uint64_t pixel = static_cast<std::uint64_t>(base_pixel);
  int level = 0;
  if (i >= kBaseCells) {
    // c in mixed radix: its last base-8 digit picks the level-1 child, the next digit (minus
    // one) the level-2 child, and so on; every level halves the psi cell (60 deg at level 0)
    std::uint64_t c = (i - kBaseCells) / kBaseCells;
    const Child* order = kChildren[kPixelClass[base_pixel]];
    double half_width = 15.0;  // children sit at +- a quarter of the parent's psi width
    while (true) {
      const Child ch = order[c % 8];
      ++level;
      pixel = 4 * pixel + static_cast<std::uint64_t>(ch.offset);
      psi_deg += ch.psi_sign * half_width;
      half_width *= 0.5;
      if (c < 8) break;
      c = c / 8 - 1;
    }
  }
  const SphereAngles s = pix2angNest(1ULL << level, pixel);
  return HopfAngles{s.theta, s.phi, psi_deg * kDeg};
}

Quat IncrementalSO3Grid::at(std::uint64_t i) const { return hopfToQuat(hopfAt(i)); }

std::vector<Quat> IncrementalSO3Grid::prefix(std::uint64_t n) const {
  std::vector<Quat> q;
  q.reserve(n);
  for (std::uint64_t i = 0; i < n; ++i) q.push_back(at(i));
  return q;
}

double rotationAngle(const Quat& a, const Quat& b) {
  const double d = std::min(1.0, std::abs(a.coeffs().dot(b.coeffs())));
  return 2.0 * std::acos(d);
}

}  // namespace graspgen
