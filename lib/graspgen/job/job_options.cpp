#include "graspgen/job/job_options.hpp"

#include <cmath>

#include "graspgen/io/number_format.hpp"
#include "graspgen/io/stability_keys.hpp"

namespace graspgen {

// budgets of a job (docs/robustness.md, 'Input limits'): frames are planned one by one, but the
// position and orientation grids are held in memory
constexpr long long kMaxPositions = 10'000'000;
constexpr long long kMaxOrientations = 1'000'000;

const char* rankingName(Ranking r) { return r == Ranking::Paper ? "paper" : r == Ranking::Robust ? "robust" : "holding"; }

namespace {

constexpr double kBig = 1e9;  // counts: "no limit" in practice, never an int overflow

// `[](Job& j) -> KeyMember { return &j.M; }`: the row's member, once
#define GRASPGEN_MEMBER(M) [](Job& j) -> KeyMember { return &j.M; }

using S = KeyScope;
using U = KeyUnit;

// the run's inputs
std::vector<JobKey> inputKeys() {
  return {
    {"hand", GRASPGEN_MEMBER(run.hand_yaml), 0, 0, "hand.yaml of the hand (hands/NAME/hand.yaml)", "required", U::RequiredPath, S::Always, false},
    {"object", GRASPGEN_MEMBER(run.object), 0, 0, "an object descriptor (objects/NAME.yaml) or a mesh file (STL, OBJ, PLY, OFF, 3DS, DAE, glTF)",
     "required", U::RequiredPath, S::Always, false},
    {"object_scale", GRASPGEN_MEMBER(run.object_scale), 0.0, 1e6, "scale factor of the mesh (> 0)", "from the descriptor", U::Plain, S::Always, false},
    {"object_target_size", GRASPGEN_MEMBER(run.object_target_size), 0.0, 100.0,
     "instead of object_scale: the largest bounding-box side in metres", "from the descriptor", U::Plain, S::Always, false},
  };
}

// the planner's frames (PlannerOptions, SurfaceFrameOptions)
std::vector<JobKey> frameKeys() {
  return {
    {"frames", GRASPGEN_MEMBER(planner.frames), 0, 0,
     "`surface`: frames from the object surface along the hand's thumb-to-fingers axis; `grid`: the paper's 3.1"},
    {"positions", GRASPGEN_MEMBER(planner.positions), 1, double(kMaxPositions),
     "frames: grid: positions (grid in the bounding box); frames = positions x orientations", nullptr, U::Plain, S::GridFrames},
    {"orientations", GRASPGEN_MEMBER(planner.orientations), 1, double(kMaxOrientations),
     "frames: grid: orientations (incremental SO(3) grid)", nullptr, U::Plain, S::GridFrames},
    {"surface_points", GRASPGEN_MEMBER(planner.surface.points), 1, double(kMaxPositions),
     "frames: surface: chords used (farthest-point order); frames = surface_points x rolls x standoffs", nullptr, U::Plain, S::SurfaceFrames},
    {"rolls", GRASPGEN_MEMBER(planner.surface.rolls), 1, 3600, "frames: surface: rolls about each chord", nullptr, U::Plain, S::SurfaceFrames},
    {"standoffs", GRASPGEN_MEMBER(planner.surface.standoffs), -0.5, 0.5, "frames: surface: palm stand-offs along its approach (m)", nullptr,
     U::Plain, S::SurfaceFrames},
    {"contacts", GRASPGEN_MEMBER(planner.contacts), 0, 0,
     "`fingertips`: fingertip point contacts through the workspace spheres (the paper); `links`: every finger closes until its links "
     "touch (power grasps); `pads`: a parallel gripper (two fingers) closes until both pads touch, soft-finger contacts "
     "(docs/method.md, \"Pad contacts\")"},
    {"thumb_candidates", GRASPGEN_MEMBER(planner.thumb_candidates), 0, 1e6,
     "frames: surface with fingertip contacts: candidates the thumb tries per frame, nearest its chord end first; 0 = every candidate in "
     "its spheres",
     nullptr, U::Plain, S::SurfaceFingertips},
    {"finger_candidates", GRASPGEN_MEMBER(planner.finger_candidates), 0, 1e6,
     "the same for each other finger (nearest the chord's other end)", nullptr, U::Plain, S::SurfaceFingertips},
  };
}

// the workspace spheres (WorkspaceOptions) and the object model (ObjectModelOptions)
std::vector<JobKey> modelKeys() {
  return {
    {"k_max", GRASPGEN_MEMBER(workspace.k_max), 1, 10000, "workspace spheres per finger (Algorithm 1)"},
    {"r_min", GRASPGEN_MEMBER(workspace.r_min), 1e-5, 1.0, "smallest workspace sphere radius (m)"},
    {"sample_step", GRASPGEN_MEMBER(object.sample_step), 0.0, 1.0, "surface sampling step (m, at least 0.1 mm)", "half the fingertip radius"},
    {"force_ellipsoid_angle_deg", GRASPGEN_MEMBER(planner.force_ellipsoid_angle), 0.0, 180.0,
     "force-ellipsoid filter threshold (the authors' code; paper text: 60)", nullptr, U::Degrees},
    {"sharp_edge_angle_deg", GRASPGEN_MEMBER(object.sharp_edge_angle), 0.0, 180.0,
     "sharp-edge filter: edges sharper than this (deg) are sharp", nullptr, U::Degrees},
    {"sharp_edge_distance", GRASPGEN_MEMBER(planner.sharp_edge_distance), -1.0, 1.0,
     "sharp-edge filter: contacts nearer a sharp edge of their own surface patch (m) are dropped",
     "the contact patch radius (3.6 mm for a 13 mm fingertip)"},
    {"use_hierarchy", GRASPGEN_MEMBER(planner.use_hierarchy), 0, 0, "false: finger IK on every surface point (benchmark baseline)"},
  };
}

// stability (3.6.2): the ranges are the list header's (io/stability_keys.hpp)
std::vector<JobKey> stabilityKeys() {
  return {
    {"friction", GRASPGEN_MEMBER(planner.friction), 0.0, kFrictionMax,
     "point contact with friction; the robust quality and the shake use the same"},
    {"cone_edges", GRASPGEN_MEMBER(planner.cone_edges), kConeEdgesMin, kConeEdgesMax, "edges of the linearised friction cone"},
    {"min_contacts", GRASPGEN_MEMBER(planner.min_contacts), kMinContactsMin, kMinContactsMax,
     "force closure needs min_contacts (with contacts: pads 2 unless given)"},
    {"torsional_friction", GRASPGEN_MEMBER(planner.torsional_friction), 0.0, kTorsionalFrictionMax,
     "soft-finger contacts: each contact also resists a moment about its normal up to this (m) x its normal force; the planner's force "
     "closure and epsilon, the robust quality, `verify` and the shake use it",
     "0; with contacts: pads 2/3 x friction x the fingertip radius (the pad's inscribed sphere)", U::Plain, S::PadsOrGiven},
  };
}

// the way in and out of every kept grasp (MotionOptions, grasp/motion/plan_motion.hpp)
std::vector<JobKey> motionKeys() {
  return {
    {"motion.plan", GRASPGEN_MEMBER(planner.motion.plan), 0, 0,
     "plan each force-closure grasp's pre-grasp posture, approach, squeeze posture and retreat (swept free of the object); a grasp "
     "with no free way in is dropped (summary: no_way_in)"},
    {"motion.clearance", GRASPGEN_MEMBER(planner.motion.clearance), 1e-4, 0.1,
     "every link of the pre-grasp posture at least this far from the object (m); the palm backs off in steps of it"},
    {"motion.approach_distance", GRASPGEN_MEMBER(planner.motion.approach_distance), 1e-3, 1.0,
     "stand-off -> pre-grasp palm pose along the approach (m)"},
    {"motion.retreat_distance", GRASPGEN_MEMBER(planner.motion.retreat_distance), 1e-3, 1.0, "the way out from the grasp (m)"},
    {"motion.squeeze_force", GRASPGEN_MEMBER(planner.motion.squeeze_force), 0.0, 1000.0,
     "the squeeze posture presses each contact with at most this (N) normal force, the forces balanced (no net force or torque on the object)"},
    {"motion.stiffness", GRASPGEN_MEMBER(planner.motion.stiffness), 1e-3, 1e6,
     "joint stiffness of the position-controlled fingers the squeeze posture is for (N m/rad; DexGraspBench's kp; the shake's stiffer drives press twice the squeeze_force)"},
    {"motion.stiffness_linear", GRASPGEN_MEMBER(planner.motion.stiffness_linear), 1e-3, 1e8,
     "the same for prismatic joints (N/m)"},
  };
}

// the list (ListOptions)
std::vector<JobKey> listKeys() {
  return {
    {"max_grasps", GRASPGEN_MEMBER(list.max_grasps), 0, kBig, "cap of the list (0 = none)"},
    {"remove_duplicates", GRASPGEN_MEMBER(list.remove_duplicates), 0, 0, "near-duplicate removal"},
    {"duplicate_tolerance", GRASPGEN_MEMBER(list.duplicate_tolerance), 0.0, 1.0,
     "near duplicates: palm origins within this (m) AND palm orientations within duplicate_angle_deg of a better kept grasp"},
    {"duplicate_angle_deg", GRASPGEN_MEMBER(list.duplicate_angle), 0.0, 180.0,
     "near duplicates: the angle (greedy, rank order kept)", nullptr, U::Degrees},
    {"thin_to", GRASPGEN_MEMBER(list.thin_to), 0, kBig,
     "thin the list to N grasps spread in palm pose (farthest-point sampling from the best grasp; kept in rank order); 0 = off"},
    {"thin_length", GRASPGEN_MEMBER(list.thin_length), 0.0, 10.0,
     "pose distance of the thinning sqrt(|dp|^2 + (thin_length * angle)^2), in m/rad; 0 = median palm-to-contacts distance of the list"},
    {"ranking", GRASPGEN_MEMBER(list.ranking), 0, 0,
     "`paper` (3.6.3 comparison, exactly), `robust` (see \"Grasps that hold\") or `holding`: the load capacity (the load the "
     "contacts resist in the shake's six directions within the joint torque limits, shake.mass/acceleration/max_torque/max_force), ties "
     "by the robust order"},
    {"min_epsilon", GRASPGEN_MEMBER(list.min_epsilon), 0.0, 1.0, "grasps whose fine (16-edge) epsilon is lower are not written"},
    {"min_load_capacity", GRASPGEN_MEMBER(list.min_load_capacity), 0.0, 100.0,
     "ranking: holding: grasps whose load capacity (the smallest multiple of the shake's load its contacts resist within the torque "
     "limit) is lower are not written, nor shaken (docs/physics-check.md: below 0.5, 2 % held); 0 = off",
     nullptr, U::Plain, S::Always, false},
    {"target_grasps", GRASPGEN_MEMBER(list.target_grasps), 0, kBig,
     "surface frames: while the list would write fewer grasps (past min_epsilon; with shake.keep: that held), plan as many frames "
     "again (more chords, then the rolls turned between the earlier ones) up to max_frames; the grasps are those of one run of the "
     "final size (summary: rounds); 0 = plan the job's frames once", nullptr, U::Plain, S::SurfaceFrames, false},
    {"max_frames", GRASPGEN_MEMBER(list.max_frames), 0, kBig, "target_grasps: the most frames planned in all", "16 x the job's frames",
     U::Plain, S::SurfaceFrames, false},
  };
}

// the shake of the written list (ShakeOptions; the list header records them as shake.*)
std::vector<JobKey> shakeKeys() {
  return {
    {"shake.enabled", GRASPGEN_MEMBER(list.shake), 0, 0, "run the shake test on the written list (see below)", nullptr, U::Plain, S::Always, false},
    {"shake.preset", GRASPGEN_MEMBER(shake.preset), 0, 0,
     "load protocol: `graspgen` or `dexgraspbench` (that benchmark's numbers, docs/physics-check.md); the other shake keys given "
     "override it",
     nullptr, U::Plain, S::Always, false},
    {"shake.from_grasp", GRASPGEN_MEMBER(shake.from_grasp), 0, 0,
     "start every grasp at its grasp posture; false: a grasp with a planned motion replays it (stand-off, approach, close, squeeze)",
     nullptr, U::Plain, S::Always, false},
    {"shake.fast", GRASPGEN_MEMBER(shake.fast), 0, 0,
     "the fast protocol: the six trials weakest direction first, a trial ends at its first calm check (docs/physics-check.md)",
     nullptr, U::Plain, S::Always, false},
    {"shake.mass", GRASPGEN_MEMBER(shake.mass), 1e-4, 1000.0, "object mass (kg)", nullptr, U::Plain, S::Always, false},
    {"shake.max_torque", GRASPGEN_MEMBER(shake.max_torque), 1e-4, 100.0, "holding torque limit (N m per revolute finger joint)", nullptr, U::Plain,
     S::Always, false},
    {"shake.max_force", GRASPGEN_MEMBER(shake.max_force), 1e-3, 10000.0, "holding force limit (N per prismatic finger joint: a gripper's; the low end of common grippers' grip force, Robotiq 2F-85 20-235 N, Franka Hand 70 N continuous)", nullptr,
     U::Plain, S::Always, false},
    {"shake.squeeze_force", GRASPGEN_MEMBER(shake.squeeze_force), 0.0, 1000.0, "squeeze (N per touching finger)", nullptr, U::Plain,
     S::Always, false},
    {"shake.keep", GRASPGEN_MEMBER(list.shake_keep), 0, 0,
     "write only the grasps that held (not the unshaken ones beyond shake.candidates either)", nullptr, U::Plain, S::Always, false},
    {"shake.candidates", GRASPGEN_MEMBER(list.shake_candidates), 0, 1e6,
     "shake only the best N of the ranked list (0 = all); the grasps that hold then come first, then the unshaken ones, then those that "
     "slip (CSV: empty shake columns for the unshaken)",
     nullptr, U::Plain, S::Always, false},
    {"shake.max_drift_mm", GRASPGEN_MEMBER(shake.max_drift_mm), 0.1, 1000.0,
     "pass threshold of the object's drift (mm; config/default.yaml: 10, half of what the test allows, as a margin)", nullptr, U::Plain,
     S::Always, false},
    {"shake.max_drift_deg", GRASPGEN_MEMBER(shake.max_drift_deg), 0.1, 180.0, "the same for its rotation (deg; config/default.yaml: 7.5)",
     nullptr, U::Plain, S::Always, false},
  };
}

// the run (RunOptions; the workspace-sphere cache is WorkspaceOptions')
std::vector<JobKey> runKeys() {
  return {
    {"seed", GRASPGEN_MEMBER(run.seed), 0, double(1LL << 62), "random seed of every stage", nullptr, U::Plain, S::Always, false},
    {"threads", GRASPGEN_MEMBER(run.threads), 0, 1024, "worker threads (0 = all cores)", nullptr, U::Plain, S::Always, false},
    {"output.dir", GRASPGEN_MEMBER(run.out_dir), 0, 0, "where to write", nullptr, U::Path, S::Always, false},
    {"output.name", GRASPGEN_MEMBER(run.name), 0, 0, "file stem of the outputs", "job name", U::Plain, S::Always, false},
    {"output.formats", GRASPGEN_MEMBER(run.formats), 0, 0, "grasp list formats (csv, yaml)", nullptr, U::Plain, S::Always, false},
    {"output.scenes", GRASPGEN_MEMBER(run.scene_exports), 0, 1000, "PLY scenes of the best N grasps", nullptr, U::Plain, S::Always, false},
    {"cache_dir", GRASPGEN_MEMBER(workspace.cache_dir), 0, 0, "workspace-sphere cache", "$GRASPGEN_CACHE or ~/.cache/graspgen", U::Path,
     S::Always, false},
  };
}

// the rows in the order of the list header's parameters
std::vector<JobKey> makeJobKeys() {
  std::vector<JobKey> keys;
  for (auto part : {inputKeys, frameKeys, modelKeys, stabilityKeys, motionKeys, listKeys, shakeKeys, runKeys}) {
    const std::vector<JobKey> rows = part();
    keys.insert(keys.end(), rows.begin(), rows.end());
  }
  return keys;
}

#undef GRASPGEN_MEMBER

// degrees back from radians, without the last-bit noise (60, not 59.99999999999999)
std::string degreesText(double rad) { return formatDouble(std::round(rad * 180 / M_PI * 1e9) / 1e9); }

std::string numbersText(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "[" : ", ") + formatDouble(x);
  return s + "]";
}

template <class... F>
struct Overload : F... {
  using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;

// a Markdown cell: a pipe is "\|"
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

const std::vector<JobKey>& jobKeys() {
  static const std::vector<JobKey> keys = makeJobKeys();
  return keys;
}

std::string jobKeyText(const JobKey& k, const Job& job) {
  // the rows give write access; reading through them leaves the job as it is
  const KeyMember m = k.member(const_cast<Job&>(job));
  return std::visit(Overload{[&](double* v) { return k.unit == KeyUnit::Degrees ? degreesText(*v) : formatDouble(*v); },
                             [](int* v) { return std::to_string(*v); }, [](long long* v) { return std::to_string(*v); },
                             [](std::uint64_t* v) { return std::to_string(*v); },
                             [](bool* v) { return std::string(*v ? "true" : "false"); },
                             [](std::vector<double>* v) { return numbersText(*v); }, [](std::string* v) { return *v; },
                             [](FrameKind* v) { return std::string(frameKindName(*v)); },
                             [](ContactKind* v) { return std::string(contactKindName(*v)); },
                             [](Ranking* v) { return std::string(rankingName(*v)); },
                             [](OutputFormats* v) {
                               const std::string both = v->csv && v->yaml ? ", " : "";
                               return "[" + std::string(v->csv ? "csv" : "") + both + (v->yaml ? "yaml" : "") + "]";
                             }},
                    m);
}

bool jobKeyApplies(const JobKey& k, const Job& job) {
  const bool grid = job.planner.frames == FrameKind::Grid;
  switch (k.scope) {
    case KeyScope::GridFrames: return grid;
    case KeyScope::SurfaceFrames: return !grid;
    case KeyScope::SurfaceFingertips: return !grid && job.planner.contacts == ContactKind::Fingertips;
    case KeyScope::PadsOrGiven: return job.planner.contacts == ContactKind::Pads || job.planner.torsional_friction >= 0;
    case KeyScope::Always: break;
  }
  return true;
}

std::string jobKeyTable() {
  const Job defaults;
  std::string t = "| key | meaning | default |\n| --- | --- | --- |\n";
  for (const JobKey& k : jobKeys())
    t += "| " + std::string(k.key) + " | " + cell(k.doc) + " | " + cell(k.default_doc ? k.default_doc : jobKeyText(k, defaults)) + " |\n";
  return t;
}

}  // namespace graspgen
