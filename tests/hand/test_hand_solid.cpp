// The shipped hands have no hollow slab between the palm and the finger bases: points on the
// segments from the palm-link centre to each finger's base joints (and on to the first flexion
// axis), and rows across the palm just below the finger bases, lie inside some link collision
// shape at the rest configuration. Where the real hand is solid the model must be solid, or an
// object can sit inside the hand unseen by the planner and by `graspgen verify`.
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"

#include "hand_test_util.hpp"

using namespace graspgen;
using namespace graspgen::test;

namespace {

constexpr double kTol = 1e-6;  // a point on a shape's surface counts as inside

// p (shape frame) inside a box / cylinder / capsule / sphere; false for other shapes
bool insideShape(const fcl::CollisionGeometryd& g, const Vec3& p) {
  if (const auto* b = dynamic_cast<const fcl::Boxd*>(&g))
    return (p.cwiseAbs() - 0.5 * b->side).maxCoeff() <= kTol;
  if (const auto* c = dynamic_cast<const fcl::Cylinderd*>(&g))
    return std::abs(p.z()) <= 0.5 * c->lz + kTol && p.head<2>().norm() <= c->radius + kTol;
  if (const auto* c = dynamic_cast<const fcl::Capsuled*>(&g)) {
    const double z = std::clamp(p.z(), -0.5 * c->lz, 0.5 * c->lz);
    return (p - Vec3(0, 0, z)).norm() <= c->radius + kTol;
  }
  if (const auto* s = dynamic_cast<const fcl::Sphered*>(&g)) return p.norm() <= s->radius + kTol;
  return false;
}

// the link holding p (palm frame), or "" when no shape does
std::string holder(const HandModel& H, const HandData& d, const Vec3& p) {
  for (size_t l = 0; l < H.links.size(); ++l)
    for (const LinkShape& s : H.links[l].shapes)
      if (insideShape(*s.geometry, (d.X_PL[l] * s.X_LS).inverse() * p)) return H.links[l].name;
  return {};
}

struct Probe {
  std::string what;
  Vec3 p;
};

// n+1 points from a to b, both ends included
void segment(std::vector<Probe>& out, const std::string& what, const Vec3& a, const Vec3& b, int n = 40) {
  for (int i = 0; i <= n; ++i) out.push_back({what, a + (b - a) * (double(i) / n)});
}

class Solid {
 public:
  explicit Solid(const std::string& path) : H(loadHand(path)), d(makeHandData(*H)) {
    forwardKinematics(*H, d, H->q_rest);
    const LinkShape& palm = H->links[size_t(H->palm_link)].shapes.at(0);
    palm_centre = (d.X_PL[size_t(H->palm_link)] * palm.X_LS).translation();
  }
  // origin of a joint in the palm frame at rest
  Vec3 joint(const std::string& name) const {
    const int j = H->jointIndex(name);
    EXPECT_GE(j, 0) << name;
    return d.X_PJ.at(size_t(j)).translation();
  }
  // every probe must be inside a shape; the message lists the ones that are not
  void expectSolid(const std::vector<Probe>& probes) const {
    std::ostringstream bad;
    int misses = 0;
    for (const Probe& pr : probes)
      if (holder(*H, d, pr.p).empty()) {
        if (++misses <= 12) bad << "\n  " << pr.what << " at (" << pr.p.transpose() << ")";
      }
    EXPECT_EQ(misses, 0) << H->name << ": " << misses << " of " << probes.size()
                         << " probes lie in no collision shape (a hollow in the hand model):" << bad.str();
  }
  std::shared_ptr<const HandModel> H;
  HandData d;
  Vec3 palm_centre;
};

}  // namespace

TEST(HandSolid, PointInShapeOnKnownShapes) {
  // the checker itself: FCL conventions (full box sides, cylinder and capsule along z)
  EXPECT_TRUE(insideShape(fcl::Boxd(0.02, 0.04, 0.06), Vec3(0.0099, -0.0199, 0.0299)));
  EXPECT_FALSE(insideShape(fcl::Boxd(0.02, 0.04, 0.06), Vec3(0.0101, 0, 0)));
  EXPECT_TRUE(insideShape(fcl::Cylinderd(0.01, 0.1), Vec3(0.007, 0.007, 0.0499)));
  EXPECT_FALSE(insideShape(fcl::Cylinderd(0.01, 0.1), Vec3(0, 0, 0.0501)));
  EXPECT_TRUE(insideShape(fcl::Capsuled(0.01, 0.1), Vec3(0, 0, 0.0599)));
  EXPECT_FALSE(insideShape(fcl::Capsuled(0.01, 0.1), Vec3(0.008, 0, 0.057)));
  EXPECT_TRUE(insideShape(fcl::Sphered(0.01), Vec3(0.0057, 0.0057, 0.0057)));
  EXPECT_FALSE(insideShape(fcl::Sphered(0.01), Vec3(0.0058, 0.0058, 0.0058)));
}

TEST(HandSolid, SahPalmReachesFingerBases) {
  const Solid s(kSah);
  std::vector<Probe> probes;
  for (const std::string f : {"fore", "middle", "ring"})
    segment(probes, "palm centre -> " + f + " base", s.palm_centre, s.joint(f + "_abduction"));
  // the thumb module: palm centre -> opposition axis at the module's height -> thumb base
  const int opp = s.H->linkIndex("thumb_opposition_link");
  const double module_z = (s.d.X_PL.at(size_t(opp)) * s.H->links.at(size_t(opp)).shapes.at(0).X_LS).translation().z();
  const Vec3 axis(s.joint("thumb_opposition").x(), s.joint("thumb_opposition").y(), module_z);
  segment(probes, "palm centre -> opposition axis", s.palm_centre, axis);
  segment(probes, "opposition axis -> thumb base", axis, s.joint("thumb_abduction"));
  // across the palm 6 mm below the line of the finger bases (the palm's top edge)
  const Vec3 down(0, 0, -0.006);
  segment(probes, "across fore-middle", s.joint("fore_abduction") + down, s.joint("middle_abduction") + down);
  segment(probes, "across middle-ring", s.joint("middle_abduction") + down, s.joint("ring_abduction") + down);
  s.expectSolid(probes);
}

TEST(HandSolid, AllegroPalmReachesFingerBases) {
  const Solid s(kAllegro);
  std::vector<Probe> probes;
  // each finger: palm centre -> base (joint 0, on the palm top) -> first flexion axis (joint 1)
  for (const auto& [name, j0, j1] : {std::tuple{"index", "joint_0", "joint_1"}, std::tuple{"middle", "joint_4", "joint_5"},
                                     std::tuple{"ring", "joint_8", "joint_9"}}) {
    segment(probes, std::string("palm centre -> ") + name + " base", s.palm_centre, s.joint(j0));
    segment(probes, std::string(name) + " base -> first flexion axis", s.joint(j0), s.joint(j1));
  }
  // thumb: palm centre -> joint 12 (inside the palm) -> joint 13. Not joint 13 -> joint 14 (link 13,
  // 17.7 mm): joint 13 lies inside the palm box at rest, so a shape there would collide with the palm
  // box in most of the thumb's range (make_allegro_urdf.py); that short stretch is a known hollow.
  segment(probes, "palm centre -> thumb base", s.palm_centre, s.joint("joint_12"));
  segment(probes, "thumb base -> thumb joint 13", s.joint("joint_12"), s.joint("joint_13"));
  // across the palm 2 mm below the finger bases
  const Vec3 down(0, 0, -0.002);
  segment(probes, "across index-middle", s.joint("joint_0") + down, s.joint("joint_4") + down);
  segment(probes, "across middle-ring", s.joint("joint_4") + down, s.joint("joint_8") + down);
  s.expectSolid(probes);
}

TEST(HandSolid, BarrettPalmReachesFingerBases) {
  const Solid s(kBarrett);
  std::vector<Probe> probes;
  // fingers 1 and 2: palm centre -> spread pivot -> flexion axis; finger 3: palm centre -> flexion axis
  for (const auto& [name, pivot, flex] : {std::tuple{"finger1", "j11", "j12"}, std::tuple{"finger2", "j21", "j22"}}) {
    segment(probes, std::string("palm centre -> ") + name + " spread pivot", s.palm_centre, s.joint(pivot));
    segment(probes, std::string(name) + " spread pivot -> flexion axis", s.joint(pivot), s.joint(flex));
  }
  segment(probes, "palm centre -> finger3 flexion axis", s.palm_centre, s.joint("j32"));
  // across the palm face 5 mm below the flexion axes, from finger 3 to fingers 1 and 2 (not between
  // fingers 1 and 2: their knuckles overhang the palm edge side by side, with a gap between them)
  const Vec3 down(0, 0, -0.005);
  segment(probes, "across finger3-finger1", s.joint("j32") + down, s.joint("j12") + down);
  segment(probes, "across finger3-finger2", s.joint("j32") + down, s.joint("j22") + down);
  s.expectSolid(probes);
}
