#pragma once
// Explicitly seeded random generator (OMPL style). The mapping from bits to numbers is our own,
// so results are identical across standard libraries (std distributions are not).
#include <cstdint>
#include <random>

#include "graspgen/core/types.hpp"

namespace graspgen {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : gen_(seed), seed_(seed) {}
  std::uint64_t seed() const { return seed_; }
  std::uint64_t bits() { return gen_(); }
  // uniform in [0, 1) with 53 random bits
  double uniform01() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // uniform integer in [0, n), n > 0 (Lemire's unbiased method would be overkill here: 64-bit modulo bias is < 2^-40 for our n)
  std::uint64_t below(std::uint64_t n) { return gen_() % n; }
  // standard normal (Box-Muller on our own uniforms)
  double normal();
  // uniform direction on the unit sphere
  Vec3 unitVector();
  // uniform rotation (Shoemake)
  Quat rotation();
  // a child generator for stream i, independent of the order streams are used in
  Rng split(std::uint64_t i) const;

 private:
  std::mt19937_64 gen_;
  std::uint64_t seed_;
};

}  // namespace graspgen
