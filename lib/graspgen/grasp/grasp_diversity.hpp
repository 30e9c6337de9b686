#pragma once
// How spread a grasp list is, and how to make it sparser, in palm-pose space (the palm frame X_OP
// in the object frame): near-duplicate removal, the "distinct at d" count of the run summary, and
// thinning by farthest-point sampling. All keep the list's rank order and are deterministic.
#include <cstddef>
#include <vector>

#include "graspgen/io/grasp_list.hpp"

namespace graspgen {

// distance between the palm origins of a and b (metres)
double palmDistance(const Grasp& a, const Grasp& b);
// angle of the rotation taking a's palm orientation to b's (radians, 0..pi)
double palmAngle(const Grasp& a, const Grasp& b);

// a and b are the same grasp at (d, angle): palm origins within d AND palm orientations within angle
bool samePalmPose(const Grasp& a, const Grasp& b, double d, double angle);

// indices of a greedy cover of the list in its order: a grasp is kept unless it is the same
// (samePalmPose) as one kept before it. With a ranked list, every dropped grasp has a better one
// within (d, angle).
std::vector<size_t> palmPoseCover(const std::vector<Grasp>& grasps, double d, double angle);

// the size of palmPoseCover: how many grasps are distinct at (d, angle)
size_t distinctGrasps(const std::vector<Grasp>& grasps, double d, double angle);

// pose distance used for thinning: sqrt(|dp|^2 + (length * angle)^2), length in metres per radian
// (a rotation by angle about a point length away from the palm origin moves that point by about
// length * angle)
double palmPoseDistance(const Grasp& a, const Grasp& b, double length);

// the default length of palmPoseDistance: the median over the list of the distance from the palm
// origin to the centroid of the grasp's contacts (a turn of the hand about its grasp moves the palm
// by about that per radian); 0.1 m when no grasp has a contact
double palmReach(const std::vector<Grasp>& grasps);

// indices (ascending, i.e. in list order) of n grasps chosen by farthest-point sampling with
// palmPoseDistance: the first grasp, then repeatedly the grasp farthest from all chosen ones
// (ties: the earlier one). All indices when n >= size.
std::vector<size_t> thinIndices(const std::vector<Grasp>& grasps, size_t n, double length);

// keeps the grasps of thinIndices (in list order) and re-numbers ranks 1..n
void thinGrasps(std::vector<Grasp>& grasps, size_t n, double length);

// how much of the object the list's contacts touch (the run summary's coverage): the contacts are
// the in-contact entries of every grasp (fingers and link_contacts)
struct ContactCoverage {
  double surface_share = 0.0;  // share of the surface points within radius of some contact
  size_t regions = 0;          // contacts pairwise farther apart than radius (greedy, in list order)
  size_t contacts = 0;         // in-contact entries counted
};

// surface_points: uniform over the surface area (the object's samples), so surface_share estimates
// the share of the surface area within radius (Euclidean) of a contact
ContactCoverage contactCoverage(const std::vector<Grasp>& grasps, const std::vector<Vec3>& surface_points, double radius);

}  // namespace graspgen
