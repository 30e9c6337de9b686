#pragma once
// The hand against the object and against itself at the data's configuration (FK done, links
// posed in d.collision, palm at d.X_OP): the tests every stage and strategy asks.
#include <cstddef>
#include <limits>
#include <vector>

#include "graspgen/grasp/planner_data.hpp"
#include "graspgen/grasp/planner_model.hpp"

namespace graspgen {

// a point of one of the link's shapes is inside the object (FCL meshes are hollow: a link wholly
// inside touches no triangle)
bool linkBuried(const PlannerModel& m, PlannerData& d, int link);
// the fingertip sphere sinks into the object, or another shape of the tip link touches it
// outside the fingertip ball (the ball's own contacts are the fingertip contact)
bool tipLinkCollides(const PlannerModel& m, PlannerData& d, int finger);
// a core segment of the link's shapes (shape_core.hpp) crosses the object surface
bool coreCrossesSurface(const PlannerModel& m, PlannerData& d, int link);
// what the object's distance queries decide about shape i of link l at X_OL (ShapeBounds):
// a sphere always (its distance query is FCL's test); a cylinder Touches or Free only with margin
// to spare (FCL's GJK would say the same there), else Unknown; other shapes Unknown.
// Free sets clear for a sphere: how far it is from the surface less margin, up to clear_cap
// (a sphere farther is not searched further: a yes/no test passes 0), -1 otherwise
enum class ShapeVerdict { Free, Touches, Unknown };
ShapeVerdict shapeVerdict(const PlannerModel& m, PlannerData& d, int l, std::size_t i, const Pose& X_OL, double margin,
                          double& clear, double clear_cap = std::numeric_limits<double>::infinity());
// the link's shapes against the object: the distance queries, then FCL where they cannot tell
bool linkTouchesObject(const PlannerModel& m, PlannerData& d, int link);
// linksCollide (two links of the hand), with the shape pairs whose bounds (ShapeBounds capsules
// and spheres, else bounding balls) are apart by more than a margin skipped before FCL
bool linksTouch(const PlannerModel& m, PlannerData& d, int a, int b);
// a lower bound of the distance between links a and b (posed in d.hand; <= 0: they may touch):
// the least gap between their shapes' bounding capsules (ShapeBounds) less linksTouch's margin
// (> 0: linksTouch is false), no FCL
double linksGap(const PlannerModel& m, const PlannerData& d, int a, int b);
// the finger's links (posed) against the object, the fingers before it and the palm; counts the
// collision's kind in d.outcome
bool fingerCollides(const PlannerModel& m, PlannerData& d, int finger);
// a link moved by the joints in `moving` touches or overlaps the object; the first one (base to
// tip) in touched when given. first >= 0: that link is tested before the others (same answer,
// cheaper when it is the one touching; touched is then the first found, not base to tip)
// t: the sweep parameter of the current configuration (the links' clearance certificates)
bool movingLinksHitObject(const PlannerModel& m, PlannerData& d, int finger, const std::vector<int>& moving, double t,
                          int* touched, int first = -1);
// a link of the finger collides with the palm, another finger or its own non-adjacent links
// (pairs that overlap at rest excepted)
bool fingerHitsHand(const PlannerModel& m, PlannerData& d, int finger);
// the whole hand at its current configuration touches the object (core, FCL and inside tests)
// s: the retreat offset of the current pose (the links' clearance certificates)
bool handHitsObject(const PlannerModel& m, PlannerData& d, double s);
// the contact of a link that just touches the object at the current configuration (it overlaps the
// surface by no more than a bisection step): its touch point snapped onto the mesh, the triangle's
// normal, and whether it passes the sharp-edge filter; false when it touches nowhere
bool linkContact(const PlannerModel& m, PlannerData& d, int finger, int link, LinkTouch& out);

}  // namespace graspgen
