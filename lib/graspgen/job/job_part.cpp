#include "graspgen/job/job_part.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

#include "graspgen/core/atomic_file.hpp"
#include "graspgen/core/digest.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/core/input_file.hpp"
#include "graspgen/core/output_set.hpp"
#include "graspgen/hand/finger_workspace.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/io/grasp_motion_io.hpp"
#include "graspgen/io/number_format.hpp"
#include "graspgen/mesh/object_model.hpp"

namespace graspgen {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
constexpr const char* kFormat = "graspgen-part/3";  // 2: the motion stage (counts, times, each grasp's motion); 3: its close direction
constexpr const char* kCheck = "check grasps ";

// the counters (statCounters) are written by name; the histograms, fingers and seconds apart
constexpr double PlannerStats::*kSeconds[] = {&PlannerStats::t_rejection, &PlannerStats::t_search, &PlannerStats::t_ik,
                                              &PlannerStats::t_collision, &PlannerStats::t_filters, &PlannerStats::t_stability,
                                              &PlannerStats::t_motion};

// doubles as C99 hex floats: exact, so a merge ranks the very bits the unsharded run ranks
std::string hx(double v) { return formatHexDouble(v); }
std::string q(const std::string& s) {
  std::ostringstream o;
  o << std::quoted(s);
  return o.str();
}

void writeContact(std::ostringstream& o, const FingerContact& c) {
  o << q(c.finger) << " " << c.in_contact << " " << q(contactStatusName(c.status));
  for (int i = 0; i < 3; ++i) o << " " << hx(c.p_O[i]);
  for (int i = 0; i < 3; ++i) o << " " << hx(c.n_O[i]);
  o << " " << c.triangle << " " << hx(c.curvature_score) << " " << q(c.link) << "\n";
}

// a planned motion's line (none when not planned: parts without motions read as before)
void writeMotion(std::ostringstream& o, const GraspMotion& m) {
  if (!m.planned) return;
  o << "motion";
  for (const auto* posture : {&m.pregrasp, &m.squeeze}) {
    o << " " << posture->size();
    for (const auto& [name, v] : *posture) o << " " << q(name) << " " << hx(v);
  }
  for (const double* v : motionNumbers(m)) o << " " << hx(*v);
  o << "\n";
}

// reads the tokens of a part's body; any surprise is the same Error naming the file
class Reader {
 public:
  Reader(const std::string& path, const std::string& body) : path_(path), in_(body) {}
  std::string word() {
    std::string w;
    if (!(in_ >> std::quoted(w))) fail("the file ends early");
    return w;
  }
  // the next word, left to be read (an optional line: "" at the end)
  std::string peek() {
    const std::streampos at = in_.tellg();
    std::string w;
    if (!(in_ >> std::quoted(w))) w.clear();
    in_.clear();
    in_.seekg(at);
    return w;
  }
  void expect(const std::string& key) {
    const std::string w = word();
    if (w != key) fail("expected '" + key + "', got '" + w + "'");
  }
  std::uint64_t u64() {
    const std::string w = word();
    if (w.empty() || w.find_first_not_of("0123456789") != std::string::npos) fail("expected a whole number, got '" + w + "'");
    errno = 0;
    const unsigned long long v = std::strtoull(w.c_str(), nullptr, 10);
    if (errno) fail("number out of range: '" + w + "'");
    return v;
  }
  long long i64() {
    const std::string w = word();
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(w.c_str(), &end, 10);
    if (w.empty() || *end || errno) fail("expected an integer, got '" + w + "'");
    return v;
  }
  double dbl() {
    const std::string w = word();
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (w.empty() || *end) fail("expected a number, got '" + w + "'");
    return v;
  }
  bool flag() {
    const std::uint64_t v = u64();
    if (v > 1) fail("expected 0 or 1");
    return v == 1;
  }
  FingerContact contact() {
    FingerContact c;
    c.finger = word();
    c.in_contact = flag();
    const std::string status = word();
    const std::optional<ContactStatus> st = parseContactStatus(status);
    if (!st) fail("unknown finger status '" + status + "'");
    c.status = *st;
    for (int i = 0; i < 3; ++i) c.p_O[i] = dbl();
    for (int i = 0; i < 3; ++i) c.n_O[i] = dbl();
    c.triangle = int(i64());
    c.curvature_score = dbl();
    c.link = word();
    return c;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(path_, "", "not a readable graspgen part file: " + what, "plan this shard again (graspgen JOB.yaml --shard K/N)");
  }

 private:
  std::string path_;
  std::istringstream in_;
};

// a part's grasp against the job's hand, as graspselect and verify read a list: every movable
// joint once by name (no other), actuated ones within their limits, the hand's fingers in
// planning order, contact links of the hand; "" when it fits
std::string handProblem(const HandModel& hand, const Grasp& g) {
  const std::vector<std::string> names = hand.movableJointNames();
  for (const auto& [name, v] : g.joints) {
    if (std::find(names.begin(), names.end(), name) == names.end()) return "unknown joint '" + name + "' (not a movable joint of hand '" + hand.name + "')";
    for (int i = 0; i < hand.nq(); ++i)
      if (hand.q_names[i] == name && !(v >= hand.q_lower[i] - 1e-6 && v <= hand.q_upper[i] + 1e-6))
        return "joint '" + name + "' is " + formatDouble(v) + ", outside its limits [" + formatDouble(hand.q_lower[i]) + ", " +
               formatDouble(hand.q_upper[i]) + "]";
  }
  for (const std::string& n : names)
    if (std::none_of(g.joints.begin(), g.joints.end(), [&](const auto& j) { return j.first == n; })) return "no value for joint '" + n + "'";
  if (g.fingers.size() != hand.fingers.size()) return "expected " + std::to_string(hand.fingers.size()) + " fingers, got " + std::to_string(g.fingers.size());
  for (std::size_t f = 0; f < g.fingers.size(); ++f)
    if (g.fingers[f].finger != hand.fingers[f].name) return "expected finger '" + hand.fingers[f].name + "', got '" + g.fingers[f].finger + "'";
  for (const auto* contacts : {&g.fingers, &g.link_contacts})
    for (const FingerContact& c : *contacts)
      if (!c.link.empty() && std::none_of(hand.links.begin(), hand.links.end(), [&](const HandLink& l) { return l.name == c.link; }))
        return "unknown link '" + c.link + "'";
  return {};
}

}  // namespace

std::string partSuffix(std::uint64_t shard, std::uint64_t shards) {
  return ".part-" + std::to_string(shard) + "-of-" + std::to_string(shards);
}

std::string graspPartText(const GraspPart& p) {
  std::ostringstream o;
  const PlannerStats& st = p.stats;
  o << kFormat << "\njob " << q(p.job_path) << " " << q(p.job_file) << "\njob_digest " << p.job_digest << "\nseed " << p.seed << "\nshard "
    << p.shard << " " << p.shards << "\nframes " << p.frames << "\nseconds " << hx(p.seconds) << "\n";
  o << "stats " << statCounters().size() << "\n";
  for (const auto& [name, member] : statCounters()) o << name << " " << st.*member << "\n";
  o << "placed";
  for (auto v : st.placed_histogram) o << " " << v;
  o << "\ncontacts";
  for (auto v : st.contact_histogram) o << " " << v;
  o << "\ntimes";
  for (double PlannerStats::*t : kSeconds) o << " " << hx(st.*t);
  o << "\nfingers " << st.fingers.size() << "\n";
  for (const FingerStats& f : st.fingers) o << f.searched << " " << f.contact << " " << f.filtered << " " << f.at_rest << "\n";
  o << "grasps " << p.grasps.size() << "\n";
  for (const Grasp& g : p.grasps) {
    o << "grasp " << g.frame_index << " " << g.rank << " " << g.contact_count << " " << hx(g.curvature_quality) << " "
      << hx(g.epsilon);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) o << " " << hx(g.X_OP.matrix()(r, c));
    o << "\njoints " << g.joints.size();
    for (const auto& [name, v] : g.joints) o << " " << q(name) << " " << hx(v);
    o << "\nfingers " << g.fingers.size() << "\n";
    for (const FingerContact& c : g.fingers) writeContact(o, c);
    o << "link_contacts " << g.link_contacts.size() << "\n";
    for (const FingerContact& c : g.link_contacts) writeContact(o, c);
    const GraspHolding& h = g.holding;
    o << "holding " << h.has_quality << " " << hx(h.epsilon_fine) << " " << hx(h.robustness) << " " << h.shaken << " "
      << h.shake_pass << " " << hx(h.shake_drift_mm) << " " << hx(h.shake_drift_deg) << "\n";
    writeMotion(o, g.motion);
  }
  const std::string body = o.str();
  return body + kCheck + std::to_string(p.grasps.size()) + " digest " + hex16(fnv1a64(body)) + "\n";
}

namespace {

// the seal first: the last line names the count and the digest of every byte before it.
// Returns the text before that line; count: the grasps it names
std::string checkPartSeal(const std::string& path, const std::string& text, std::uint64_t& count) {
  Reader seal(path, "");
  if (text.empty() || text.back() != '\n') seal.fail("no closing 'check' line (cut short?)");
  const std::size_t at = text.rfind('\n', text.size() - 2);
  const std::size_t start = at == std::string::npos ? 0 : at + 1;
  const std::string body = text.substr(0, start), last = text.substr(start);
  if (last.compare(0, std::char_traits<char>::length(kCheck), kCheck) != 0) seal.fail("no closing 'check' line (cut short?)");
  Reader tail(path, last.substr(std::char_traits<char>::length(kCheck)));
  count = tail.u64();
  tail.expect("digest");
  if (tail.word() != hex16(fnv1a64(body))) seal.fail("its bytes do not match its digest (cut short or edited)");
  return body;
}

// format, job, seed, shard, frames and seconds
void readPartHeader(Reader& r, GraspPart& p) {
  if (r.word() != kFormat) r.fail(std::string("expected the format line '") + kFormat + "'");
  r.expect("job");
  p.job_path = r.word();
  p.job_file = r.word();
  r.expect("job_digest");
  p.job_digest = r.word();
  r.expect("seed");
  p.seed = r.u64();
  r.expect("shard");
  p.shard = r.u64();
  p.shards = r.u64();
  if (p.shards < 1 || p.shard < 1 || p.shard > p.shards) r.fail("shard outside 1..N");
  r.expect("frames");
  p.frames = r.u64();
  r.expect("seconds");
  p.seconds = r.dbl();
  if (!(p.seconds >= 0 && p.seconds < 1e12)) r.fail("expected the shard's seconds as a number >= 0");
}

// the stage counts, histograms, times and per-finger counts
void readPartStats(Reader& r, PlannerStats& st) {
  r.expect("stats");
  if (r.u64() != statCounters().size()) r.fail("another set of stage counts (another graspgen version?)");
  for (const auto& [name, member] : statCounters()) {
    r.expect(name);
    st.*member = r.u64();
  }
  r.expect("placed");
  for (auto& v : st.placed_histogram) v = r.u64();
  r.expect("contacts");
  for (auto& v : st.contact_histogram) v = r.u64();
  r.expect("times");
  for (double PlannerStats::*t : kSeconds)
    if (!((st.*t = r.dbl()) >= 0 && st.*t < 1e12)) r.fail("expected the stage times as numbers >= 0");
  r.expect("fingers");
  st.fingers.resize(std::min<std::uint64_t>(r.u64(), 1000));
  for (FingerStats& f : st.fingers) {
    f.searched = r.u64();
    f.contact = r.u64();
    f.filtered = r.u64();
    f.at_rest = r.u64();
  }
}

// the optional motion line (graspMotionProblem checks its values with the grasp's)
void readPartMotion(Reader& r, GraspMotion& m) {
  r.expect("motion");
  m.planned = true;
  for (auto* posture : {&m.pregrasp, &m.squeeze}) {
    const std::uint64_t n = r.u64();
    for (std::uint64_t j = 0; j < n; ++j) {
      std::string name = r.word();
      posture->emplace_back(std::move(name), r.dbl());
    }
  }
  for (double* v : motionNumbers(m)) *v = r.dbl();
}

// the i-th grasp (0-based), held to the list reader's rules (a merge must not write what its
// reader refuses)
Grasp readPartGrasp(Reader& r, std::uint64_t i) {
  Grasp g;
  r.expect("grasp");
  g.frame_index = r.u64();
  g.rank = int(r.i64());
  g.contact_count = int(r.i64());
  g.curvature_quality = r.dbl();
  g.epsilon = r.dbl();
  for (int row = 0; row < 3; ++row)
    for (int c = 0; c < 4; ++c) g.X_OP.matrix()(row, c) = r.dbl();
  r.expect("joints");
  const std::uint64_t nj = r.u64();
  for (std::uint64_t j = 0; j < nj; ++j) {
    std::string name = r.word();
    g.joints.emplace_back(std::move(name), r.dbl());
  }
  r.expect("fingers");
  const std::uint64_t nf = r.u64();
  for (std::uint64_t j = 0; j < nf; ++j) g.fingers.push_back(r.contact());
  r.expect("link_contacts");
  const std::uint64_t nl = r.u64();
  for (std::uint64_t j = 0; j < nl; ++j) g.link_contacts.push_back(r.contact());
  r.expect("holding");
  GraspHolding& h = g.holding;
  h.has_quality = r.flag();
  h.epsilon_fine = r.dbl();
  h.robustness = r.dbl();
  h.shaken = r.flag();
  h.shake_pass = r.flag();
  h.shake_drift_mm = r.dbl();
  h.shake_drift_deg = r.dbl();
  if (r.peek() == "motion") readPartMotion(r, g.motion);
  if (const std::string problem = graspValueProblem(g); !problem.empty())
    r.fail("grasp " + std::to_string(i + 1) + " (frame " + std::to_string(g.frame_index) + "): " + problem);
  return g;
}

}  // namespace

GraspPart readGraspPart(const std::string& path) {
  const std::string text = readInputFile(path, "a part file", kMaxGraspListBytes);
  std::uint64_t count = 0;
  const std::string body = checkPartSeal(path, text, count);
  Reader r(path, body);
  GraspPart p;
  readPartHeader(r, p);
  readPartStats(r, p.stats);
  r.expect("grasps");
  if (r.u64() != count) r.fail("grasp count differs from the closing line");
  for (std::uint64_t i = 0; i < count; ++i) p.grasps.push_back(readPartGrasp(r, i));
  return p;
}

ShardReport runJobShard(const Job& job, std::uint64_t shard, std::uint64_t shards,
                        const std::function<void(std::uint64_t, std::uint64_t, std::uint64_t)>& progress) {
  const auto t0 = Clock::now();
  if (shards < 1 || shard < 1 || shard > shards)
    throw Error("", "--shard", "shard " + std::to_string(shard) + "/" + std::to_string(shards) + " is outside 1..N",
                "give K/N with 1 <= K <= N");
  ShardReport rep;
  if (job.list.target_grasps > 0)
    throw Error(job.path, "target_grasps", "target_grasps plans rounds that depend on the grasps found so far, which a shard cannot know",
                "run the job whole (no --shard), or leave target_grasps out and set surface_points");
  rep.part_path = (fs::path(job.run.out_dir) / (job.run.name + partSuffix(shard, shards))).string();
  {  // an unwritable folder fails before any heavy work
    std::error_code ec;
    fs::create_directories(job.run.out_dir, ec);
    if (ec || !fs::is_directory(job.run.out_dir))
      throw Error(job.run.out_dir, "", "cannot create the output folder: " + ec.message(), "choose a writable --out");
  }
  std::shared_ptr<const HandModel> hand = loadHand(job.run.hand_yaml);
  GraspPart& p = rep.part;
  p.job_path = job.path;
  p.job_file = fs::absolute(job.path).lexically_normal().string();
  p.seed = job.run.seed;
  p.shard = shard;
  p.shards = shards;
  // resume: a complete part of this very job is kept (anything else there is planned again). The
  // job digest needs the hand's digest only, so a kept part loads no object model or workspace.
  if (fs::exists(rep.part_path)) {
    try {
      p.job_digest = jobDigest(job, hand->digest);
      GraspPart old = readGraspPart(rep.part_path);
      if (old.job_digest == p.job_digest && old.shard == shard && old.shards == shards && old.seed == job.run.seed &&
          old.job_path == job.path) {
        rep.part = std::move(old);
        rep.skipped = true;
        rep.seconds_total = std::chrono::duration<double>(Clock::now() - t0).count();
        return rep;
      }
    } catch (const Error&) {
      // cut short or foreign: planned again below and replaced atomically (an input that cannot
      // be read fails below, as in a run without a part)
    }
  }
  const JobModels models = loadJobModels(job, std::move(hand));
  if (p.job_digest.empty()) p.job_digest = jobDigest(job, models.hand->digest);
  PlannerOptions po = plannerOptions(job, models);
  po.shard = shard - 1;
  po.shards = shards;
  po.progress = progress;
  PlannerResult res = planGrasps(*models.object, *models.hand, *models.workspace, po);
  computeJobQuality(job, models, res.grasps);  // the expensive part of the ranking, in parallel over shards
  p.frames = res.frames->size();
  p.seconds = res.seconds;
  p.stats = res.stats;
  p.grasps = std::move(res.grasps);
  writeFileAtomic(rep.part_path, graspPartText(p));
  rep.seconds_total = std::chrono::duration<double>(Clock::now() - t0).count();
  return rep;
}

JobReport mergeJobParts(const std::vector<std::string>& paths, const std::string& out_dir, int threads) {
  const auto t_start = Clock::now();
  if (paths.empty()) throw Error("", "parts", "no part file given", "give every part: graspgen merge OUT NAME.part-*-of-N");
  std::vector<GraspPart> parts;
  for (const auto& path : paths) parts.push_back(readGraspPart(path));
  const GraspPart& first = parts.front();
  std::map<std::uint64_t, std::size_t> seen;  // shard -> index into paths
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const GraspPart& p = parts[i];
    if (p.job_digest != first.job_digest || p.shards != first.shards || p.seed != first.seed || p.job_path != first.job_path)
      throw Error(paths[i], "job_digest",
                  "a part of another job than " + paths[0] + " (job " + p.job_path + ", digest " + p.job_digest + ", seed " +
                      std::to_string(p.seed) + ", " + std::to_string(p.shards) + " shards; versus " + first.job_path + ", " +
                      first.job_digest + ", seed " + std::to_string(first.seed) + ", " + std::to_string(first.shards) + " shards)",
                  "merge only the parts of one job, hand, seed and shard count");
    const auto [it, fresh] = seen.emplace(p.shard, i);
    if (!fresh)
      throw Error(paths[i], "shard", "shard " + std::to_string(p.shard) + "/" + std::to_string(p.shards) + " is given twice (also " +
                                         paths[it->second] + ")",
                  "give each shard once");
  }
  for (std::uint64_t k = 1; k <= first.shards; ++k)
    if (!seen.count(k))
      throw Error(paths[0], "shard", "shard " + std::to_string(k) + "/" + std::to_string(first.shards) + " of this job is missing",
                  "plan it (graspgen " + first.job_path + " --shard " + std::to_string(k) + "/" + std::to_string(first.shards) +
                      ") and give its part too");

  Job job = readJob(first.job_file);
  job.path = first.job_path;  // as the shards were given it (the lists' header records it)
  job.run.seed = first.seed;
  job.run.out_dir = fs::absolute(out_dir).lexically_normal().string();
  job.run.threads = threads;
  OutputSet outputs(job.run.out_dir, job.run.name, isJobOutputSuffix);
  JobReport r;
  r.models = loadJobModels(job);
  r.job_digest = jobDigest(job, r.models.hand->digest);
  if (r.job_digest != first.job_digest)
    throw Error(first.job_path, "", "the job or its inputs (hand files, object, parameters) changed since the parts were planned (digest " +
                                        r.job_digest + ", parts " + first.job_digest + ")",
                "plan every shard again");
  PlannerOptions po = plannerOptions(job, r.models);
  r.result.frames = makeFrameSampler(*r.models.object, *r.models.hand, *r.models.workspace, po);
  if (r.result.frames->size() != first.frames)
    throw Error(paths[0], "frames", "the parts cover " + std::to_string(first.frames) + " frames, the job has " +
                                        std::to_string(r.result.frames->size()),
                "plan every shard again");
  for (GraspPart& p : parts) {
    r.result.stats.add(p.stats);
    r.result.seconds += p.seconds;
    for (Grasp& g : p.grasps) {
      if (g.frame_index >= first.frames || (g.frame_index % p.shards) + 1 != p.shard)
        throw Error(paths[&p - parts.data()], "grasp", "frame " + std::to_string(g.frame_index) + " is not a frame of shard " +
                                                           std::to_string(p.shard) + "/" + std::to_string(p.shards),
                    "plan this shard again");
      if (const std::string problem = handProblem(*r.models.hand, g); !problem.empty())
        throw Error(paths[&p - parts.data()], "grasp of frame " + std::to_string(g.frame_index), problem + ": not a grasp of this job's hand",
                    "plan this shard again");
      r.result.grasps.push_back(std::move(g));
    }
  }
  orderPlannedGrasps(r.result.grasps);
  r.result.threads = threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
  finishJob(job, r, outputs, t_start);
  return r;
}

}  // namespace graspgen
