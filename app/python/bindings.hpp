#pragma once
// What the binding files of graspgen._graspgen share: the Python-side types (in a named namespace:
// pybind11 knows a type by its C++ identity, and each file registers or returns some of them) and
// one registration function per concept, called in this order by the module.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <future>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "graspgen/io/grasp_list.hpp"

namespace graspgen::python {

namespace py = pybind11;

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

// the library's (name, value) lists (parameters, joints) as dicts, in their order
template <typename V>
py::dict byName(const std::vector<std::pair<std::string, V>>& kv) {
  py::dict d;
  for (const auto& [k, v] : kv) d[py::str(k)] = v;
  return d;
}

struct PyList {
  std::shared_ptr<const GraspList> list;
  py::object summary = py::none();  // run summary (JSON text) of plan(), else None
};
struct PyGrasp {
  std::shared_ptr<const GraspList> list;
  size_t i = 0;
  const Grasp& g() const { return list->grasps[i]; }
};


inline Eigen::Matrix4d poseMatrix(const Pose& X) { return X.matrix(); }

void registerJob(py::module_& m);         // Job, _plan (graspgen_module.cpp)
void registerGraspLists(py::module_& m);  // Grasp, GraspList, read/write_grasp_list (grasp_list_bindings.cpp)
// GraspList.pregrasp, .squeeze, .approach_*, .retreat_*, _dexgraspbench_arrays (motion_bindings.cpp)
void registerListMotions(py::module_& m, py::class_<PyList>& list);
void registerModels(py::module_& m);      // Hand, load_hand, Object, load_object (model_bindings.cpp)
void registerSelect(py::module_& m);      // _select (select_bindings.cpp)

}  // namespace graspgen::python
