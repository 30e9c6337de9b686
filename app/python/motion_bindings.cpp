// graspgen._graspgen: the grasps' motions (list format /3) as numpy arrays over a list, and the
// DexGraspBench arrays that graspgen.export writes (io/export_dexgraspbench.hpp).
#include <cmath>

#include "bindings.hpp"
#include "graspgen/io/export_dexgraspbench.hpp"

namespace graspgen::python {
namespace {

using Joints = std::vector<std::pair<std::string, double>>;

// N x J of a posture per grasp, in the order of the first grasp's joints; NaN rows where a grasp has no motion
py::array_t<double> postures(const GraspList& l, const Joints GraspMotion::*posture) {
  const std::size_t J = l.grasps.empty() ? 0 : l.grasps.front().joints.size();
  py::array_t<double> a({py::ssize_t(l.grasps.size()), py::ssize_t(J)});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < l.grasps.size(); ++i) {
    const Joints& p = l.grasps[i].motion.*posture;
    for (std::size_t k = 0; k < J; ++k) r(py::ssize_t(i), py::ssize_t(k)) = k < p.size() ? p[k].second : std::nan("");
  }
  return a;
}

// N x 3 (a direction) or N (a distance) per grasp; NaN where a grasp has no motion
py::array_t<double> directions(const GraspList& l, Vec3 GraspMotion::*d) {
  py::array_t<double> a({py::ssize_t(l.grasps.size()), py::ssize_t(3)});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < l.grasps.size(); ++i)
    for (int k = 0; k < 3; ++k) r(py::ssize_t(i), k) = l.grasps[i].motion.planned ? (l.grasps[i].motion.*d)[k] : std::nan("");
  return a;
}
py::array_t<double> distances(const GraspList& l, double GraspMotion::*d) {
  py::array_t<double> a(py::ssize_t(l.grasps.size()));
  auto r = a.mutable_unchecked<1>();
  for (std::size_t i = 0; i < l.grasps.size(); ++i) r(py::ssize_t(i)) = l.grasps[i].motion.planned ? l.grasps[i].motion.*d : std::nan("");
  return a;
}

}  // namespace

void registerListMotions(py::module_& m, py::class_<PyList>& c) {
  c.def_property_readonly("has_motion", [](const PyList& l) {
        py::array_t<bool> a(py::ssize_t(l.list->grasps.size()));
        auto r = a.mutable_unchecked<1>();
        for (std::size_t i = 0; i < l.list->grasps.size(); ++i) r(py::ssize_t(i)) = l.list->grasps[i].motion.planned;
        return a;
      }, "N booleans: the grasp has a motion (format /3; a /2 list has none)")
      .def_property_readonly("pregrasp", [](const PyList& l) { return postures(*l.list, &GraspMotion::pregrasp); },
                             "N x J pre-grasp joint values in the order of joint_names (NaN rows without a motion)")
      .def_property_readonly("squeeze", [](const PyList& l) { return postures(*l.list, &GraspMotion::squeeze); },
                             "N x J squeeze joint targets in the order of joint_names")
      .def_property_readonly("approach_directions", [](const PyList& l) { return directions(*l.list, &GraspMotion::approach_O); },
                             "N x 3 unit directions of the palm's way in (object frame)")
      .def_property_readonly("approach_distances", [](const PyList& l) { return distances(*l.list, &GraspMotion::approach_distance); },
                             "N stand-off to pre-grasp palm distances (m)")
      .def_property_readonly("pregrasp_backoffs", [](const PyList& l) { return distances(*l.list, &GraspMotion::pregrasp_backoff); },
                             "N pre-grasp to grasp palm distances along the close direction (m)")
      .def_property_readonly("close_directions", [](const PyList& l) { return directions(*l.list, &GraspMotion::close_O); },
                             "N x 3 unit directions of the palm during the close (object frame): the approach's, but for a "
                             "pre-grasp lifted along the hand's axis and reached from the side")
      .def_property_readonly("retreat_directions", [](const PyList& l) { return directions(*l.list, &GraspMotion::retreat_O); },
                             "N x 3 unit directions of the way out (object frame)")
      .def_property_readonly("retreat_distances", [](const PyList& l) { return distances(*l.list, &GraspMotion::retreat_distance); },
                             "N retreat distances (m)");
  m.def("_dexgraspbench_arrays", [](const PyList& l, const std::string& path, const std::string& obj_path) {
        const DexGraspBenchArrays a = dexGraspBenchArrays(*l.list, path, obj_path);
        py::dict d;
        d["obj_scale"] = a.obj_scale;
        d["obj_pose"] = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(a.obj_pose.data(), Eigen::Index(a.obj_pose.size())));
        d["obj_path"] = a.obj_path;
        d["hand"] = a.hand;
        d["joint_names"] = a.joint_names;
        d["ranks"] = a.ranks;
        d["pregrasp_qpos"] = a.pregrasp_qpos;
        d["grasp_qpos"] = a.grasp_qpos;
        d["squeeze_qpos"] = a.squeeze_qpos;
        return d;
      }, py::arg("list"), py::arg("path"), py::arg("obj_path") = "",
      "the DexGraspBench arrays of a list with motions (graspgen.export.dexgraspbench writes them)");
}

}  // namespace graspgen::python
