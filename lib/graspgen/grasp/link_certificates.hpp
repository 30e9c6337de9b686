#pragma once
// Clearance certificates of the links over a sweep's parameter (the palm's retreat, a finger's
// closing): where a link is certified free or buried, the sweeps skip its tests.
#include <vector>

#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_model.hpp"

namespace graspgen {

// a certificate keeps this much (m) in hand against rounding in FCL's tests and the distance query
constexpr double kClearanceMargin = 1e-5;

// no link certified (a new sweep)
void clearCertificates(PlannerData& d);
inline bool certifiedFree(const PlannerData& d, int link, double t) { return d.free_lo[link] <= t && t <= d.free_hi[link]; }
// the least clearance of the link's bounding balls (posed at d.hand) beyond floor: surface
// distance minus radius minus floor
double ballClearance(const PlannerModel& m, PlannerData& d, int link, double floor);
// certifies link l over [t - clear / speed, t + clear / speed] in (lo, hi), where the model
// allows certificates (closed meshes) and the clearance and speed are positive
void certify(const PlannerModel& m, std::vector<double>& lo, std::vector<double>& hi, int l, double t, double clear, double speed);
// a bound on how far link l's points move when the finger's closing joints go from q0 to q1
double linkSpeed(const PlannerModel& m, int link, const std::vector<int>& moving, const VecX& q0, const VecX& q1);
// the link's full object test (core, FCL, buried) at parameter t, with its certificates
bool linkHitsObject(const PlannerModel& m, PlannerData& d, int link, double t, double speed, bool core_tested);

}  // namespace graspgen
