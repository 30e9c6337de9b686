#pragma once
// HEALPix (Gorski et al. 2005) nested-scheme pixel centres: the S^2 part of the Hopf-fibration
// grid on SO(3). Our own implementation of the published pixelisation formulas.
#include <cstdint>

namespace graspgen {

// colatitude theta in [0, pi] and longitude phi in [0, 2 pi) of a pixel centre
struct SphereAngles {
  double theta = 0;
  double phi = 0;
};

// number of pixels for a given Nside: 12 Nside^2
inline std::uint64_t healpixPixels(std::uint64_t nside) { return 12 * nside * nside; }

// centre of pixel ipix (nested numbering) for Nside a power of two in [1, 2^29], ipix <
// 12 Nside^2; same values as HEALPix's pix2ang_nest; throws Error on bad arguments
SphereAngles pix2angNest(std::uint64_t nside, std::uint64_t ipix);

}  // namespace graspgen
