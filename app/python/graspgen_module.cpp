// graspgen._graspgen: the library for Python (python/graspgen/__init__.py re-exports it). A thin
// layer over the library's own entry points (readJob, runJob, readGraspList, graspListYaml,
// runSelection), so a Python run gives the CLI's bytes and the CLI's messages. Arrays are numpy
// copies; the GIL is released while planning and selecting (the library's worker threads never
// call back into Python), and Ctrl-C stops a plan or a selection (interruptible below).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "graspgen/core/atomic_file.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/core/input_file.hpp"
#include "graspgen/job/job_runner.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/io/grasp_list.hpp"
#include "graspgen/job/job_file.hpp"
#include "graspgen/io/number_format.hpp"
#include "graspgen/mesh/object_model.hpp"
#include "graspgen/select/select_run.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace graspgen;

namespace {

constexpr const char* kKeywordJob = "Job(keyword arguments)";

// graspgen.InputError / graspgen.InternalError (classes made in __init__.py); never freed, as the
// translator may run until the interpreter ends
py::object* g_input_error = nullptr;
py::object* g_internal_error = nullptr;

void translateError(const Error& e) {
  py::object* type = e.kind() == ErrorKind::BadInput ? g_input_error : g_internal_error;
  if (!type) {
    PyErr_SetString(PyExc_RuntimeError, e.what());
    return;
  }
  py::object inst = (*type)(e.what());
  inst.attr("file") = e.file();
  inst.attr("where") = e.where();
  inst.attr("problem") = e.problem();
  inst.attr("fix") = e.fix();
  PyErr_SetObject(type->ptr(), inst.ptr());
}

// f(cancel) on a worker thread, the GIL released. Python runs signal handlers only in the main
// thread and only when it holds the GIL, so the calling thread takes the GIL every 50 ms and runs
// them: when one raises (KeyboardInterrupt on Ctrl-C) the library's cancel flag is set, the worker
// stops within a frame, grasp or base (throwing Cancelled, outputs left as they were) and the
// Python exception is raised here. Called from another Python thread, the check is a no-op.
template <typename F>
auto interruptible(F f) -> decltype(f(static_cast<const std::atomic<bool>*>(nullptr))) {
  std::atomic<bool> cancel{false};
  auto result = std::async(std::launch::async, [&] { return f(&cancel); });
  for (;;) {
    {
      py::gil_scoped_release nogil;
      if (result.wait_for(std::chrono::milliseconds(50)) == std::future_status::ready) break;
    }
    if (PyErr_CheckSignals() != 0) {
      cancel = true;
      {
        py::gil_scoped_release nogil;
        result.wait();  // its Cancelled (or a result that came first) is dropped for the signal's exception
      }
      throw py::error_already_set();
    }
  }
  return result.get();
}

// ---- jobs -------------------------------------------------------------------------------------

// a keyword value as YAML: numbers keep 17 digits, paths become text, dicts maps, lists sequences
YAML::Node toYaml(py::handle v, const std::string& key) {
  if (py::isinstance<py::bool_>(v)) return YAML::Node(v.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(v)) return YAML::Node(py::str(v).cast<std::string>());
  if (py::isinstance<py::float_>(v)) return YAML::Node(formatDouble(v.cast<double>()));
  if (py::isinstance<py::str>(v)) return YAML::Node(v.cast<std::string>());
  if (py::hasattr(v, "__fspath__")) return YAML::Node(py::str(v.attr("__fspath__")()).cast<std::string>());
  if (py::isinstance<py::dict>(v)) {
    YAML::Node m(YAML::NodeType::Map);
    for (auto kv : v.cast<py::dict>()) {
      const std::string k = py::str(kv.first).cast<std::string>();
      m[k] = toYaml(kv.second, key + "." + k);
    }
    return m;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v) || py::isinstance<py::array>(v)) {
    YAML::Node s(YAML::NodeType::Sequence);
    for (auto x : py::iterable(v.cast<py::object>())) s.push_back(toYaml(x, key));
    return s;
  }
  if (py::hasattr(v, "__index__")) return YAML::Node(py::str(v.attr("__index__")()).cast<std::string>());  // numpy integers
  if (py::hasattr(v, "__float__")) return YAML::Node(formatDouble(v.cast<double>()));                    // numpy floats
  throw Error(kKeywordJob, "key '" + key + "'",
              "expected a number, text, bool, path, list or dict, got a " + py::str(py::type::of(v).attr("__name__")).cast<std::string>(),
              "pass a value as it would be written in a job file");
}

// the overrides merged into the file's map: a dict value merges into a map key by key (output,
// shake), anything else replaces the key
void merge(YAML::Node into, const YAML::Node& over) {
  for (const auto& kv : over) {
    const std::string k = kv.first.Scalar();
    if (kv.second.IsMap() && into[k] && into[k].IsMap()) merge(into[k], kv.second);
    else into[k] = kv.second;
  }
}

std::string emit(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return std::string(e.c_str()) + "\n";
}

// a Job with where it came from, so replace() re-reads it with the same checks
struct PyJob {
  Job job;
  std::string source;       // the job file ("" for a keyword job)
  YAML::Node overrides;     // keyword values (map), applied on top of the file
};

PyJob makeJob(const std::string& path, const py::dict& kwargs, const YAML::Node& earlier) {
  PyJob pj;
  pj.source = path;
  pj.overrides = YAML::Clone(earlier);
  if (!pj.overrides.IsMap()) pj.overrides = YAML::Node(YAML::NodeType::Map);
  for (auto kv : kwargs) {
    const std::string k = py::str(kv.first).cast<std::string>();
    YAML::Node v = toYaml(kv.second, k);
    YAML::Node one(YAML::NodeType::Map);
    one[k] = v;
    merge(pj.overrides, one);
  }
  if (!path.empty()) {
    // the file alone first: its own mistakes get the CLI's message and line (readJob reads the
    // same text the same way); read once, it is then merged with the overrides
    const std::string text = readInputFile(path, "a YAML file", kMaxYamlBytes);
    pj.job = readJobText(text, path);
    if (pj.overrides.size() == 0) return pj;
    YAML::Node root = YAML::Load(text);
    merge(root, pj.overrides);
    pj.job = readJobText(emit(root), path);
    return pj;
  }
  YAML::Node root = YAML::Clone(pj.overrides);
  // the CLI names outputs after the job file; a keyword job after its object and hand
  if (!(root["output"] && root["output"]["name"]) && root["object"] && root["object"].IsScalar() && root["hand"] &&
      root["hand"].IsScalar()) {
    const std::string name = fs::path(root["object"].Scalar()).stem().string() + "_" +
                             fs::path(root["hand"].Scalar()).parent_path().filename().string();
    if (!root["output"] || root["output"].IsMap()) root["output"]["name"] = name;
  }
  pj.job = readJobText(emit(root), kKeywordJob);
  return pj;
}

// the library's (name, value) lists (parameters, joints) as dicts, in their order
template <typename V>
py::dict byName(const std::vector<std::pair<std::string, V>>& kv) {
  py::dict d;
  for (const auto& [k, v] : kv) d[py::str(k)] = v;
  return d;
}

// ---- grasp lists ------------------------------------------------------------------------------

struct PyList {
  std::shared_ptr<const GraspList> list;
  py::object summary = py::none();  // run summary (JSON text) of plan(), else None
};
struct PyGrasp {
  std::shared_ptr<const GraspList> list;
  size_t i = 0;
  const Grasp& g() const { return list->grasps[i]; }
};

Eigen::Matrix4d poseMatrix(const Pose& X) { return X.matrix(); }
Eigen::Vector4d quatWxyz(const Pose& X) {
  const Quat q(X.rotation());  // as the list writes it (grasp_list.cpp)
  return {q.w(), q.x(), q.y(), q.z()};
}

template <typename F>
py::array_t<double> column(const GraspList& l, F f) {
  py::array_t<double> a(py::ssize_t(l.grasps.size()));
  auto r = a.mutable_unchecked<1>();
  for (size_t i = 0; i < l.grasps.size(); ++i) r(py::ssize_t(i)) = f(l.grasps[i]);
  return a;
}
template <int N, typename F>
py::array_t<double> rows(const GraspList& l, F f) {
  py::array_t<double> a({py::ssize_t(l.grasps.size()), py::ssize_t(N)});
  auto r = a.mutable_unchecked<2>();
  for (size_t i = 0; i < l.grasps.size(); ++i) {
    const Eigen::Matrix<double, N, 1> v = f(l.grasps[i]);
    for (int k = 0; k < N; ++k) r(py::ssize_t(i), k) = v[k];
  }
  return a;
}

std::vector<std::string> jointNames(const GraspList& l) {
  std::vector<std::string> n;
  if (!l.grasps.empty())
    for (const auto& j : l.grasps.front().joints) n.push_back(j.first);
  return n;
}

py::dict contactDict(const FingerContact& f) {
  py::dict d;
  d["finger"] = f.finger;
  d["status"] = contactStatusName(f.status);
  d["in_contact"] = f.in_contact;
  d["link"] = f.link;
  d["position"] = Eigen::Vector3d(f.p_O);
  d["normal"] = Eigen::Vector3d(f.n_O);
  d["triangle"] = f.triangle;
  d["curvature_score"] = f.curvature_score;
  return d;
}

// contact points (or normals) of the fingers and links in contact, K x 3
py::array_t<double> contactArray(const Grasp& g, bool normals) {
  std::vector<const FingerContact*> c;
  for (const auto& f : g.fingers) if (f.in_contact) c.push_back(&f);
  for (const auto& f : g.link_contacts) if (f.in_contact) c.push_back(&f);
  py::array_t<double> a({py::ssize_t(c.size()), py::ssize_t(3)});
  auto r = a.mutable_unchecked<2>();
  for (size_t i = 0; i < c.size(); ++i)
    for (int k = 0; k < 3; ++k) r(py::ssize_t(i), k) = normals ? c[i]->n_O[k] : c[i]->p_O[k];
  return a;
}

py::dict headerDict(const GraspListHeader& h) {
  py::dict d;
  d["format"] = h.format;
  d["program_version"] = h.program_version;
  d["job"] = h.job;
  d["hand_name"] = h.hand_name;
  d["hand_yaml"] = h.hand_yaml;
  d["hand_urdf"] = h.hand_urdf;
  d["hand_digest"] = h.hand_digest;
  d["object_mesh"] = h.object_mesh;
  d["object_scale"] = h.object_scale;
  d["seed"] = h.seed;
  d["parameters"] = byName(h.parameters);
  return d;
}

// ---- models -----------------------------------------------------------------------------------

struct PyHand { std::shared_ptr<const HandModel> m; };
struct PyObjectModel { std::shared_ptr<const ObjectModel> m; };

// actuated values from joint values by name (movable joints; actuated ones are read, the rest
// follow) or from an array of the actuated values
VecX handQ(const HandModel& h, py::object joints) {
  if (joints.is_none()) return h.q_rest;
  if (py::isinstance<py::dict>(joints)) {
    VecX q = h.q_rest;
    for (auto kv : joints.cast<py::dict>()) {
      const std::string name = py::str(kv.first).cast<std::string>();
      const int j = h.jointIndex(name);
      if (j < 0) throw Error(h.yaml_path, "joint '" + name + "'", "the hand has no joint of that name", "use hand.joint_names");
      if (h.joints[size_t(j)].actuated >= 0) q[h.joints[size_t(j)].actuated] = kv.second.cast<double>();
    }
    return q;
  }
  const VecX q = joints.cast<VecX>();
  if (q.size() != h.nq())
    throw Error(h.yaml_path, "joints", "expected " + std::to_string(h.nq()) + " actuated joint values, got " + std::to_string(q.size()),
                "pass hand.nq values in the order of hand.joint_names, or a dict by name");
  return q;
}

// N x 3 points, M x 3 vertex indices
py::array_t<double> points(const std::vector<Vec3>& p) {
  py::array_t<double> a({py::ssize_t(p.size()), py::ssize_t(3)});
  auto r = a.mutable_unchecked<2>();
  for (size_t i = 0; i < p.size(); ++i) for (int k = 0; k < 3; ++k) r(py::ssize_t(i), k) = p[i][k];
  return a;
}
py::array_t<int> triangles(const std::vector<std::array<int, 3>>& t) {
  py::array_t<int> a({py::ssize_t(t.size()), py::ssize_t(3)});
  auto r = a.mutable_unchecked<2>();
  for (size_t i = 0; i < t.size(); ++i) for (int k = 0; k < 3; ++k) r(py::ssize_t(i), k) = t[i][size_t(k)];
  return a;
}

// every link shape posed at q, one mesh in the palm frame (vertices, triangles)
py::tuple handMesh(const HandModel& h, const VecX& q) {
  HandData d = makeHandData(h);
  forwardKinematics(h, d, q);
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> t;
  for (size_t l = 0; l < h.links.size(); ++l)
    for (const LinkShape& s : h.links[l].shapes) {
      const Pose X = d.X_PL[l] * s.X_LS;
      const int base = int(v.size());
      for (const Vec3& p : s.mesh.vertices) v.push_back(X * p);
      for (const auto& tri : s.mesh.triangles) t.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
    }
  return py::make_tuple(points(v), triangles(t));
}

}  // namespace

PYBIND11_MODULE(_graspgen, m) {
  m.doc() = "graspgen: dense, ranked grasp lists for multi-fingered hands (Saut & Sidobre 2012)";
  m.attr("__version__") = GRASPGEN_VERSION;
  m.def("_set_error_types", [](py::object input, py::object internal) {
    g_input_error = new py::object(std::move(input));
    g_internal_error = new py::object(std::move(internal));
  });
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      translateError(e);
    }
  });

  // ---- Job
  py::class_<PyJob>(m, "Job", "A graspgen job: Job('job.yaml', **overrides) or Job(hand=..., object=..., ...) with the "
                              "job file's keys (README, 'The job file'); checked as the CLI checks a job file.")
      .def(py::init([](py::object path, py::kwargs kw) {
             std::string p;
             if (!path.is_none()) p = py::str(py::hasattr(path, "__fspath__") ? path.attr("__fspath__")() : path).cast<std::string>();
             return makeJob(p, kw, YAML::Node(YAML::NodeType::Map));
           }),
           py::arg("path") = py::none())
      .def("replace", [](const PyJob& j, py::kwargs kw) { return makeJob(j.source, kw, j.overrides); },
           "a copy with some keys changed, e.g. job.replace(threads=2, output={'dir': 'out2'})")
      .def_property_readonly("path", [](const PyJob& j) { return j.job.path; })
      .def_property_readonly("hand", [](const PyJob& j) { return j.job.run.hand_yaml; })
      .def_property_readonly("object", [](const PyJob& j) { return j.job.run.object; })
      .def_property_readonly("seed", [](const PyJob& j) { return j.job.run.seed; })
      .def_property_readonly("threads", [](const PyJob& j) { return j.job.run.threads; })
      .def_property_readonly("output_dir", [](const PyJob& j) { return j.job.run.out_dir; })
      .def_property_readonly("name", [](const PyJob& j) { return j.job.run.name; })
      .def_property_readonly("cache_dir", [](const PyJob& j) { return j.job.workspace.cache_dir; })
      .def_property_readonly("parameters", [](const PyJob& j) { return byName(j.job.parameters); },
                             "the parameters as the list header records them")
      .def("__repr__", [](const PyJob& j) { return "<graspgen.Job " + j.job.path + " (" + j.job.run.name + ")>"; });

  // ---- plan: runJob; out_dir given: every output goes there and none but the summary is written
  m.def("_plan", [](const PyJob& pj, py::object scratch_dir) {
        Job j = pj.job;
        if (!scratch_dir.is_none()) {
          j.run.out_dir = py::str(scratch_dir).cast<std::string>();
          j.run.formats = OutputFormats{false, false};
          j.run.scene_exports = 0;
        }
        JobReport r = interruptible([&](const std::atomic<bool>* cancel) { return runJob(j, {}, cancel); });
        PyList l;
        l.summary = py::str(runSummaryJson(j, r));
        l.list = std::make_shared<const GraspList>(std::move(r.list));
        py::list outputs;
        if (scratch_dir.is_none()) for (const auto& o : r.outputs) outputs.append(o);
        return py::make_tuple(l, outputs);
      });

  // ---- grasp lists
  py::class_<PyGrasp>(m, "Grasp", "One grasp of a list: palm pose in the object frame, hand joints, contacts, quality.")
      .def_property_readonly("rank", [](const PyGrasp& g) { return g.g().rank; })
      .def_property_readonly("frame", [](const PyGrasp& g) { return g.g().frame_index; })
      .def_property_readonly("pose", [](const PyGrasp& g) { return poseMatrix(g.g().X_OP); },
                             "4x4 palm pose in the object frame (m)")
      .def_property_readonly("position", [](const PyGrasp& g) { return Eigen::Vector3d(g.g().X_OP.translation()); })
      .def_property_readonly("quaternion", [](const PyGrasp& g) { return quatWxyz(g.g().X_OP); }, "palm orientation (w, x, y, z)")
      .def_property_readonly("contact_count", [](const PyGrasp& g) { return g.g().contact_count; })
      .def_property_readonly("epsilon", [](const PyGrasp& g) { return g.g().epsilon; })
      .def_property_readonly("curvature_quality", [](const PyGrasp& g) { return g.g().curvature_quality; })
      .def_property_readonly("quality", [](const PyGrasp& g) {
        const auto& h = g.g().holding;
        py::dict d;
        d["epsilon"] = g.g().epsilon;
        d["curvature_quality"] = g.g().curvature_quality;
        if (h.has_quality) { d["epsilon_fine"] = h.epsilon_fine; d["robustness"] = h.robustness; }
        if (h.shaken) { d["shake_pass"] = h.shake_pass; d["shake_drift_mm"] = h.shake_drift_mm; d["shake_drift_deg"] = h.shake_drift_deg; }
        return d;
      }, "every quality measure the list carries")
      .def_property_readonly("joints", [](const PyGrasp& g) { return byName(g.g().joints); }, "every movable hand joint by URDF name (rad or m)")
      .def_property_readonly("joint_values", [](const PyGrasp& g) {
        VecX v(Eigen::Index(g.g().joints.size()));
        for (size_t i = 0; i < g.g().joints.size(); ++i) v[Eigen::Index(i)] = g.g().joints[i].second;
        return v;
      })
      .def_property_readonly("contact_points", [](const PyGrasp& g) { return contactArray(g.g(), false); },
                             "K x 3 contact points (object frame, m) of the fingers and links in contact")
      .def_property_readonly("contact_normals", [](const PyGrasp& g) { return contactArray(g.g(), true); },
                             "K x 3 outward surface normals at the contact points")
      .def_property_readonly("fingers", [](const PyGrasp& g) {
        py::list l;
        for (const auto& f : g.g().fingers) l.append(contactDict(f));
        return l;
      }, "per finger (thumb first): finger, status, in_contact, link, position, normal, triangle, curvature_score")
      .def_property_readonly("link_contacts", [](const PyGrasp& g) {
        py::list l;
        for (const auto& f : g.g().link_contacts) l.append(contactDict(f));
        return l;
      })
      .def("__repr__", [](const PyGrasp& g) {
        return "<graspgen.Grasp rank " + std::to_string(g.g().rank) + ", " + std::to_string(g.g().contact_count) +
               " contacts, epsilon " + formatDouble(g.g().epsilon) + ">";
      });

  py::class_<PyList>(m, "GraspList", "A ranked grasp list (best first). Columns over all grasps are numpy arrays.", py::dynamic_attr())
      .def("__len__", [](const PyList& l) { return l.list->grasps.size(); })
      .def("__getitem__", [](const PyList& l, py::ssize_t i) {
        const auto n = py::ssize_t(l.list->grasps.size());
        if (i < 0) i += n;
        if (i < 0 || i >= n) throw py::index_error("grasp index out of range");
        return PyGrasp{l.list, size_t(i)};
      })
      .def("__getitem__", [](const PyList& l, py::slice s) {
        size_t start = 0, stop = 0, step = 0, len = 0;
        if (!s.compute(l.list->grasps.size(), &start, &stop, &step, &len)) throw py::error_already_set();
        auto out = std::make_shared<GraspList>();
        out->header = l.list->header;
        for (size_t k = 0; k < len; ++k) out->grasps.push_back(l.list->grasps[start + k * step]);
        PyList r;
        r.list = out;
        return r;
      }, "the grasps of a slice (ranks kept)")
      .def("__iter__", [](const PyList& l) {
        py::list items;
        for (size_t i = 0; i < l.list->grasps.size(); ++i) items.append(PyGrasp{l.list, i});
        return py::iter(items);
      })
      .def_property_readonly("header", [](const PyList& l) { return headerDict(l.list->header); })
      .def_property_readonly("_summary_json", [](const PyList& l) { return l.summary; })
      .def_property_readonly("ranks", [](const PyList& l) { return column(*l.list, [](const Grasp& g) { return double(g.rank); }); })
      .def_property_readonly("frames", [](const PyList& l) { return column(*l.list, [](const Grasp& g) { return double(g.frame_index); }); })
      .def_property_readonly("positions", [](const PyList& l) {
        return rows<3>(*l.list, [](const Grasp& g) { return Eigen::Vector3d(g.X_OP.translation()); });
      }, "N x 3 palm positions (object frame, m)")
      .def_property_readonly("quaternions", [](const PyList& l) {
        return rows<4>(*l.list, [](const Grasp& g) { return quatWxyz(g.X_OP); });
      }, "N x 4 palm orientations (w, x, y, z)")
      .def_property_readonly("poses", [](const PyList& l) {
        py::array_t<double> a({py::ssize_t(l.list->grasps.size()), py::ssize_t(4), py::ssize_t(4)});
        auto r = a.mutable_unchecked<3>();
        for (size_t i = 0; i < l.list->grasps.size(); ++i) {
          const Eigen::Matrix4d M = l.list->grasps[i].X_OP.matrix();
          for (int u = 0; u < 4; ++u) for (int v = 0; v < 4; ++v) r(py::ssize_t(i), u, v) = M(u, v);
        }
        return a;
      }, "N x 4 x 4 palm poses")
      .def_property_readonly("contact_counts", [](const PyList& l) { return column(*l.list, [](const Grasp& g) { return double(g.contact_count); }); })
      .def_property_readonly("epsilon", [](const PyList& l) { return column(*l.list, [](const Grasp& g) { return g.epsilon; }); })
      .def_property_readonly("curvature_quality", [](const PyList& l) { return column(*l.list, [](const Grasp& g) { return g.curvature_quality; }); })
      .def_property_readonly("epsilon_fine", [](const PyList& l) {
        return column(*l.list, [](const Grasp& g) { return g.holding.has_quality ? g.holding.epsilon_fine : std::nan(""); });
      }, "NaN where the list has no robust quality (ranking: paper)")
      .def_property_readonly("robustness", [](const PyList& l) {
        return column(*l.list, [](const Grasp& g) { return g.holding.has_quality ? g.holding.robustness : std::nan(""); });
      })
      .def_property_readonly("joint_names", [](const PyList& l) { return jointNames(*l.list); })
      .def_property_readonly("joints", [](const PyList& l) {
        const auto names = jointNames(*l.list);
        py::array_t<double> a({py::ssize_t(l.list->grasps.size()), py::ssize_t(names.size())});
        auto r = a.mutable_unchecked<2>();
        for (size_t i = 0; i < l.list->grasps.size(); ++i)
          for (size_t k = 0; k < names.size(); ++k) {
            const auto& js = l.list->grasps[i].joints;
            r(py::ssize_t(i), py::ssize_t(k)) = k < js.size() && js[k].first == names[k] ? js[k].second : std::nan("");
          }
        return a;
      }, "N x J joint values in the order of joint_names")
      .def("yaml", [](const PyList& l) { return graspListYaml(*l.list); }, "the list as graspgen writes it (YAML)")
      .def("csv", [](const PyList& l) { return graspListCsv(*l.list); }, "the list as graspgen writes it (CSV)")
      .def("__repr__", [](const PyList& l) {
        return "<graspgen.GraspList " + std::to_string(l.list->grasps.size()) + " grasps, hand " + l.list->header.hand_name + ">";
      });

  m.def("read_grasp_list", [](const std::string& path, bool unsealed) {
        PyList l;
        l.list = std::make_shared<const GraspList>(readGraspList(path, unsealed));
        return l;
      }, py::arg("path"), py::arg("unsealed") = false,
      "reads a YAML list written by graspgen (refuses a cut, edited or unknown-major-version list)");
  m.def("write_grasp_list", [](const PyList& l, const std::string& path) {
        const std::string ext = fs::path(path).extension().string();
        if (ext != ".yaml" && ext != ".yml" && ext != ".csv")
          throw Error(path, "file name", "expected a .yaml or .csv file name", "name the file e.g. grasps.yaml");
        writeFileAtomic(path, ext == ".csv" ? graspListCsv(*l.list) : graspListYaml(*l.list));
      }, py::arg("list"), py::arg("path"), "writes the list as YAML (.yaml) or CSV (.csv), replacing the file atomically");

  // ---- models
  py::class_<PyHand>(m, "Hand", "A hand model (hand.yaml + URDF).")
      .def_property_readonly("name", [](const PyHand& h) { return h.m->name; })
      .def_property_readonly("yaml_path", [](const PyHand& h) { return h.m->yaml_path; })
      .def_property_readonly("urdf_path", [](const PyHand& h) { return h.m->urdf_path; })
      .def_property_readonly("digest", [](const PyHand& h) { return h.m->digest; })
      .def_property_readonly("fingers", [](const PyHand& h) {
        std::vector<std::string> n;
        for (const auto& f : h.m->fingers) n.push_back(f.name);
        return n;
      }, "finger names, planning order (thumb first)")
      .def_property_readonly("nq", [](const PyHand& h) { return h.m->nq(); })
      .def_property_readonly("joint_names", [](const PyHand& h) { return h.m->q_names; }, "actuated joints")
      .def_property_readonly("movable_joint_names", [](const PyHand& h) { return h.m->movableJointNames(); },
                             "every movable URDF joint (the names of a grasp's joints)")
      .def_property_readonly("lower", [](const PyHand& h) { return h.m->q_lower; })
      .def_property_readonly("upper", [](const PyHand& h) { return h.m->q_upper; })
      .def_property_readonly("rest", [](const PyHand& h) { return h.m->q_rest; })
      .def("mesh", [](const PyHand& h, py::object joints) { return handMesh(*h.m, handQ(*h.m, joints)); },
           py::arg("joints") = py::none(),
           "(vertices N x 3, triangles M x 3) of every link shape posed at the joints (a grasp's joints dict, "
           "actuated values, or None for the rest pose), palm frame")
      .def("__repr__", [](const PyHand& h) { return "<graspgen.Hand " + h.m->name + ", " + std::to_string(h.m->nq()) + " joints>"; });
  m.def("load_hand", [](const std::string& path) {
        std::shared_ptr<const HandModel> h;
        {
          py::gil_scoped_release nogil;
          h = loadHand(path);
        }
        return PyHand{h};
      }, py::arg("path"), "loads hands/NAME/hand.yaml and its URDF");

  py::class_<PyObjectModel>(m, "Object", "An object model: the validated mesh and its contact point set.")
      .def_property_readonly("source", [](const PyObjectModel& o) { return o.m->source; })
      .def_property_readonly("scale", [](const PyObjectModel& o) { return o.m->applied_scale; })
      .def_property_readonly("vertices", [](const PyObjectModel& o) { return points(o.m->mesh.vertices); }, "object frame (m)")
      .def_property_readonly("triangles", [](const PyObjectModel& o) { return triangles(o.m->mesh.triangles); })
      .def_property_readonly("samples", [](const PyObjectModel& o) {
        std::vector<Vec3> p;
        for (const auto& s : o.m->samples) p.push_back(s.p);
        return points(p);
      }, "the contact point set (paper 3.3)")
      .def_property_readonly("bounds", [](const PyObjectModel& o) { return py::make_tuple(Eigen::Vector3d(o.m->bounds.lo), Eigen::Vector3d(o.m->bounds.hi)); })
      .def("__repr__", [](const PyObjectModel& o) {
        return "<graspgen.Object " + o.m->source + ", " + std::to_string(o.m->mesh.triangles.size()) + " triangles>";
      });
  m.def("load_object", [](const std::string& path, double scale, double target_size, double sample_step,
                          std::optional<std::uint64_t> seed) {
        MeshLoadOptions load;
        if (scale > 0) load = MeshLoadOptions{scale, 0.0};
        if (target_size > 0) load = MeshLoadOptions{1.0, target_size};
        ObjectModelOptions oo;
        if (sample_step > 0) oo.sample_step = sample_step;
        if (seed) oo.seed = *seed;
        std::shared_ptr<const ObjectModel> o;
        {
          py::gil_scoped_release nogil;
          o = loadObjectModel(path, load, oo);
        }
        return PyObjectModel{o};
      }, py::arg("path"), py::arg("scale") = 0.0, py::arg("target_size") = 0.0, py::arg("sample_step") = 0.0,
      py::arg("seed") = py::none(), "loads an object descriptor (objects/NAME.yaml) or a mesh file; scale/target_size override the descriptor's");

  // ---- select: runSelection (writes its outputs like graspselect)
  m.def("_select", [](const std::string& path, py::object threads, py::object seed, py::object out) {
        SelectOverrides ov;
        if (!threads.is_none()) ov.threads = threads.cast<int>();
        if (!seed.is_none()) ov.seed = seed.cast<std::uint64_t>();
        if (!out.is_none()) ov.out_dir = fs::absolute(py::str(out).cast<std::string>()).lexically_normal().string();
        SelectRunReport r = interruptible([&](const std::atomic<bool>* cancel) { return runSelection(path, ov, cancel); });
        // every field of a solution (lib/graspgen/io/format/selection_format.md), in the YAML's order
        py::list sols;
        for (const auto& s : r.result.solutions) {
          py::dict d;
          d["base_index"] = s.base_index;
          d["base"] = py::make_tuple(s.base.x, s.base.y, s.base.yaw);
          d["base_pose"] = poseMatrix(s.X_WM);
          d["arm_base_pose"] = poseMatrix(s.X_WA);
          d["grasp_rank"] = s.grasp_rank;
          d["grasp_index"] = s.grasp_index;
          d["frame"] = s.frame_index;
          d["branch"] = s.branch;
          d["palm_pose"] = poseMatrix(s.X_WP);
          d["flange_pose"] = poseMatrix(s.X_WF);
          d["arm_joints"] = byName(s.arm_joints);
          d["hand_joints"] = byName(s.hand_joints);
          d["clearance"] = s.clearance;
          d["clearance_between"] = s.clearance_between;
          d["joint_limit_margin"] = s.limit_margin;
          d["ipopt_refined"] = s.ipopt_refined;
          d["seconds"] = s.seconds;
          d["cpu_seconds"] = s.cpu_seconds;
          sols.append(d);
        }
        const auto& S = r.result.summary;
        py::dict summary;
        summary["bases_sampled"] = S.bases_sampled;
        summary["bases_in_collision"] = S.bases_in_collision;
        summary["grasps_in_list"] = S.grasps_in_list;
        summary["grasps_tried"] = S.grasps_tried;
        summary["grasps_hand_in_collision"] = S.grasps_hand_in_collision;
        summary["candidates"] = S.candidates;
        summary["unreachable"] = S.unreachable;
        summary["hand_vs_mobile_base"] = S.hand_vs_mobile_base;
        summary["ik_branches"] = S.ik_branches;
        summary["joint_limits"] = S.joint_limits;
        summary["configurations"] = S.configurations;
        summary["too_close"] = S.clearance;
        summary["valid"] = S.valid;
        summary["ipopt_refined"] = S.ipopt_refined;
        summary["ipopt_no_gain"] = S.ipopt_no_gain;
        summary["ipopt_blocked"] = S.ipopt_blocked;
        summary["reasons"] = S.reasons;
        summary["obstacles"] = S.obstacles;
        summary["links"] = S.links;
        summary["threads"] = S.threads;
        summary["seconds_total"] = S.seconds_total;
        summary["seconds_to_first"] = S.seconds_to_first;
        summary["cpu_seconds_total"] = S.cpu_seconds_total;
        summary["cpu_seconds_to_first"] = S.cpu_seconds_to_first;
        py::dict res;
        res["solutions"] = sols;
        res["summary"] = summary;
        res["message"] = r.message;
        res["outputs"] = r.outputs;
        return res;
      });
}
