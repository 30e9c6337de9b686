#pragma once
// contacts: fingertips (paper Alg. 2). The strategy and its steps, each callable alone on a
// PlannerData at a frame (sampleFrame, startAtRest and the fingers before this one placed).
#include <vector>

#include "graspgen/grasp/contact_strategy.hpp"

namespace graspgen {

class FingertipContacts final : public ContactStrategy {
 public:
  ContactKind kind() const override { return ContactKind::Fingertips; }
  // 3.2: the thumb's workspace spheres hold a surface point (with the hierarchy)
  bool frameCanHoldGrasp(const PlannerModel& m, PlannerData& d) const override;
  // the hand at rest, its palm (and links no finger moves) free of the object where the frame put it
  bool placePalm(const PlannerModel& m, PlannerData& d) const override;
  // placeFinger for each finger, thumb first; a finger left at rest must be free itself; the frame
  // ends as soon as min_contacts (or the thumb, 3.5) can no longer be had
  bool placeFingers(const PlannerModel& m, PlannerData& d) const override;
  void describeContacts(const PlannerModel& m, const PlannerData& d, Grasp& g) const override;
};

// a candidate contact: rejected (unreachable, colliding, or filtered with no fallback wanted),
// filtered (collision-free but dropped by the filters: kept as the fallback) or accepted
enum class Candidate { Rejected, Filtered, Accepted };
// where a finger search ended: no contact (the finger stays at rest), only a contact the filters
// drop (the finger keeps its configuration), or a contact that passes them
enum class Placement { AtRest, Filtered, Accepted };

// Alg. 2 for one finger. Candidates in the paper's order: largest workspace sphere first, and in a
// sphere the fingertip centre nearest the sphere's centre first (farthest from the joint limits).
// The first one the finger reaches without collision AND that passes the contact filters is
// chosen; failing that, the first reachable collision-free one (the filters then drop its contact
// but the finger keeps its configuration). AtRest when none. d.tips[finger] holds the contact.
Placement placeFinger(const PlannerModel& m, PlannerData& d, int finger);
// IK, filters and collision for a fingertip contact at sample s; d.q changes only when Accepted
// (a collision-free Filtered candidate is kept in d.fallback_q when want_fallback)
Candidate tryContact(const PlannerModel& m, PlannerData& d, int finger, int s, bool want_fallback);
// the filters, then collision, for the finger at a candidate configuration (d.q, FK done; d.q_saved
// the one before it): Accepted keeps d.q; otherwise d.q returns to d.q_saved (a Filtered
// collision-free candidate is kept in d.fallback_q when want_fallback)
Candidate judgeCandidate(const PlannerModel& m, PlannerData& d, int finger, SurfaceContact contact, bool want_fallback);
// Contact when the contact passes the 3.6.1 filters (finger FK done), else the filter's status
ContactStatus filterVerdict(const PlannerModel& m, PlannerData& d, int finger, const SurfaceContact& contact);
// A finger with fewer than 3 free joints reaches a curve or a surface, almost never a given
// point, so Alg. 2's point IK does not apply: it closes instead (GraspIt!'s auto-grasp), its
// abduction, when free, tried at its rest value then across its range. Same choice rule as
// placeFinger: the first contact passing the filters, else the first collision-free one.
Placement closeFinger(const PlannerModel& m, PlannerData& d, int finger);
// from the current d.q, the finger's closing joints move linearly to their far limits; the
// fingertip stops where its sphere first touches the surface; then filters and collision as in
// tryContact (judgeCandidate). Rejected: it closes without touching, or another link is in the way.
Candidate sweepClosed(const PlannerModel& m, PlannerData& d, int finger, const std::vector<int>& closing, bool want_fallback);
// some surface sample lies in one of the finger's workspace spheres (inflated by the fingertip
// radius): the hierarchy's test that the finger can touch anything from this frame (3.2)
bool workspaceHoldsSample(const PlannerModel& m, PlannerData& d, int finger);
// a candidate normal for a finger after the thumb faces away from the thumb's contact
// (n . n_thumb <= 0), when the thumb holds one and PlannerOptions::require_opposition
bool opposesThumb(const PlannerModel& m, PlannerData& d, int finger, const Vec3& n_O);
// signed gap between the fingertip sphere and the surface at the current FK: < 0 when it sinks;
// fills the closest surface point and its triangle when the sphere is near the surface
double tipGap(const PlannerModel& m, PlannerData& d, int finger, Vec3& closest, int& triangle);
// the contact of a fingertip touching the surface at closest (triangle tri)
SurfaceContact touchingContact(const PlannerModel& m, PlannerData& d, int finger, const Vec3& closest, int tri);
// the first collision-free filtered candidate becomes the finger's contact (the filters drop it
// from the grasp, the finger keeps its configuration): Filtered, or AtRest when there is none
Placement takeFallback(const PlannerModel& m, PlannerData& d, int finger, bool have_fallback);
// back to d.q_saved for the finger, with its FK and collision poses
void restoreFinger(const PlannerModel& m, PlannerData& d, int finger);

}  // namespace graspgen
