#include "graspgen/job/job_file.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "graspgen/core/error.hpp"
#include "graspgen/io/number_format.hpp"
#include "graspgen/io/yaml_reader.hpp"
#include "graspgen/physics/shake_options.hpp"

namespace graspgen {
namespace {

namespace fs = std::filesystem;

std::string resolve(const std::string& job_path, const std::string& p) {
  if (p.empty()) return p;
  fs::path q(p);
  if (q.is_relative()) q = fs::absolute(job_path).parent_path() / q;
  return q.lexically_normal().string();
}

std::string defaultCacheDir() {
  if (const char* x = std::getenv("GRASPGEN_CACHE")) return x;
  if (const char* x = std::getenv("XDG_CACHE_HOME")) return std::string(x) + "/graspgen";
  if (const char* h = std::getenv("HOME")) return std::string(h) + "/.cache/graspgen";
  return {};
}

template <class... F>
struct Overload : F... {
  using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;

// the value of mode key in m: one of the names of values (written by name())
template <class E, class Name>
E readMode(YamlMap& m, const std::string& key, E fallback, std::initializer_list<E> values, Name name) {
  std::vector<std::string> names;
  for (E v : values) names.push_back(name(v));
  const std::string got = m.choice(key, name(fallback), names);
  for (E v : values)
    if (got == name(v)) return v;
  return fallback;
}

OutputFormats readFormats(YamlMap& m, const std::string& key, const OutputFormats& fallback) {
  std::vector<std::string> defaults;
  if (fallback.csv) defaults.push_back("csv");
  if (fallback.yaml) defaults.push_back("yaml");
  OutputFormats f{false, false};
  for (const auto& name : m.textList(key, defaults)) {
    if (name == "csv") f.csv = true;
    else if (name == "yaml") f.yaml = true;
    else throw Error(m.file(), m.where(key), "unknown format '" + name + "'", "use csv and/or yaml");
  }
  return f;
}

// reads the key of row k from m (its value stays the default when absent)
void readKey(YamlMap& m, const std::string& key, const JobKey& k, Job& j) {
  const auto count = [&](long long v) { return m.integer(key, v, (long long)k.lo, (long long)k.hi); };
  std::visit(Overload{[&](double* v) {
                        if (k.unit != KeyUnit::Degrees) *v = m.number(key, *v, k.lo, k.hi);
                        else *v = m.number(key, *v * 180.0 / M_PI, k.lo, k.hi) * M_PI / 180.0;
                      },
                      [&](int* v) { *v = int(count(*v)); }, [&](long long* v) { *v = count(*v); },
                      [&](std::uint64_t* v) { *v = std::uint64_t(count((long long)*v)); },
                      [&](bool* v) { *v = m.boolean(key, *v); },
                      [&](std::vector<double>* v) { *v = m.numberList(key, *v, k.lo, k.hi); },
                      [&](std::string* v) {
                        if (k.unit == KeyUnit::RequiredPath) *v = resolve(j.path, m.requiredText(key));
                        else if (k.unit == KeyUnit::Path) *v = resolve(j.path, m.text(key, *v));
                        else *v = m.text(key, *v);
                      },
                      [&](FrameKind* v) { *v = readMode(m, key, *v, {FrameKind::Surface, FrameKind::Grid}, frameKindName); },
                      [&](ContactKind* v) {
                        *v = readMode(m, key, *v, {ContactKind::Fingertips, ContactKind::Links, ContactKind::Pads}, contactKindName);
                      },
                      [&](Ranking* v) { *v = readMode(m, key, *v, {Ranking::Paper, Ranking::Robust, Ranking::Holding}, rankingName); },
                      [&](OutputFormats* v) { *v = readFormats(m, key, *v); }},
             k.member(j));
}

// a key given where it does not apply (positions with surface frames, ...)
void checkScope(YamlMap& m, const JobKey& k, const Job& j) {
  if (!m.has(k.key)) return;
  const bool grid = j.planner.frames == FrameKind::Grid;
  if (k.scope == KeyScope::GridFrames && !grid)
    throw Error(j.path, m.where(k.key), std::string("'") + k.key + "' sets the grid, but frames is 'surface'",
                "add 'frames: grid', or set surface_points and rolls instead");
  if ((k.scope == KeyScope::SurfaceFrames || k.scope == KeyScope::SurfaceFingertips) && grid)
    throw Error(j.path, m.where(k.key), std::string("'") + k.key + "' sets surface frames, but frames is 'grid'",
                "remove it, or write 'frames: surface'");
}

// the checks across keys: a scale and a target size, the frame budgets, the smallest step
void checkJob(YamlMap& m, const Job& j) {
  const RunOptions& r = j.run;
  const PlannerOptions& p = j.planner;
  if (m.has("object_scale") && !(r.object_scale > 0))  // 0 is not "the descriptor's scale"
    throw Error(j.path, m.where("object_scale"), "expected a scale > 0, got " + formatDouble(r.object_scale),
                "write e.g. object_scale: 0.001, or leave the key out");
  if (r.object_scale > 0 && r.object_target_size > 0)
    throw Error(j.path, m.where("object_target_size"), "both object_scale and object_target_size are given", "keep one of them");
  const double grid = double(p.positions) * double(p.orientations);
  if (grid > double(kMaxFrames))
    throw Error(j.path, m.where("orientations"), "expected positions x orientations of at most " + std::to_string(kMaxFrames) + " frames, got " +
                                                     std::to_string(p.positions) + " x " + std::to_string(p.orientations) + " = " + formatDouble(grid),
                "ask for fewer positions or orientations (docs/robustness.md, 'Input limits')");
  if (double(p.surface.points) * p.surface.rolls * double(p.surface.standoffs.size()) > double(kMaxFrames))
    throw Error(j.path, m.where("surface_points"), "expected surface_points x rolls x standoffs of at most " + std::to_string(kMaxFrames) + " frames",
                "ask for fewer surface points or rolls (docs/robustness.md, 'Input limits')");
  if (j.list.min_load_capacity > 0 && j.list.ranking != Ranking::Holding)
    throw Error(j.path, m.where("min_load_capacity"), "min_load_capacity needs the load capacity, which only ranking: holding measures",
                "add 'ranking: holding', or leave min_load_capacity out");
  if (j.list.target_grasps > 0 && j.list.shake && j.list.shake_candidates > 0)
    throw Error(j.path, m.where("target_grasps"), "target_grasps counts the grasps that held, but shake.candidates shakes only the best " +
                                                      std::to_string(j.list.shake_candidates),
                "set shake.candidates: 0 (every candidate is shaken), or leave target_grasps out");
  if (j.list.max_frames > 0 && double(j.list.max_frames) > double(kMaxFrames))
    throw Error(j.path, m.where("max_frames"), "expected max_frames of at most " + std::to_string(kMaxFrames),
                "ask for fewer frames (docs/robustness.md, 'Input limits')");
  if (m.has("sample_step") && j.object.sample_step < 1e-4)
    throw Error(j.path, m.where("sample_step"), "expected a sample step of at least 0.1 mm", "use e.g. 0.0065 (half the fingertip radius)");
}

// the parameters that shape the list, as the header records them
void recordParameters(Job& j) {
  for (const JobKey& k : jobKeys())
    if (k.header && jobKeyApplies(k, j)) j.parameters.emplace_back(k.key, jobKeyText(k, j));
}

// shake.preset: the preset's values, then the shake keys given in the file over them
void applyPreset(YamlMap& shake, Job& j) {
  const std::string name = j.shake.preset;
  if (name == "graspgen") return;
  std::string names;
  bool known = false;
  for (const std::string& n : shakePresetNames()) {
    names += (names.empty() ? "" : " or ") + n;
    known |= n == name;
  }
  if (!known) throw Error(j.path, shake.where("preset"), "unknown shake preset '" + name + "'", "use " + names);
  Job given = j;
  applyShakePreset(j.shake, name, j.path);
  for (const JobKey& k : jobKeys()) {
    const std::string key = k.key;
    if (key.rfind("shake.", 0) != 0 || !shake.has(key.substr(6))) continue;
    std::visit([&](auto* to) { *to = *std::get<decltype(to)>(k.member(given)); }, k.member(j));
  }
}

Job readJobMap(YamlMap top, const std::string& path) {
  Job j;
  j.path = path;
  std::map<std::string, YamlMap> sections;  // "shake", "output": opened at their first key
  for (const JobKey& k : jobKeys()) {
    const std::string key = k.key;
    const std::size_t dot = key.find('.');
    if (dot == std::string::npos) {
      readKey(top, key, k, j);
      continue;
    }
    const std::string section = key.substr(0, dot);
    auto it = sections.find(section);
    if (it == sections.end()) it = sections.emplace(section, top.map(section)).first;
    readKey(it->second, key.substr(dot + 1), k, j);
  }
  applyPreset(sections.at("shake"), j);
  for (const JobKey& k : jobKeys()) checkScope(top, k, j);
  checkJob(top, j);
  // contacts: pads: a gripper's grasp is its two pads; the torsional friction stays derived unless given
  if (j.planner.contacts == ContactKind::Pads && !top.has("min_contacts")) j.planner.min_contacts = kPadMinContacts;
  YamlMap& out = sections.at("output");
  if (!out.has("name")) j.run.name = fs::path(path).stem().string();
  checkOutputName(j.run.name, path, out.where("name"));
  if (!top.has("cache_dir")) j.workspace.cache_dir = defaultCacheDir();
  for (const auto& [name, section] : sections) section.rejectUnknown();
  top.rejectUnknown();
  recordParameters(j);
  return j;
}

}  // namespace

Job readJob(const std::string& path) { return readJobMap(YamlMap::load(path), path); }

Job readJobText(const std::string& text, const std::string& path) { return readJobMap(YamlMap::parse(text, path), path); }

}  // namespace graspgen
