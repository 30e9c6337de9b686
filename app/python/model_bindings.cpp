// graspgen._graspgen: hand and object models (Hand, load_hand, Object, load_object).
#include <optional>

#include "bindings.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/hand/hand_model.hpp"
#include "graspgen/hand/kinematics.hpp"
#include "graspgen/mesh/object_model.hpp"

namespace graspgen::python {
namespace {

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

void registerHand(py::module_& m) {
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
}

void registerObject(py::module_& m) {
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
}

}  // namespace

void registerModels(py::module_& m) {
  registerHand(m);
  registerObject(m);
}

}  // namespace graspgen::python
