#include "graspgen/grasp/healpix.hpp"

#include <cmath>
#include <string>

#include "graspgen/core/error.hpp"

namespace graspgen {
namespace {

// ring index of each base pixel's southmost corner (in units of Nside) and its longitude index
constexpr int kFaceRing[12] = {2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4};
constexpr int kFacePhi[12] = {1, 3, 5, 7, 0, 2, 4, 6, 1, 3, 5, 7};

// the even bits of v packed together (bit 2k -> bit k)
std::uint64_t compactEvenBits(std::uint64_t v) {
  v &= 0x5555555555555555ULL;
  v = (v | (v >> 1)) & 0x3333333333333333ULL;
  v = (v | (v >> 2)) & 0x0F0F0F0F0F0F0F0FULL;
  v = (v | (v >> 4)) & 0x00FF00FF00FF00FFULL;
  v = (v | (v >> 8)) & 0x0000FFFF0000FFFFULL;
  v = (v | (v >> 16)) & 0x00000000FFFFFFFFULL;
  return v;
}

}  // namespace

SphereAngles pix2angNest(std::uint64_t nside, std::uint64_t ipix) {
  if (nside < 1 || nside > (1ULL << 29) || (nside & (nside - 1)) != 0)
    throw Error("", "pix2angNest", "expected Nside a power of two in [1, 2^29], got " +
                std::to_string(nside), "");
  const std::uint64_t npface = nside * nside;
  if (ipix >= 12 * npface)
    throw Error("", "pix2angNest", "expected pixel < 12 Nside^2 = " + std::to_string(12 * npface) +
                ", got " + std::to_string(ipix), "");
  const int face = static_cast<int>(ipix / npface);
  const std::uint64_t ip = ipix % npface;
  // nested index = Morton code of (x, y) inside the base pixel: x on even bits, y on odd bits
  const std::int64_t ix = static_cast<std::int64_t>(compactEvenBits(ip));
  const std::int64_t iy = static_cast<std::int64_t>(compactEvenBits(ip >> 1));
  const std::int64_t ns = static_cast<std::int64_t>(nside);
  // ring number counted from the north pole, 1 .. 4 Nside - 1
  const std::int64_t jr = kFaceRing[face] * ns - ix - iy - 1;
  std::int64_t nr;   // pixels per quarter ring
  int kshift;        // 1 when the ring's pixels are offset by half a pixel
  SphereAngles a;
  if (jr < ns) {  // north polar cap: 1 - z = nr^2 / (3 Nside^2) = 2 sin^2(theta / 2)
    nr = jr;
    kshift = 0;
    a.theta = 2.0 * std::asin(static_cast<double>(nr) / (std::sqrt(6.0) * static_cast<double>(ns)));
  } else if (jr > 3 * ns) {  // south polar cap, mirror image
    nr = 4 * ns - jr;
    kshift = 0;
    a.theta = M_PI - 2.0 * std::asin(static_cast<double>(nr) / (std::sqrt(6.0) * static_cast<double>(ns)));
  } else {  // equatorial belt: z linear in the ring number
    nr = ns;
    kshift = static_cast<int>((jr - ns) & 1);
    const double z = static_cast<double>(2 * ns - jr) * 2.0 / (3.0 * static_cast<double>(ns));
    a.theta = std::acos(z);
  }
  // longitude index inside the ring, 1 .. 4 nr
  std::int64_t jp = (kFacePhi[face] * nr + ix - iy + 1 + kshift) / 2;
  if (jp > 4 * nr) jp -= 4 * nr;
  if (jp < 1) jp += 4 * nr;
  a.phi = (static_cast<double>(jp) - 0.5 * (kshift + 1)) * (0.5 * M_PI / static_cast<double>(nr));
  return a;
}

}  // namespace graspgen
