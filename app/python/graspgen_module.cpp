// graspgen._graspgen: the library for Python (python/graspgen/__init__.py re-exports it). A thin
// layer over the library's own entry points (readJob, runJob, readGraspList, graspListYaml,
// runSelection), so a Python run gives the CLI's bytes and the CLI's messages. Arrays are numpy
// copies; the GIL is released while planning and selecting (the library's worker threads never
// call back into Python), and Ctrl-C stops a plan or a selection (interruptible, bindings.hpp).
// This file: the module, its errors and jobs; the other concepts are in *_bindings.cpp.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/core/input_file.hpp"
#include "graspgen/job/job_file.hpp"
#include "graspgen/job/job_runner.hpp"
#include "graspgen/io/number_format.hpp"

namespace fs = std::filesystem;
using namespace graspgen;
using namespace graspgen::python;  // and its py (pybind11)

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

}  // namespace

namespace graspgen::python {

void registerJob(py::module_& m) {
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
}

}  // namespace graspgen::python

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

  registerJob(m);
  registerGraspLists(m);
  registerModels(m);
  registerSelect(m);
}
