// Tests of the HEALPix pixel centres and of the incremental SO(3) grid (Yershova et al. 2010).
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "graspgen/core/error.hpp"
#include "graspgen/core/rng.hpp"
#include "graspgen/grasp/healpix.hpp"
#include "graspgen/grasp/so3_grid.hpp"

using namespace graspgen;

namespace {

constexpr double kDeg = M_PI / 180.0;

// pix2ang_nest64 values printed once by a tiny C program linked against Debian's libchealpix
// 3.30 (chealpix.h), so the oracle is checked even where the library is not installed:
// {nside, ipix, theta, phi}
struct OracleRow {
  std::uint64_t nside, ipix;
  double theta, phi;
};
const OracleRow kChealpixTable[] = {
    {1ULL, 0ULL, 0.84106867056793033, 0.78539816339744828},
    {1ULL, 1ULL, 0.84106867056793033, 2.3561944901923448},
    {1ULL, 2ULL, 0.84106867056793033, 3.9269908169872414},
    {1ULL, 3ULL, 0.84106867056793033, 5.497787143782138},
    {1ULL, 4ULL, 1.5707963267948966, 0},
    {1ULL, 9ULL, 2.3005239830218631, 2.3561944901923448},
    {1ULL, 6ULL, 1.5707963267948966, 3.1415926535897931},
    {1ULL, 10ULL, 2.3005239830218631, 3.9269908169872414},
    {1ULL, 11ULL, 2.3005239830218631, 5.497787143782138},
    {2ULL, 0ULL, 1.2309594173407747, 0.78539816339744828},
    {2ULL, 1ULL, 0.84106867056793033, 1.1780972450961724},
    {2ULL, 2ULL, 0.84106867056793033, 0.39269908169872414},
    {2ULL, 3ULL, 0.41113786232234778, 0.78539816339744828},
    {2ULL, 4ULL, 1.2309594173407747, 2.3561944901923448},
    {2ULL, 18ULL, 1.5707963267948966, 5.8904862254808616},
    {2ULL, 19ULL, 1.2309594173407747, 0},
    {2ULL, 27ULL, 1.2309594173407747, 3.1415926535897931},
    {2ULL, 30ULL, 1.5707963267948966, 4.3196898986859651},
    {2ULL, 43ULL, 1.9106332362490186, 3.9269908169872414},
    {2ULL, 46ULL, 2.3005239830218631, 5.1050880620834143},
    {2ULL, 47ULL, 1.9106332362490186, 5.497787143782138},
    {4ULL, 0ULL, 1.4033482475752073, 0.78539816339744828},
    {4ULL, 1ULL, 1.2309594173407747, 0.98174770424681035},
    {4ULL, 2ULL, 1.2309594173407747, 0.58904862254808621},
    {4ULL, 3ULL, 1.0471975511965979, 0.78539816339744828},
    {4ULL, 15ULL, 0.20448019896853498, 0.78539816339744828},
    {4ULL, 16ULL, 1.4033482475752073, 2.3561944901923448},
    {4ULL, 72ULL, 1.7382444060145859, 5.8904862254808616},
    {4ULL, 79ULL, 1.0471975511965979, 0},
    {4ULL, 99ULL, 1.7382444060145859, 3.1415926535897931},
    {4ULL, 126ULL, 1.2309594173407747, 4.5160394395353274},
    {4ULL, 151ULL, 2.0943951023931957, 2.748893571891069},
    {4ULL, 190ULL, 1.9106332362490186, 5.3014376029327757},
    {4ULL, 191ULL, 1.7382444060145859, 5.497787143782138},
    {4ULL, 82ULL, 1.9106332362490186, 1.3744467859455345},
    {8ULL, 0ULL, 1.4873662401842815, 0.78539816339744828},
    {8ULL, 1ULL, 1.4033482475752073, 0.88357293382212931},
    {8ULL, 2ULL, 1.4033482475752073, 0.68722339297276724},
    {8ULL, 3ULL, 1.318116071652818, 0.78539816339744828},
    {8ULL, 63ULL, 0.10210642238260403, 0.78539816339744828},
    {8ULL, 64ULL, 1.4873662401842815, 2.3561944901923448},
    {8ULL, 288ULL, 1.8234765819369754, 5.8904862254808616},
    {8ULL, 319ULL, 0.9479697413828938, 0},
    {8ULL, 387ULL, 2.0005717580994244, 3.1415926535897931},
    {8ULL, 510ULL, 1.0471975511965979, 4.614214209960009},
    {8ULL, 583ULL, 2.6255762662344728, 2.6703537555513241},
    {8ULL, 766ULL, 1.7382444060145859, 5.3996123733574573},
    {8ULL, 767ULL, 1.6542264134055116, 5.497787143782138},
    {8ULL, 328ULL, 2.0005717580994244, 1.3744467859455345},
    {64ULL, 0ULL, 1.5603794717389192, 0.78539816339744828},
    {64ULL, 1ULL, 1.5499614861262483, 0.79767000970053337},
    {64ULL, 2ULL, 1.5499614861262483, 0.77312631709436319},
    {64ULL, 3ULL, 1.5395412382954015, 0.78539816339744828},
    {64ULL, 4095ULL, 0.012757845597670932, 0.78539816339744828},
    {64ULL, 4096ULL, 1.5603794717389192, 2.3561944901923448},
    {64ULL, 18432ULL, 1.899605965260045, 5.8904862254808616},
    {64ULL, 20479ULL, 0.85495826656978535, 0},
    {64ULL, 24579ULL, 2.2593443323271063, 3.1415926535897931},
    {64ULL, 32766ULL, 0.86868205118973074, 4.7001171340816041},
    {64ULL, 36871ULL, 3.0777930383647827, 2.6703537555513241},
    {64ULL, 49150ULL, 1.591631167463545, 5.4855152974790524},
    {64ULL, 49151ULL, 1.5812131818508741, 5.497787143782138},
    {64ULL, 21064ULL, 1.9664556591995503, 1.4480778637640452},
    {1024ULL, 0ULL, 1.5701452850822386, 0.78539816339744828},
    {1024ULL, 1ULL, 1.5694942430936332, 0.78616515379139107},
    {1024ULL, 2ULL, 1.5694942430936332, 0.78463117300350549},
    {1024ULL, 3ULL, 1.568843200553131, 0.78539816339744828},
    {1024ULL, 1048575ULL, 0.00079735996343505893, 0.78539816339744828},
    {1024ULL, 1048576ULL, 1.5701452850822386, 2.3561944901923448},
    {1024ULL, 4718592ULL, 1.9099427865012912, 5.8904862254808616},
    {1024ULL, 5242879ULL, 0.84194179380191703, 0},
    {1024ULL, 6291459ULL, 2.2979066514736188, 3.1415926535897931},
    {1024ULL, 8388606ULL, 0.84281423690151358, 4.7116219899907472},
    {1024ULL, 9437191ULL, 3.1376058512378742, 2.6703537555513241},
    {1024ULL, 12582910ULL, 1.5720984104961602, 5.4970201533881955},
    {1024ULL, 12582911ULL, 1.5714473685075545, 5.497787143782138},
    {1024ULL, 5392675ULL, 1.9615218683994116, 1.4572817484913592},
    {1048576ULL, 0ULL, 1.5707956910120191, 0.78539816339744828},
    {1048576ULL, 1ULL, 1.5707950552291414, 0.78539891241150483},
    {1048576ULL, 2ULL, 1.5707950552291414, 0.78539741438339172},
    {1048576ULL, 3ULL, 1.5707944194462637, 0.78539816339744828},
    {1048576ULL, 1099511627775ULL, 7.786718186643092e-07, 0.78539816339744828},
    {1048576ULL, 1099511627776ULL, 1.5707956910120191, 2.3561944901923448},
    {1048576ULL, 4947802324992ULL, 1.9106325618995228, 5.8904862254808616},
    {1048576ULL, 5497558138879ULL, 0.84106952355984477, 0},
    {1048576ULL, 6597069766659ULL, 2.3005214240480716, 3.1415926535897931},
    {1048576ULL, 8796093022206ULL, 0.84107037655110872, 4.7123882313706327},
    {1048576ULL, 9895604649991ULL, 3.1415887602306998, 2.6703537555513241},
    {1048576ULL, 13194139533310ULL, 1.5707975983606519, 5.497786394768081},
    {1048576ULL, 13194139533311ULL, 1.5707969625777742, 5.497787143782138},
    {1048576ULL, 5654631228562ULL, 1.9616222609034415, 1.4585962681606655},
};

// libchealpix loaded at run time (no build-system change needed); null when not installed
using Pix2AngNest64 = void (*)(std::int64_t, std::int64_t, double*, double*);
Pix2AngNest64 loadChealpix() {
  for (const char* name : {"libchealpix.so.0", "libchealpix.so"}) {
    if (void* h = dlopen(name, RTLD_NOW | RTLD_LOCAL))
      if (void* f = dlsym(h, "pix2ang_nest64")) return reinterpret_cast<Pix2AngNest64>(f);
  }
  return nullptr;
}

// angle to the nearest rotation of a set, by brute force
double nearestAngle(const std::vector<Quat>& grid, const Quat& q) {
  double best = 0;
  for (const Quat& g : grid) best = std::max(best, std::abs(g.coeffs().dot(q.coeffs())));
  return 2.0 * std::acos(std::min(1.0, best));
}

// dispersion estimate: the worst of many uniform random probes, then (climb) the worst probes
// pushed uphill by random local moves (random probes alone underestimate the deepest holes)
double dispersion(const std::vector<Quat>& grid, int probes, std::uint64_t seed, bool climb = true) {
  Rng rng(seed);
  std::vector<std::pair<double, Quat>> samples;
  samples.reserve(probes);
  for (int i = 0; i < probes; ++i) {
    const Quat q = rng.rotation();
    samples.emplace_back(nearestAngle(grid, q), q);
  }
  std::partial_sort(samples.begin(), samples.begin() + 10, samples.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first; });
  double worst = samples[0].first;
  for (int k = 0; climb && k < 10; ++k) {
    Quat q = samples[k].second;
    double d = samples[k].first, step = 0.05;
    for (int it = 0; it < 200; ++it) {
      const Vec3 v = rng.unitVector();
      const Quat c = (Quat(Eigen::AngleAxisd(step, v)) * q).normalized();
      const double dc = nearestAngle(grid, c);
      if (dc > d) {
        d = dc;
        q = c;
      } else {
        step *= 0.97;
      }
    }
    worst = std::max(worst, d);
  }
  return worst;
}

bool sameRotation(const Quat& a, const Quat& b, double tol) {
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm()) < tol;
}

}  // namespace

TEST(Healpix, MatchesChealpixTable) {
  for (const OracleRow& r : kChealpixTable) {
    const SphereAngles a = pix2angNest(r.nside, r.ipix);
    EXPECT_NEAR(a.theta, r.theta, 1e-13) << "nside " << r.nside << " pixel " << r.ipix;
    EXPECT_NEAR(a.phi, r.phi, 1e-13) << "nside " << r.nside << " pixel " << r.ipix;
  }
}

TEST(Healpix, MatchesLibChealpixOnManyPixels) {
  const Pix2AngNest64 oracle = loadChealpix();
  if (!oracle) GTEST_SKIP() << "libchealpix not installed; the stored table test still ran";
  // every pixel of the small resolutions, random pixels of the large ones
  Rng rng(3);
  for (int L = 0; L <= 20; ++L) {
    const std::uint64_t nside = 1ULL << L, np = healpixPixels(nside);
    const std::uint64_t count = std::min<std::uint64_t>(np, 3072);
    for (std::uint64_t k = 0; k < count; ++k) {
      const std::uint64_t p = np <= 3072 ? k : rng.below(np);
      double t, f;
      oracle(static_cast<std::int64_t>(nside), static_cast<std::int64_t>(p), &t, &f);
      const SphereAngles a = pix2angNest(nside, p);
      ASSERT_NEAR(a.theta, t, 1e-12) << "nside " << nside << " pixel " << p;
      ASSERT_NEAR(a.phi, f, 1e-12) << "nside " << nside << " pixel " << p;
    }
  }
}

TEST(Healpix, PixelsAreEqualAreaCentresOfTheBasePixels) {
  // Nside 1: 4 pixels at z = 2/3, 4 at z = 0, 4 at z = -2/3 (Gorski et al. 2005, Fig. 3)
  for (int p = 0; p < 12; ++p) {
    const SphereAngles a = pix2angNest(1, p);
    const double z = p < 4 ? 2.0 / 3.0 : (p < 8 ? 0.0 : -2.0 / 3.0);
    EXPECT_NEAR(std::cos(a.theta), z, 1e-15) << p;
  }
  // each Nside-2 child lies closer to its parent's centre than to any other base pixel centre
  for (std::uint64_t p = 0; p < 48; ++p) {
    const SphereAngles c = pix2angNest(2, p);
    const Vec3 v(std::sin(c.theta) * std::cos(c.phi), std::sin(c.theta) * std::sin(c.phi), std::cos(c.theta));
    int best = -1;
    double bd = -2;
    for (int b = 0; b < 12; ++b) {
      const SphereAngles a = pix2angNest(1, b);
      const Vec3 u(std::sin(a.theta) * std::cos(a.phi), std::sin(a.theta) * std::sin(a.phi), std::cos(a.theta));
      if (u.dot(v) > bd) {
        bd = u.dot(v);
        best = b;
      }
    }
    EXPECT_EQ(best, static_cast<int>(p / 4)) << p;
  }
}

TEST(Healpix, RejectsBadArguments) {
  EXPECT_THROW(pix2angNest(3, 0), Error);
  EXPECT_THROW(pix2angNest(0, 0), Error);
  EXPECT_THROW(pix2angNest(2, 48), Error);
}

TEST(SO3Grid, FirstElementsMatchTheReferenceSequence) {
  // FACTS / the published sequence: q0 is pixel 6 (theta = pi/2, phi = pi), psi = 30 deg;
  // q72 is its first child: Nside-2 pixel 27 (cos theta = 1/3, phi = pi), psi = 15 deg
  IncrementalSO3Grid grid;
  EXPECT_TRUE(sameRotation(grid.at(0), Quat(0.683013, 0.183013, -0.683013, -0.183013), 2e-6));
  EXPECT_TRUE(sameRotation(grid.at(72), Quat(0.809511, 0.106574, -0.572411, -0.075359), 2e-6));
  const HopfAngles h0 = grid.hopfAt(0);
  EXPECT_NEAR(h0.theta, M_PI / 2, 1e-15);
  EXPECT_NEAR(h0.phi, M_PI, 1e-15);
  EXPECT_NEAR(h0.psi, 30 * kDeg, 1e-15);
  const HopfAngles h72 = grid.hopfAt(72);
  EXPECT_NEAR(std::cos(h72.theta), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(h72.psi, 15 * kDeg, 1e-15);
  // q = (w, x, y, z) from the Hopf formula, by hand for (pi/2, pi, pi/6)
  const Quat q = hopfToQuat({M_PI / 2, M_PI, M_PI / 6});
  EXPECT_NEAR(q.w(), std::cos(M_PI / 4) * std::cos(M_PI / 12), 1e-15);
  EXPECT_NEAR(q.x(), std::cos(M_PI / 4) * std::sin(M_PI / 12), 1e-15);
  EXPECT_NEAR(q.y(), std::sin(M_PI / 4) * std::cos(M_PI + M_PI / 12), 1e-15);
  EXPECT_NEAR(q.z(), std::sin(M_PI / 4) * std::sin(M_PI + M_PI / 12), 1e-15);
}

TEST(SO3Grid, SizesAndLevels) {
  EXPECT_EQ(IncrementalSO3Grid::cellsAtResolution(0), 72u);
  EXPECT_EQ(IncrementalSO3Grid::cellsAtResolution(2), 4608u);
  EXPECT_EQ(IncrementalSO3Grid::prefixThroughResolution(1), 648u);
  EXPECT_EQ(IncrementalSO3Grid::prefixThroughResolution(2), 5256u);
  EXPECT_EQ(IncrementalSO3Grid::resolutionOf(71), 0);
  EXPECT_EQ(IncrementalSO3Grid::resolutionOf(72), 1);
  EXPECT_EQ(IncrementalSO3Grid::resolutionOf(647), 1);
  EXPECT_EQ(IncrementalSO3Grid::resolutionOf(648), 2);
  EXPECT_EQ(IncrementalSO3Grid::resolutionOf(5255), 2);
  EXPECT_EQ(IncrementalSO3Grid::resolutionOf(5256), 3);
  // indices far out still work (level 19 cells have 64-bit indices)
  const Quat q = IncrementalSO3Grid().at(1ULL << 62);
  EXPECT_NEAR(q.norm(), 1.0, 1e-12);
}

TEST(SO3Grid, EachLevelIsExactlyTheHopfGridOfItsResolution) {
  // the level-L block must hold every (HEALPix pixel at Nside 2^L) x (psi cell centre
  // (k + 1/2) 60 deg / 2^L) exactly once: 72 * 8^L cells, brute-force matched to the product set.
  // Level 3 checks the psi halving (the published C++ code steps psi by 30/level deg, integer
  // division, which equals 30/2^(level-1) only for levels 1 and 2)
  IncrementalSO3Grid grid;
  std::uint64_t first = 0;
  for (int L = 0; L <= 3; ++L) {
    const std::uint64_t nside = 1ULL << L, npix = healpixPixels(nside);
    const int npsi = 6 << L;
    std::map<std::pair<long long, long long>, std::uint64_t> pixel_of;  // rounded (theta, phi)
    for (std::uint64_t p = 0; p < npix; ++p) {
      const SphereAngles a = pix2angNest(nside, p);
      pixel_of[{std::llround(a.theta * 1e9), std::llround(a.phi * 1e9)}] = p;
    }
    ASSERT_EQ(pixel_of.size(), npix);
    std::set<std::pair<std::uint64_t, int>> seen;
    const std::uint64_t n = IncrementalSO3Grid::cellsAtResolution(L);
    for (std::uint64_t i = first; i < first + n; ++i) {
      ASSERT_EQ(IncrementalSO3Grid::resolutionOf(i), L);
      const HopfAngles h = grid.hopfAt(i);
      const auto it = pixel_of.find({std::llround(h.theta * 1e9), std::llround(h.phi * 1e9)});
      ASSERT_NE(it, pixel_of.end()) << "element " << i << " is not a pixel centre";
      const double k = h.psi / (2 * M_PI / npsi) - 0.5;
      ASSERT_NEAR(k, std::round(k), 1e-9) << "element " << i << " psi is not a cell centre";
      ASSERT_GE(k, -0.5);
      ASSERT_LT(k, npsi - 0.5);
      EXPECT_TRUE(seen.insert({it->second, static_cast<int>(std::lround(k))}).second)
          << "element " << i << " repeats a cell";
    }
    EXPECT_EQ(seen.size(), n);
    first += n;
  }
}

TEST(SO3Grid, UnitNormAndNoDuplicates) {
  const std::vector<Quat> q = IncrementalSO3Grid().prefix(5256);
  ASSERT_EQ(q.size(), 5256u);
  double max_dot = 0;  // |<qi, qj>| of the closest pair, by brute force
  for (std::size_t i = 0; i < q.size(); ++i) {
    ASSERT_NEAR(q[i].norm(), 1.0, 1e-14);
    for (std::size_t j = 0; j < i; ++j)
      max_dot = std::max(max_dot, std::abs(q[i].coeffs().dot(q[j].coeffs())));
  }
  const double min_angle = 2.0 * std::acos(max_dot);
  // cells of the finest level present (psi step 15 deg, HEALPix Nside 4 pixels ~15 deg apart)
  // are centres of distinct cells: nothing closer than a few degrees
  EXPECT_GT(min_angle, 2 * kDeg);
}

TEST(SO3Grid, RotationAngle) {
  const Quat a(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()));
  const Quat b = a * Quat(Eigen::AngleAxisd(0.7, Vec3::UnitX()));
  EXPECT_NEAR(rotationAngle(a, b), 0.7, 1e-12);
  EXPECT_NEAR(rotationAngle(a, Quat(-a.coeffs())), 0.0, 1e-7);  // q and -q: the same rotation
}

TEST(SO3Grid, PrefixDispersionMatchesThePublishedFigures) {
  // FACTS: 72 -> ~56 deg, 648 -> ~27 deg, 5256 -> ~13 deg. Measured here (probes + hill
  // climbing, a lower bound of the true dispersion): 56.3, 27.9, 13.9 deg.
  IncrementalSO3Grid grid;
  const double d72 = dispersion(grid.prefix(72), 20000, 11) / kDeg;
  const double d648 = dispersion(grid.prefix(648), 20000, 12) / kDeg;
  const double d5256 = dispersion(grid.prefix(5256), 6000, 13) / kDeg;
  EXPECT_GT(d72, 52.0);
  EXPECT_LT(d72, 60.0);
  EXPECT_GT(d648, 25.0);
  EXPECT_LT(d648, 30.0);
  EXPECT_GT(d5256, 12.0);
  EXPECT_LT(d5256, 15.5);
}

TEST(SO3Grid, IntermediatePrefixesAreWellSpread) {
  // the point of the incremental order: a prefix that stops inside a level is still spread over
  // all of SO(3). After 72 + 72 k elements every base cell has k children. With the same probes
  // the estimate cannot grow with k; it must fall well below the base grid's.
  IncrementalSO3Grid grid;
  const double d_base = dispersion(grid.prefix(72), 4000, 21, false);
  double prev = d_base;
  for (int k : {2, 4, 8}) {
    const double d = dispersion(grid.prefix(72 + 72 * k), 4000, 21, false);
    EXPECT_LE(d, prev + 1e-9) << k;
    prev = d;
  }
  EXPECT_LT(prev, 0.6 * d_base);
}
