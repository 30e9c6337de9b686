#include "graspgen/mesh/mesh_precheck.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "graspgen/core/error.hpp"

namespace graspgen {
namespace {

constexpr std::size_t kMaxHeaderBytes = 1 << 20;  // a PLY header longer than this is not a header
constexpr int kMaxPlyElements = 64, kMaxPlyProperties = 256;

[[noreturn]] void bad(const std::string& path, const std::string& where, const std::string& problem) {
  throw Error(path, where, problem, "re-export the mesh (the file is damaged or was cut short)");
}

// ---------------------------------------------------------------- PLY

enum class PlyType { I8, U8, I16, U16, I32, U32, F32, F64 };

bool plyType(const std::string& s, PlyType& t) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::I8},    {"int8", PlyType::I8},     {"uchar", PlyType::U8},    {"uint8", PlyType::U8},
      {"short", PlyType::I16},  {"int16", PlyType::I16},   {"ushort", PlyType::U16},  {"uint16", PlyType::U16},
      {"int", PlyType::I32},    {"int32", PlyType::I32},   {"uint", PlyType::U32},    {"uint32", PlyType::U32},
      {"float", PlyType::F32},  {"float32", PlyType::F32}, {"double", PlyType::F64},  {"float64", PlyType::F64}};
  for (const auto& [n, v] : names)
    if (s == n) { t = v; return true; }
  return false;
}
std::size_t plySize(PlyType t) {
  switch (t) {
    case PlyType::I8: case PlyType::U8: return 1;
    case PlyType::I16: case PlyType::U16: return 2;
    case PlyType::I32: case PlyType::U32: case PlyType::F32: return 4;
    case PlyType::F64: return 8;
  }
  return 1;
}
bool plyInteger(PlyType t) { return t != PlyType::F32 && t != PlyType::F64; }

struct PlyProperty {
  std::string name;
  bool list = false;
  PlyType count = PlyType::U8, value = PlyType::F32;
  bool index = false;  // a face or tristrip index list: checked against the vertex count
};
struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> props;
  int line = 0;
};

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> w;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t b = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > b) w.push_back(line.substr(b, i - b));
  }
  return w;
}

bool parseCount(const std::string& s, std::uint64_t& v) {
  if (s.empty() || s.size() > 19) return false;
  v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + std::uint64_t(c - '0');
  }
  return true;
}

// reads one binary value as a double (integers exactly up to 2^53)
double readBinary(const unsigned char* p, PlyType t, bool big) {
  unsigned char b[8];
  const std::size_t n = plySize(t);
  for (std::size_t k = 0; k < n; ++k) b[k] = big ? p[n - 1 - k] : p[k];  // this machine is little-endian
  switch (t) {
    case PlyType::I8: return double(static_cast<std::int8_t>(b[0]));
    case PlyType::U8: return double(b[0]);
    case PlyType::I16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
    case PlyType::U16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
    case PlyType::I32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
    case PlyType::U32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
    case PlyType::F32: { float v; std::memcpy(&v, b, 4); return v; }
    case PlyType::F64: { double v; std::memcpy(&v, b, 8); return v; }
  }
  return 0;
}

struct PlyHeader {
  std::string format;
  std::vector<PlyElement> elements;
  std::size_t body = 0;  // the offset of the first byte after end_header
};

// 'element NAME COUNT': a new element, within the limits
void addPlyElement(const std::string& path, const std::string& at, const std::string& line,
                   const std::vector<std::string>& w, int line_no, std::vector<PlyElement>& elements) {
  PlyElement el;
  if (w.size() != 3 || !parseCount(w[2], el.count))
    bad(path, at, "expected 'element NAME COUNT', got '" + line + "'");
  el.name = w[1];
  el.line = line_no;
  const std::uint64_t limit = el.name == "vertex" ? kMaxMeshVertices : kMaxMeshFaces;
  if (el.count > limit)
    throw Error(path, at, "expected at most " + std::to_string(limit) + " " + el.name + " entries, got " + w[2],
                "simplify the mesh (docs/robustness.md, 'Input limits')");
  if (elements.size() >= std::size_t(kMaxPlyElements)) bad(path, at, "too many elements in the header");
  for (const auto& o : elements)
    if (o.name == el.name) bad(path, at, "element '" + el.name + "' declared twice");
  elements.push_back(el);
}

// 'property TYPE NAME' or 'property list COUNT_TYPE VALUE_TYPE NAME' of the last element
void addPlyProperty(const std::string& path, const std::string& at, const std::string& line,
                    const std::vector<std::string>& w, std::vector<PlyElement>& elements) {
  if (elements.empty()) bad(path, at, "property before any element");
  PlyProperty p;
  if (w.size() == 5 && w[1] == "list") {
    p.list = true;
    if (!plyType(w[2], p.count) || !plyType(w[3], p.value) || !plyInteger(p.count))
      bad(path, at, "expected 'property list COUNT_TYPE VALUE_TYPE NAME' with an integer count type, got '" + line + "'");
    p.name = w[4];
  } else if (w.size() == 3) {
    if (!plyType(w[1], p.value)) bad(path, at, "unknown property type '" + w[1] + "'");
    p.name = w[2];
  } else {
    bad(path, at, "expected 'property TYPE NAME' or 'property list COUNT_TYPE VALUE_TYPE NAME', got '" + line + "'");
  }
  PlyElement& el = elements.back();
  p.index = (el.name == "face" || el.name == "tristrips") && (p.name == "vertex_indices" || p.name == "vertex_index");
  if (p.index && !plyInteger(p.value)) bad(path, at, "face indices must have an integer type");
  if (el.props.size() >= std::size_t(kMaxPlyProperties)) bad(path, at, "too many properties");
  el.props.push_back(p);
}

// header: lines up to end_header
PlyHeader readPlyHeader(const std::string& path, const std::string& s) {
  PlyHeader H;
  std::size_t& pos = H.body;
  int line_no = 0;
  bool ended = false;
  while (pos < s.size() && pos < kMaxHeaderBytes) {
    std::size_t e = s.find('\n', pos);
    if (e == std::string::npos) break;
    std::string line = s.substr(pos, e - pos);
    pos = e + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string at = "header line " + std::to_string(line_no);
    if (line.find('\0') != std::string::npos) bad(path, at, "expected a PLY header line, got binary data (no end_header)");
    const auto w = words(line);
    if (line_no == 1) {
      if (w.size() != 1 || w[0] != "ply") bad(path, at, "expected 'ply' on the first line");
      continue;
    }
    if (w.empty()) continue;
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") { ended = true; break; }
    if (w[0] == "format") {
      if (w.size() != 3 || (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        bad(path, at, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0', got '" + line + "'");
      if (!H.format.empty()) bad(path, at, "format given twice");
      H.format = w[1];
    } else if (w[0] == "element") {
      addPlyElement(path, at, line, w, line_no, H.elements);
    } else if (w[0] == "property") {
      addPlyProperty(path, at, line, w, H.elements);
    } else {
      bad(path, at, "expected a PLY header keyword (format, element, property, comment, end_header), got '" + w[0] + "'");
    }
  }
  if (!ended) bad(path, "header", "expected a PLY header ending with 'end_header', got none");
  if (H.format.empty()) bad(path, "header", "expected a 'format' line");
  for (const auto& el : H.elements)
    for (const auto& p : el.props)
      if (p.list && !p.index && el.name == "vertex") bad(path, "header line " + std::to_string(el.line), "list property in the vertex element");
  return H;
}

// reads the values of a PLY body in its format, refusing what the header does not promise
class PlyBodyReader {
 public:
  PlyBodyReader(const std::string& path, const std::string& s, const PlyHeader& H)
      : path_(path), ascii_(H.format == "ascii"), big_(H.format == "binary_big_endian"),
        c_(s.data() + H.body), end_(s.data() + s.size()) {}

  bool ascii() const { return ascii_; }

  double value(PlyType t, const std::string& where) {
    if (ascii_) return token(where);
    if (std::size_t(end_ - c_) < plySize(t)) bad(path_, where, "the file ends early (the header promises more)");
    const double v = readBinary(reinterpret_cast<const unsigned char*>(c_), t, big_);
    c_ += plySize(t);
    return v;
  }

  // a binary list's values passed over without reading
  void skip(PlyType t, std::uint64_t len, const std::string& where) {
    if (std::uint64_t(end_ - c_) / plySize(t) < len) bad(path_, where, "the file ends early (the header promises more)");
    c_ += len * plySize(t);
  }

 private:
  double token(const std::string& where) {
    while (c_ < end_ && std::isspace(static_cast<unsigned char>(*c_))) ++c_;
    if (c_ >= end_) bad(path_, where, "the file ends early (the header promises more)");
    const char* b = c_;
    while (c_ < end_ && !std::isspace(static_cast<unsigned char>(*c_))) ++c_;
    if (c_ - b > 64) bad(path_, where, "expected a number, got a long word");
    char buf[72];
    std::memcpy(buf, b, std::size_t(c_ - b));
    buf[c_ - b] = '\0';
    char* stop = nullptr;
    const double v = std::strtod(buf, &stop);
    if (stop == buf || *stop != '\0') bad(path_, where, std::string("expected a number, got '") + buf + "'");
    return v;
  }

  const std::string& path_;
  const bool ascii_, big_;
  const char* c_;
  const char* end_;
};

// the position of a value, built only when there is something to report
std::string plyWhere(const PlyElement& el, std::uint64_t i, const PlyProperty& p) {
  return el.name + " " + std::to_string(i) + ", property " + p.name;
}

// one list property of entry i: its length in range, face indices within the vertices
void checkPlyList(const std::string& path, PlyBodyReader& in, const PlyElement& el, std::uint64_t i,
                  const PlyProperty& p, std::uint64_t nv) {
  auto where = [&]() { return plyWhere(el, i, p); };
  const double n = in.value(p.count, where());
  if (!(n >= 0) || n != std::floor(n) || n > double(kMaxFaceCorners))
    bad(path, where(), "expected a list length in [0, " + std::to_string(kMaxFaceCorners) + "], got " + std::to_string(n));
  const auto len = static_cast<std::uint64_t>(n);
  if (!in.ascii() && !p.index) {
    in.skip(p.value, len, where());
    return;
  }
  for (std::uint64_t k = 0; k < len; ++k) {
    const double v = in.value(p.value, where());
    if (!p.index) continue;
    const double lo = el.name == "tristrips" ? -1.0 : 0.0;  // -1 separates strips
    if (!(v >= lo && v < double(nv)) || v != std::floor(v))
      bad(path, where(), "expected vertex indices in [0, " + std::to_string(nv) + "), got " + std::to_string(v));
  }
}

void checkPly(const std::string& path, const std::string& s) {
  const PlyHeader H = readPlyHeader(path, s);
  std::uint64_t nv = 0;
  for (const auto& el : H.elements)
    if (el.name == "vertex") nv = el.count;
  PlyBodyReader in(path, s, H);
  for (const auto& el : H.elements)
    for (std::uint64_t i = 0; i < el.count; ++i)
      for (const auto& p : el.props) {
        if (p.list) checkPlyList(path, in, el, i, p, nv);
        else in.value(p.value, plyWhere(el, i, p));
      }
}

// ---------------------------------------------------------------- OFF

bool offHeader(const std::string& w, bool& homogeneous, bool& dimension) {
  std::size_t i = 0;
  homogeneous = dimension = false;
  if (w.compare(i, 2, "ST") == 0) i += 2;
  if (i < w.size() && w[i] == 'C') ++i;
  if (i < w.size() && w[i] == 'N') ++i;
  if (i < w.size() && w[i] == '4') { homogeneous = true; ++i; }
  if (i < w.size() && w[i] == 'n') { dimension = true; ++i; }
  return w.compare(i, std::string::npos, "OFF") == 0;
}

bool isNumber(const std::string& w, double& v) {
  char* stop = nullptr;
  v = std::strtod(w.c_str(), &stop);
  return stop != w.c_str() && *stop == '\0';
}

void checkOff(const std::string& path, const std::string& s) {
  // data lines: comments (#...) removed, blank lines skipped
  std::size_t pos = 0;
  int line_no = 0;
  auto nextLine = [&](std::vector<std::string>& w) -> bool {
    while (pos < s.size()) {
      std::size_t e = s.find_first_of("\r\n", pos);
      if (e == std::string::npos) e = s.size();
      std::string line = s.substr(pos, e - pos);
      pos = e + 1;
      ++line_no;
      if (line.find('\0') != std::string::npos) bad(path, "line " + std::to_string(line_no), "expected text, got binary data (binary OFF is not supported)");
      const std::size_t hash = line.find('#');
      if (hash != std::string::npos) line.resize(hash);
      w = words(line);
      if (!w.empty()) return true;
    }
    return false;
  };
  std::vector<std::string> w;
  if (!nextLine(w)) bad(path, "", "expected an OFF file, got an empty file");
  bool homogeneous = false, dimension = false;
  std::size_t k = 0;  // next word of the header
  if (offHeader(w[0], homogeneous, dimension)) {
    k = 1;
    if (w.size() > 1 && w[1] == "BINARY") bad(path, "line 1", "binary OFF is not supported");
  } else {
    double v;
    if (!isNumber(w[0], v)) bad(path, "line 1", "expected an OFF header ([ST][C][N][4][n]OFF), got '" + w[0] + "'");
  }
  // the remaining header words (dimension, counts) may span lines
  std::vector<std::string> header(w.begin() + static_cast<long>(k), w.end());
  const std::size_t needed = dimension ? 3 : 2;  // [dim] vertices faces [edges]
  while (header.size() < needed) {
    if (!nextLine(w)) bad(path, "header", "expected the vertex and face counts, got the end of the file");
    header.insert(header.end(), w.begin(), w.end());
  }
  std::uint64_t dim = 3, nv = 0, nf = 0;
  std::size_t h = 0;
  if (dimension && (!parseCount(header[h++], dim) || dim < 1 || dim > 3))
    bad(path, "header", "expected a dimension of 1 to 3 after nOFF");
  if (!parseCount(header[h], nv) || !parseCount(header[h + 1], nf))
    bad(path, "header", "expected 'VERTICES FACES [EDGES]' as whole numbers, got '" + header[h] + " " + header[h + 1] + "'");
  if (nv > kMaxMeshVertices || nf > kMaxMeshFaces)
    throw Error(path, "header", "expected at most " + std::to_string(kMaxMeshVertices) + " vertices and " +
                                    std::to_string(kMaxMeshFaces) + " faces, got " + std::to_string(nv) + " and " + std::to_string(nf),
                "simplify the mesh (docs/robustness.md, 'Input limits')");
  if (header.size() > h + 3) bad(path, "header", "unexpected words after the counts");
  const std::size_t coords = std::size_t(dim) + (homogeneous ? 1 : 0);
  for (std::uint64_t i = 0; i < nv; ++i) {
    if (!nextLine(w)) bad(path, "vertex " + std::to_string(i), "expected " + std::to_string(nv) + " vertices, the file ends after " + std::to_string(i));
    if (w.size() < coords)
      bad(path, "line " + std::to_string(line_no), "expected " + std::to_string(coords) + " coordinates, got " + std::to_string(w.size()));
    for (std::size_t j = 0; j < coords; ++j) {
      double v;
      if (!isNumber(w[j], v)) bad(path, "line " + std::to_string(line_no), "expected a coordinate, got '" + w[j] + "'");
    }
  }
  for (std::uint64_t i = 0; i < nf; ++i) {
    if (!nextLine(w)) bad(path, "face " + std::to_string(i), "expected " + std::to_string(nf) + " faces, the file ends after " + std::to_string(i));
    const std::string at = "line " + std::to_string(line_no);
    std::uint64_t n = 0;
    if (!parseCount(w[0], n) || n < 1 || n > kMaxFaceCorners)
      bad(path, at, "expected a face corner count in [1, " + std::to_string(kMaxFaceCorners) + "], got '" + w[0] + "'");
    if (w.size() < n + 1) bad(path, at, "expected " + std::to_string(n) + " vertex indices, got " + std::to_string(w.size() - 1));
    for (std::uint64_t j = 1; j <= n; ++j) {
      std::uint64_t v = 0;
      if (!parseCount(w[j], v) || v >= nv)
        bad(path, at, "expected vertex indices in [0, " + std::to_string(nv) + "), got '" + w[j] + "'");
    }
  }
}

// ---------------------------------------------------------------- COLLADA

// assimp 5.2's COLLADA parser trusts the count of <float_array> and <int_array>: every array must
// carry a whole-number count equal to the values it holds
void checkCollada(const std::string& path, const std::string& s) {
  for (const char* tag : {"<float_array", "<int_array", "<Name_array", "<IDREF_array", "<bool_array"}) {
    for (std::size_t at = s.find(tag); at != std::string::npos; at = s.find(tag, at + 1)) {
      const std::size_t gt = s.find('>', at);
      if (gt == std::string::npos) bad(path, tag + 1, "unterminated element");
      const std::string head = s.substr(at, gt - at);
      const std::size_t c = head.find(" count=\"");
      std::uint64_t count = 0;
      const std::size_t q = c == std::string::npos ? std::string::npos : head.find('"', c + 8);
      if (q == std::string::npos || !parseCount(head.substr(c + 8, q - c - 8), count))
        bad(path, std::string(tag + 1), "expected a whole-number count attribute");
      std::uint64_t n = 0;
      if (head.back() != '/') {
        const std::size_t end = s.find("</", gt);
        if (end == std::string::npos) bad(path, std::string(tag + 1), "element never closed");
        n = words(s.substr(gt + 1, end - gt - 1)).size();
      }
      if (n != count)
        bad(path, std::string(tag + 1), "count " + std::to_string(count) + " but " + std::to_string(n) + " values");
    }
  }
}

}  // namespace

void precheckMeshFile(const std::string& path, const std::string& bytes) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (bytes.compare(0, 3, "ply") == 0 && bytes.size() > 3 && (bytes[3] == '\n' || bytes[3] == '\r')) {
    checkPly(path, bytes);
    return;
  }
  if (ext == ".ply") bad(path, "line 1", "expected a PLY file starting with 'ply'");
  // assimp takes a file for OFF by its extension or by an 'OFF' token in the first bytes
  std::size_t b = bytes.find_first_not_of(" \t\r\n");
  std::string first;
  if (b != std::string::npos) first = bytes.substr(b, std::min<std::size_t>(bytes.find_first_of(" \t\r\n#", b) - b, 16));
  bool h4 = false, hn = false;
  if (ext == ".off" || offHeader(first, h4, hn)) checkOff(path, bytes);
  if (ext == ".dae" || bytes.find("<COLLADA") != std::string::npos) checkCollada(path, bytes);
}

}  // namespace graspgen
