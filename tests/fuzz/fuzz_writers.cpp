// libFuzzer harness: the writers, by round trip. A grasp list (first byte bit 1 clear) or a shard
// part (set) is read as the reader harnesses do (closing line recomputed when bit 0 is set);
// when the reader accepts it, it is written (graspListYaml / graspPartText), read back and
// written again: the reader must accept what the writer wrote, and both texts must be equal,
// but for the palm quaternions of a YAML list: the reader keeps the palm pose as a rotation
// matrix, so quaternion -> matrix -> quaternion moves their last digits (up to ~3e-15 a pass):
// there the rotations must agree to 1e-12 (q and -q alike), and the closing line its count. The list's CSV (graspListCsv) must
// have as many fields in every row as in its header (RFC 4180 fields: a quoted field may hold
// commas). Any other difference is a finding.
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "fuzz_common.hpp"
#include "graspgen/job/job_part.hpp"
#include "graspgen/io/grasp_list.hpp"

namespace {

// fields per line of a CSV text (RFC 4180: "..." may hold commas, newlines and "")
std::vector<std::size_t> csvFieldCounts(const std::string& csv) {
  std::vector<std::size_t> counts;
  std::size_t fields = 1;
  bool quoted = false;
  for (std::size_t i = 0; i < csv.size(); ++i) {
    const char c = csv[i];
    if (quoted) {
      if (c == '"' && i + 1 < csv.size() && csv[i + 1] == '"') ++i;
      else if (c == '"') quoted = false;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      ++fields;
    } else if (c == '\n') {
      counts.push_back(fields);
      fields = 1;
    }
  }
  return counts;
}

// the four numbers of a '    palm_quaternion_wxyz: [w, x, y, z]' line, or false
bool quaternionLine(const std::string& line, double q[4]) {
  const std::string key = "    palm_quaternion_wxyz: [";
  if (line.compare(0, key.size(), key) != 0 || line.back() != ']') return false;
  const char* c = line.c_str() + key.size();
  for (int i = 0; i < 4; ++i) {
    char* end = nullptr;
    q[i] = std::strtod(c, &end);
    if (end == c || !std::isfinite(q[i])) return false;
    c = end;
    if (*c == ',' || *c == ' ') ++c;
    while (*c == ' ') ++c;
  }
  return *c == ']';
}

// the texts are equal line by line, palm quaternion lines up to the rotation they stand for
bool sameList(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  while (true) {
    const bool ga = bool(std::getline(sa, la)), gb = bool(std::getline(sb, lb));
    if (ga != gb) return false;
    if (!ga) return true;
    if (la == lb) continue;
    // the closing line: the same count (its digest follows the quaternions' digits)
    const std::size_t da = la.find(", digest: "), db = lb.find(", digest: ");
    if (la.compare(0, 8, "check: {") == 0 && da != std::string::npos && la.compare(0, da, lb, 0, db) == 0) continue;
    double p[4], q[4];
    if (!quaternionLine(la, p) || !quaternionLine(lb, q)) return false;
    double dot = 0, np = 0, nq = 0;
    for (int i = 0; i < 4; ++i) dot += p[i] * q[i], np += p[i] * p[i], nq += q[i] * q[i];
    if (std::fabs(std::fabs(dot) / std::sqrt(np * nq) - 1) > 1e-12) return false;
  }
}

template <typename Read, typename Write>
void roundTrip(const std::string& text, const char* name, bool exact, Read&& read, Write&& write) {
  const std::string p = fuzz::writeFile(name, text.data(), text.size());
  std::string first;
  try {
    first = write(read(p));
  } catch (const graspgen::Error& e) {
    if (e.kind() == graspgen::ErrorKind::BadInput) return;  // refused input: the reader harnesses' business
    fuzz::finding(std::string("internal error: ") + e.what());
  }
  const std::string q = fuzz::writeFile(std::string("again.") + name, first.data(), first.size());
  std::string second;
  try {
    second = write(read(q));
  } catch (const graspgen::Error& e) {
    fuzz::finding(std::string("the reader refuses what the writer wrote: ") + e.what());
  }
  if (exact ? second != first : !sameList(first, second))
    fuzz::finding("written, read back and written again, the text differs:\n" + first + "\n----\n" + second);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  if (data[0] & 2) {
    const std::string text = fuzz::sealedInput(data, size, "check grasps ", fuzz::resealPart);
    roundTrip(text, "list.part", true, [](const std::string& p) { return graspgen::readGraspPart(p); },
              [](const graspgen::GraspPart& part) { return graspgen::graspPartText(part); });
    return 0;
  }
  const std::string text = fuzz::sealedInput(data, size, "check: {grasps: ", fuzz::resealList);
  roundTrip(text, "list.yaml", false, [](const std::string& p) { return graspgen::readGraspList(p); },
            [](const graspgen::GraspList& list) {
              const std::string csv = graspgen::graspListCsv(list);
              const std::vector<std::size_t> counts = csvFieldCounts(csv);
              for (std::size_t r = 1; r < counts.size(); ++r)
                if (counts[r] != counts[0])
                  fuzz::finding("CSV row " + std::to_string(r) + " has " + std::to_string(counts[r]) + " fields, its header " +
                                std::to_string(counts[0]));
              return graspgen::graspListYaml(list);
            });
  return 0;
}
