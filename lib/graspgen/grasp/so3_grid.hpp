#pragma once
// The incremental SO(3) grid of Yershova, Jain, LaValle, Mitchell 2010 (Hopf fibration: HEALPix
// on S^2 times a regular grid on S^1), used for the grasp-frame orientations (paper section 3.1).
// The sequence is ordered so that every prefix is well spread: the 72 base cells first, then
// block after block of 72 rotations, one more child cell of each base cell per block.
#include <cstdint>
#include <vector>

#include "graspgen/core/types.hpp"

namespace graspgen {

// Hopf coordinates of a rotation: theta in [0, pi], phi in [0, 2 pi) on S^2, psi on S^1
struct HopfAngles {
  double theta = 0;
  double phi = 0;
  double psi = 0;
};

// q(theta, phi, psi) = (cos(theta/2) cos(psi/2), cos(theta/2) sin(psi/2),
//                       sin(theta/2) cos(phi + psi/2), sin(theta/2) sin(phi + psi/2))  (w, x, y, z)
Quat hopfToQuat(const HopfAngles& h);

// the rotation sequence; stateless, so one object may be shared by threads
class IncrementalSO3Grid {
 public:
  // base cells: 12 HEALPix pixels (Nside 1) x 6 psi values
  static constexpr std::uint64_t kBaseCells = 72;

  // number of rotations in the grid of resolution L: 72 * 8^L (Nside = 2^L, 6 * 2^L psi values)
  static std::uint64_t cellsAtResolution(int L);
  // size of the prefix holding the grids of resolutions 0..L: 72 (1 + 8 + ... + 8^L)
  static std::uint64_t prefixThroughResolution(int L);
  // resolution level (0 = base grid) of the i-th element
  static int resolutionOf(std::uint64_t i);

  // Hopf coordinates of the i-th element
  HopfAngles hopfAt(std::uint64_t i) const;
  // i-th rotation of the sequence (unit quaternion; q and -q are the same rotation)
  Quat at(std::uint64_t i) const;
  // the first n rotations
  std::vector<Quat> prefix(std::uint64_t n) const;
};

// rotation angle between two unit quaternions: 2 acos(|<a, b>|), in [0, pi]
double rotationAngle(const Quat& a, const Quat& b);

}  // namespace graspgen
