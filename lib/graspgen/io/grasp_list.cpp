#include "graspgen/io/grasp_list.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "graspgen/core/digest.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/core/input_file.hpp"
#include "graspgen/io/grasp_motion_io.hpp"
#include "graspgen/io/stability_keys.hpp"
#include "graspgen/io/number_format.hpp"
#include "graspgen/io/text_quote.hpp"
#include "graspgen/io/yaml_reader.hpp"

namespace graspgen {
namespace {

std::string num(double v) { return formatDouble(v); }

// a YAML flow sequence of numbers, e.g. [0.1, 2, -3]
template <typename It>
std::string flow(It begin, It end) {
  std::string s = "[";
  for (It it = begin; it != end; ++it) s += (it == begin ? "" : ", ") + num(*it);
  return s + "]";
}
std::string flow(const Vec3& v) { return flow(v.data(), v.data() + 3); }

std::string quote(const std::string& s) { return yamlQuoted(s); }

std::string lineOf(const YAML::Node& n) { return "line " + std::to_string(n.Mark().line + 1); }

// a finite number (a list may not carry NaN or infinity anywhere)
double finite(const YAML::Node& n, const std::string& file, const char* key) {
  if (!n || !n.IsScalar()) throw Error(file, lineOf(n), std::string("expected '") + key + "' as a number", "regenerate the list with graspgen");
  const double v = n.as<double>();
  if (!std::isfinite(v)) throw Error(file, lineOf(n), std::string("expected a finite '") + key + "', got " + n.Scalar(), "regenerate the list with graspgen");
  return v;
}

Vec3 readVec3(const YAML::Node& n, const std::string& file, const char* key) {
  const YAML::Node v = n[key];
  if (!v || !v.IsSequence() || v.size() != 3)
    throw Error(file, "line " + std::to_string(n.Mark().line + 1),
                std::string("expected '") + key + "' as a list of 3 numbers", "regenerate the list with graspgen");
  return {finite(v[0], file, key), finite(v[1], file, key), finite(v[2], file, key)};
}

// FNV-1a 64 of the text: the list's last line carries it (and the grasp count), so a list cut
// short (even at a grasp boundary) or edited is refused
std::string digestOf(const std::string& text) { return hex16(fnv1a64(text)); }
constexpr const char* kCheckKey = "check: {grasps: ";

// "graspgen-grasp-list/MAJOR[.MINOR]" (lib/graspgen/io/format/grasp_list_format.md): this reader reads majors
// kGraspListOldestMajor..kGraspListMajor with any minor (a minor version only adds keys, which it
// skips; /2 is /3 without motions) and refuses every other major
int checkFormat(const std::string& path, const std::string& format) {
  const std::string stem = "graspgen-grasp-list/";
  int major = -1;
  if (format.rfind(stem, 0) == 0) {
    const std::string v = format.substr(stem.size());
    const std::size_t dot = v.find('.');
    const std::string M = v.substr(0, dot), m = dot == std::string::npos ? "0" : v.substr(dot + 1);
    auto digits = [](const std::string& x) { return !x.empty() && x.size() <= 6 && x.find_first_not_of("0123456789") == std::string::npos; };
    if (digits(M) && digits(m)) major = std::stoi(M);
  }
  const std::string want = "'" + stem + std::to_string(kGraspListMajor) + "'";
  const std::string reads = "major versions " + std::to_string(kGraspListOldestMajor) + " to " + std::to_string(kGraspListMajor);
  if (major < 0)
    throw Error(path, "format", "expected a graspgen grasp list (format " + want + "), got format '" + format + "'",
                "pass a YAML grasp list written by graspgen");
  if (major == 1)
    throw Error(path, "format", "expected a grasp list of format " + want + ", got an older list (no count or digest)",
                "regenerate the list with this graspgen");
  if (major < kGraspListOldestMajor || major > kGraspListMajor)
    throw Error(path, "format", "the list has format major version " + std::to_string(major) + " ('" + format + "'); this graspgen reads " +
                                    reads + " only (lib/graspgen/io/format/grasp_list_format.md)",
                major > kGraspListMajor ? "read it with the graspgen that wrote it, or a newer one" : "regenerate the list with this graspgen");
  return major;
}

// the CSV written beside the list has no header (hand, object, parameters) and no seal: named
// as what it is, with the YAML list as the fix, instead of a missing-seal message
void refuseCsvList(const std::string& path, const std::string& text) {
  if (text.rfind("rank,frame,", 0) != 0) return;
  std::filesystem::path yaml = std::filesystem::path(path).replace_extension(".yaml");
  std::error_code ec;
  throw Error(path, "line 1", "expected the YAML grasp list, got the CSV list (it has no header: hand, object and parameters)",
              "pass the YAML list graspgen wrote beside it" + (std::filesystem::is_regular_file(yaml, ec) ? ": " + yaml.string() : std::string()));
}

// the format line first: another major version is refused before its body is read, whatever
// the body looks like
void checkFormatLine(const std::string& path, const std::string& text) {
  const std::size_t fline = text.rfind("format:", 0) == 0 ? 0 : text.find("\nformat:");
  if (fline == std::string::npos) return;
  const std::size_t b = text.find(':', fline) + 1, e = text.find('\n', b);
  std::string format = text.substr(b, e == std::string::npos ? std::string::npos : e - b);
  format.erase(0, format.find_first_not_of(" \t\"'"));
  format.erase(format.find_last_not_of(" \t\r\"'") + 1);
  checkFormat(path, format);
}

// what the closing line says: the grasp count, and whether the digest matches the text
struct ListSeal {
  std::uint64_t count = 0;
  bool sealed = false;
};

// the last line: check: {grasps: N, digest: "<16 hex of every byte before the line>"}
ListSeal readSeal(const std::string& path, const std::string& text, bool unsealed) {
  ListSeal seal;
  const std::size_t at = text.rfind(std::string("\n") + kCheckKey);
  if (at == std::string::npos && !unsealed)
    throw Error(path, "last line", "expected the closing 'check: {grasps: N, digest: ...}' line, got none: the list is cut short or not a graspgen list",
                "regenerate the list with graspgen");
  if (at == std::string::npos) return seal;
  const std::string tail = text.substr(at + 1);
  const std::string digest = digestOf(text.substr(0, at + 1));
  std::size_t k = std::string(kCheckKey).size();
  std::size_t digits = 0;
  while (k < tail.size() && tail[k] >= '0' && tail[k] <= '9' && digits < 12) seal.count = seal.count * 10 + std::uint64_t(tail[k++] - '0'), ++digits;
  seal.sealed = digits > 0 && tail.compare(k, std::string::npos, ", digest: \"" + digest + "\"}\n") == 0;
  if (!seal.sealed && !unsealed)
    throw Error(path, "last line", "the list does not match its digest: it was edited or damaged after graspgen wrote it",
                "regenerate the list with graspgen (edit the job, not the list)");
  return seal;
}

// the header's parameters; the keys graspgen verify re-checks grasps with are held to the job's
// ranges (io/stability_keys.hpp)
void readParameters(const YAML::Node& params, const std::string& path, GraspListHeader& H) {
  YAML::Node stability(YAML::NodeType::Map);
  for (const auto& kv : params) {
    H.parameters.emplace_back(kv.first.as<std::string>(), kv.second.as<std::string>());
    const std::string& k = H.parameters.back().first;
    if (k != "friction" && k != "cone_edges" && k != "min_contacts" && k != "torsional_friction") continue;
    if (stability[k]) throw Error(path, lineOf(kv.first) + ", key 'header.parameters." + k + "'", "key given twice", "regenerate the list with graspgen");
    stability[k] = kv.second;
  }
  YamlMap keys(stability, path, "header.parameters");
  try {
    readStabilityKeys(keys, {});
  } catch (const Error& e) {
    throw Error(e.file(), e.where(), e.problem(), "regenerate the list with graspgen (its header records the job's parameters)");
  }
}

void readHeader(const YAML::Node& h, const std::string& path, GraspListHeader& H) {
  if (!h) throw Error(path, "header", "missing header", "regenerate the list with graspgen");
  H.program_version = h["program_version"].as<std::string>("");
  H.job = h["job"].as<std::string>("");
  H.hand_name = h["hand"]["name"].as<std::string>();
  H.hand_yaml = h["hand"]["yaml"].as<std::string>();
  H.hand_urdf = h["hand"]["urdf"].as<std::string>("");
  H.hand_digest = h["hand"]["digest"].as<std::string>("");
  H.object_mesh = h["object"]["mesh"].as<std::string>();
  H.object_scale = h["object"]["scale"].as<double>(1.0);
  H.seed = h["seed"].as<std::uint64_t>(0);
  if (h["parameters"]) readParameters(h["parameters"], path, H);
}

// the palm pose of grasp node gn (position and unit quaternion)
Pose readPalmPose(const YAML::Node& gn, const std::string& path) {
  const Vec3 t = readVec3(gn, path, "palm_position");
  const YAML::Node qn = gn["palm_quaternion_wxyz"];
  if (!qn || qn.size() != 4) throw Error(path, "line " + std::to_string(gn.Mark().line + 1), "expected palm_quaternion_wxyz as 4 numbers", "regenerate the list");
  Quat q(finite(qn[0], path, "palm_quaternion_wxyz"), finite(qn[1], path, "palm_quaternion_wxyz"),
         finite(qn[2], path, "palm_quaternion_wxyz"), finite(qn[3], path, "palm_quaternion_wxyz"));
  if (!(std::abs(q.norm() - 1.0) <= 1e-6)) throw Error(path, "line " + std::to_string(qn.Mark().line + 1), "palm quaternion is not unit", "regenerate the list");
  Pose X = Pose::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = t;
  return X;
}

// the quality and shake records, each absent until its stage ran
void readHolding(const YAML::Node& gn, const std::string& path, Grasp& g) {
  if (const YAML::Node qn2 = gn["quality"]) {  // absent in lists of the paper ranking
    g.holding.has_quality = true;
    g.holding.epsilon_fine = finite(qn2["epsilon_fine"], path, "epsilon_fine");
    g.holding.robustness = finite(qn2["robustness"], path, "robustness");
  }
  if (const YAML::Node ln = gn["load_capacity"]) {  // absent unless ranking: holding measured it
    g.holding.has_load_capacity = true;
    g.holding.load_capacity = finite(ln, path, "load_capacity");
  }
  if (const YAML::Node sn = gn["shake"]) {  // absent until graspgen shake ran
    g.holding.shaken = true;
    g.holding.shake_pass = sn["pass"].as<bool>();
    g.holding.shake_drift_mm = finite(sn["drift_mm"], path, "drift_mm");
    g.holding.shake_drift_deg = finite(sn["drift_deg"], path, "drift_deg");
  }
}

FingerContact readContact(const YAML::Node& fn, const std::string& path, int rank) {
  FingerContact f;
  f.finger = fn["finger"].as<std::string>();
  const std::string status = fn["status"].as<std::string>();
  const std::optional<ContactStatus> st = parseContactStatus(status);
  if (!st)
    throw Error(path, lineOf(fn), "grasp " + std::to_string(rank) + ", finger " + f.finger + ": unknown status '" + status +
                "' (expected contact, rest, filtered:force_ellipsoid or filtered:sharp_edge)", "regenerate the list with graspgen");
  f.status = *st;
  f.in_contact = f.status == ContactStatus::Contact;
  if (fn["link"]) f.link = fn["link"].as<std::string>();
  if (f.status != ContactStatus::Rest) {
    f.p_O = readVec3(fn, path, "position");
    f.n_O = readVec3(fn, path, "normal");
    f.triangle = fn["triangle"].as<int>();
    f.curvature_score = finite(fn["curvature_score"], path, "curvature_score");
  }
  return f;
}

// grasp node gn, which must carry rank `rank`
Grasp readGrasp(const YAML::Node& gn, const std::string& path, int rank, int major) {
  Grasp g;
  if (!gn.IsMap()) throw Error(path, lineOf(gn), "expected a grasp (a map)", "regenerate the list with graspgen");
  g.rank = gn["rank"].as<int>();
  if (g.rank != rank)
    throw Error(path, lineOf(gn), "expected rank " + std::to_string(rank) + ", got " + std::to_string(g.rank),
                "regenerate the list with graspgen");
  g.frame_index = gn["frame"].as<std::uint64_t>();
  g.X_OP = readPalmPose(gn, path);
  g.contact_count = gn["contact_count"].as<int>();
  g.curvature_quality = finite(gn["curvature_quality"], path, "curvature_quality");
  g.epsilon = finite(gn["epsilon"], path, "epsilon");
  if (g.contact_count < 0 || g.contact_count > 1000)
    throw Error(path, lineOf(gn), "expected a contact count in [0, 1000]", "regenerate the list with graspgen");
  readHolding(gn, path, g);
  for (const auto& kv : gn["joints"]) g.joints.emplace_back(kv.first.as<std::string>(), finite(kv.second, path, "joints"));
  for (const YAML::Node& fn : gn["fingers"]) g.fingers.push_back(readContact(fn, path, g.rank));
  if (gn["link_contacts"])
    for (const YAML::Node& fn : gn["link_contacts"]) g.link_contacts.push_back(readContact(fn, path, g.rank));
  readGraspMotionYaml(gn, path, major, g.motion);  // absent in /2 lists and grasps the planner gave no motion
  if (const std::string problem = graspValueProblem(g); !problem.empty())
    throw Error(path, lineOf(gn), "grasp " + std::to_string(g.rank) + ": " + problem, "regenerate the list with graspgen");
  return g;
}

// every grasp names the joints and fingers of the first, in its order (graspgen writes every
// movable joint and every finger): the CSV's columns are the first grasp's, so another set
// would write rows longer or shorter than the header (found by tests/fuzz/fuzz_writers.cpp)
void checkSameNames(const Grasp& first, const Grasp& g, const YAML::Node& gn, const std::string& path) {
  const auto sameJoints = std::equal(first.joints.begin(), first.joints.end(), g.joints.begin(), g.joints.end(),
                                     [](const auto& a, const auto& b) { return a.first == b.first; });
  const auto sameFingers = std::equal(first.fingers.begin(), first.fingers.end(), g.fingers.begin(), g.fingers.end(),
                                      [](const auto& a, const auto& b) { return a.finger == b.finger; });
  if (!sameJoints || !sameFingers)
    throw Error(path, lineOf(gn), "grasp " + std::to_string(g.rank) + " names other " + (sameJoints ? "fingers" : "joints") +
                                      " than grasp 1 (every grasp lists every joint and finger of the hand, in one order)",
                "regenerate the list with graspgen");
}

// the list's body after its text checks (format, header, grasps); YAML errors are the caller's
void readListBody(const YAML::Node& root, const std::string& path, const ListSeal& seal, GraspList& list) {
  if (!root["format"] || !root["format"].IsScalar())
    throw Error(path, "format", "expected a grasp list of format '" + list.header.format + "'",
                "pass a YAML grasp list written by graspgen");
  // a list read and written again (thin, shake) is in this graspgen's format
  const int major = checkFormat(path, root["format"].as<std::string>());
  readHeader(root["header"], path, list.header);
  const YAML::Node gs = root["grasps"];
  if (gs && !gs.IsNull() && !gs.IsSequence()) throw Error(path, "grasps", "expected a list of grasps", "regenerate the list");
  const std::size_t n = gs && gs.IsSequence() ? gs.size() : 0;
  if (seal.sealed && n != seal.count)
    throw Error(path, "grasps", "expected " + std::to_string(seal.count) + " grasps (the closing line), got " + std::to_string(n),
                "regenerate the list with graspgen");
  for (const YAML::Node& gn : gs) {
    Grasp g = readGrasp(gn, path, int(list.grasps.size()) + 1, major);
    if (!list.grasps.empty()) checkSameNames(list.grasps.front(), g, gn, path);
    list.grasps.push_back(std::move(g));
  }
}

}  // namespace

std::string graspValueProblem(const Grasp& g) {
  auto bad = [](double v) { return !std::isfinite(v); };
  auto text = [](double v) { return formatDouble(v); };
  const Eigen::Matrix<double, 3, 4> X = g.X_OP.matrix().topRows<3>();
  if (!X.allFinite()) return "expected a finite palm pose";
  const Mat3 R = g.X_OP.linear();
  if (!((R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff() <= 1e-6) || !(R.determinant() > 0))
    return "expected a palm rotation (orthonormal, determinant +1)";
  if (g.contact_count < 0 || g.contact_count > 1000) return "expected a contact count in [0, 1000], got " + std::to_string(g.contact_count);
  for (const auto& [name, v] : {std::pair<const char*, double>{"curvature_quality", g.curvature_quality}, {"epsilon", g.epsilon},
                                {"epsilon_fine", g.holding.epsilon_fine}, {"robustness", g.holding.robustness},
                                {"load_capacity", g.holding.load_capacity},
                                {"drift_mm", g.holding.shake_drift_mm}, {"drift_deg", g.holding.shake_drift_deg}})
    if (bad(v)) return std::string("expected a finite ") + name + ", got " + text(v);
  for (std::size_t i = 0; i < g.joints.size(); ++i) {
    if (bad(g.joints[i].second)) return "expected a finite value of joint '" + g.joints[i].first + "', got " + text(g.joints[i].second);
    for (std::size_t k = 0; k < i; ++k)
      if (g.joints[k].first == g.joints[i].first) return "joint '" + g.joints[i].first + "' is given twice";
  }
  for (const auto* contacts : {&g.fingers, &g.link_contacts})
    for (const FingerContact& f : *contacts) {
      if (f.in_contact != (f.status == ContactStatus::Contact))
        return "finger '" + f.finger + "': in contact does not match its status '" + contactStatusName(f.status) + "'";
      if (!f.p_O.allFinite() || !f.n_O.allFinite() || bad(f.curvature_score))
        return "finger '" + f.finger + "': expected a finite contact point, normal and curvature score";
      if (f.triangle < -1) return "finger '" + f.finger + "': expected a triangle index >= -1, got " + std::to_string(f.triangle);
    }
  return graspMotionProblem(g);
}

std::string graspListYaml(const GraspList& list) {
  const GraspListHeader& h = list.header;
  std::ostringstream s;
  s << "# grasp list written by graspgen " << h.program_version << "; best grasp first\n";
  s << "format: " << quote(h.format) << "\n";
  s << "header:\n";
  s << "  program_version: " << quote(h.program_version) << "\n";
  s << "  job: " << quote(h.job) << "\n";
  s << "  hand: {name: " << quote(h.hand_name) << ", yaml: " << quote(h.hand_yaml)
    << ", urdf: " << quote(h.hand_urdf) << ", digest: " << quote(h.hand_digest) << "}\n";
  s << "  object: {mesh: " << quote(h.object_mesh) << ", scale: " << num(h.object_scale) << "}\n";
  s << "  seed: " << h.seed << "\n";
  s << "  parameters:\n";
  for (const auto& [k, v] : h.parameters) s << "    " << yamlScalar(k) << ": " << quote(v) << "\n";
  s << (list.grasps.empty() ? "grasps: []\n" : "grasps:\n");  // an empty list stays a list
  for (const Grasp& g : list.grasps) {
    const Quat q(g.X_OP.rotation());
    const Vec3 t = g.X_OP.translation();
    s << "  - rank: " << g.rank << "\n";
    s << "    frame: " << g.frame_index << "\n";
    s << "    palm_position: " << flow(t) << "\n";
    s << "    palm_quaternion_wxyz: [" << num(q.w()) << ", " << num(q.x()) << ", " << num(q.y())
      << ", " << num(q.z()) << "]\n";
    s << "    contact_count: " << g.contact_count << "\n";
    s << "    curvature_quality: " << num(g.curvature_quality) << "\n";
    s << "    epsilon: " << num(g.epsilon) << "\n";
    if (g.holding.has_quality)
      s << "    quality: {epsilon_fine: " << num(g.holding.epsilon_fine) << ", robustness: " << num(g.holding.robustness) << "}\n";
    if (g.holding.has_load_capacity) s << "    load_capacity: " << num(g.holding.load_capacity) << "\n";
    if (g.holding.shaken)
      s << "    shake: {pass: " << (g.holding.shake_pass ? "true" : "false") << ", drift_mm: " << num(g.holding.shake_drift_mm)
        << ", drift_deg: " << num(g.holding.shake_drift_deg) << "}\n";
    s << "    joints: {";
    for (size_t i = 0; i < g.joints.size(); ++i)
      s << (i ? ", " : "") << yamlScalar(g.joints[i].first) << ": " << num(g.joints[i].second);
    s << "}\n";
    auto contact = [&](const FingerContact& f) {
      s << "      - {finger: " << yamlScalar(f.finger) << ", status: " << contactStatusName(f.status);
      if (!f.link.empty()) s << ", link: " << yamlScalar(f.link);
      if (f.status != ContactStatus::Rest)
        s << ", position: " << flow(f.p_O) << ", normal: " << flow(f.n_O) << ", triangle: " << f.triangle
          << ", curvature_score: " << num(f.curvature_score);
      s << "}\n";
    };
    s << "    fingers:\n";
    for (const FingerContact& f : g.fingers) contact(f);
    if (!g.link_contacts.empty()) {
      s << "    link_contacts:\n";
      for (const FingerContact& f : g.link_contacts) contact(f);
    }
    writeGraspMotionYaml(s, g.motion);  // last: a grasp's /2 keys keep their lines
  }
  const std::string body = s.str();
  return body + kCheckKey + std::to_string(list.grasps.size()) + ", digest: \"" + digestOf(body) + "\"}\n";
}

std::string graspListCsv(const GraspList& list) {
  std::ostringstream s;
  s << "rank,frame,x,y,z,qw,qx,qy,qz,contacts,curvature_quality,epsilon";
  // the issue-9 columns, only when some grasp has them (lists without them keep their columns)
  bool quality = false, shaken = false, motion = false, load = false;
  for (const Grasp& g : list.grasps) {
    quality |= g.holding.has_quality;
    shaken |= g.holding.shaken;
    motion |= g.motion.planned;
    load |= g.holding.has_load_capacity;
  }
  if (quality) s << ",epsilon_fine,robustness";
  if (load) s << ",load_capacity";
  if (shaken) s << ",shake_pass,shake_drift_mm,shake_drift_deg";
  const std::vector<std::pair<std::string, double>> none;
  const auto& joints0 = list.grasps.empty() ? none : list.grasps.front().joints;
  for (const auto& j : joints0) s << "," << csvField(j.first);
  if (!list.grasps.empty())
    for (const FingerContact& f : list.grasps.front().fingers)
      for (const char* c : {"contact", "px", "py", "pz", "nx", "ny", "nz", "triangle", "curvature_score"})
        s << "," << csvField(f.finger + "_" + c);
  if (motion) s << graspMotionCsvHeader(joints0);  // last: the /2 columns keep their places
  s << "\n";
  for (const Grasp& g : list.grasps) {
    const Quat q(g.X_OP.rotation());
    const Vec3 t = g.X_OP.translation();
    s << g.rank << "," << g.frame_index << "," << num(t.x()) << "," << num(t.y()) << "," << num(t.z()) << ","
      << num(q.w()) << "," << num(q.x()) << "," << num(q.y()) << "," << num(q.z()) << "," << g.contact_count
      << "," << num(g.curvature_quality) << "," << num(g.epsilon);
    if (quality) s << "," << num(g.holding.epsilon_fine) << "," << num(g.holding.robustness);
    if (load) s << "," << (g.holding.has_load_capacity ? num(g.holding.load_capacity) : std::string());
    if (shaken && !g.holding.shaken) s << ",,,";  // beyond shake.candidates: not shaken
    else if (shaken)
      s << "," << (g.holding.shake_pass ? 1 : 0) << "," << num(g.holding.shake_drift_mm) << "," << num(g.holding.shake_drift_deg);
    for (const auto& j : g.joints) s << "," << num(j.second);
    for (const FingerContact& f : g.fingers) {
      s << "," << (f.in_contact ? 1 : 0);
      for (int k = 0; k < 3; ++k) s << "," << num(f.p_O[k]);
      for (int k = 0; k < 3; ++k) s << "," << num(f.n_O[k]);
      s << "," << f.triangle << "," << num(f.curvature_score);
    }
    if (motion) s << graspMotionCsvCells(g, joints0.size());
    s << "\n";
  }
  return s.str();
}

GraspList readGraspList(const std::string& path, bool unsealed) {
  const std::string text = readInputFile(path, "a grasp list (YAML)", kMaxGraspListBytes);
  refuseCsvList(path, text);
  checkFormatLine(path, text);
  const ListSeal seal = readSeal(path, text, unsealed);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(path, "line " + std::to_string(e.mark.line + 1), "malformed YAML: " + e.msg,
                "regenerate the list with graspgen");
  }
  GraspList list;
  try {
    readListBody(root, path, seal, list);
  } catch (const YAML::Exception& e) {
    throw Error(path, "line " + std::to_string(e.mark.line + 1), "unexpected content in grasp list: " + e.msg,
                "regenerate the list with graspgen");
  }
  return list;
}

}  // namespace graspgen
