// graspgen._graspgen: grasp lists (Grasp, GraspList, read_grasp_list, write_grasp_list).
#include <cmath>
#include <filesystem>

#include "bindings.hpp"
#include "graspgen/core/atomic_file.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/io/number_format.hpp"

namespace graspgen::python {
namespace {

namespace fs = std::filesystem;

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

// one grasp's properties: pose, joints, contacts, quality
void registerGrasp(py::module_& m) {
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
        if (h.has_load_capacity) d["load_capacity"] = h.load_capacity;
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
      .def_property_readonly("motion", [](const PyGrasp& g) -> py::object {
        const GraspMotion& m = g.g().motion;
        if (!m.planned) return py::none();
        py::dict d;
        d["pregrasp"] = byName(m.pregrasp);
        d["squeeze"] = byName(m.squeeze);
        d["approach_direction"] = Eigen::Vector3d(m.approach_O);
        d["approach_distance"] = m.approach_distance;
        d["pregrasp_backoff"] = m.pregrasp_backoff;
        d["close_direction"] = Eigen::Vector3d(m.close_O);
        d["retreat_direction"] = Eigen::Vector3d(m.retreat_O);
        d["retreat_distance"] = m.retreat_distance;
        return std::move(d);
      }, "the way in and out (format /3, /4): pregrasp, squeeze (by joint name), approach_direction, approach_distance, "
         "pregrasp_backoff, close_direction, retreat_direction, retreat_distance; None when the grasp has none")
      .def_property_readonly("link_contacts", [](const PyGrasp& g) {
        py::list l;
        for (const auto& f : g.g().link_contacts) l.append(contactDict(f));
        return l;
      })
      .def("__repr__", [](const PyGrasp& g) {
        return "<graspgen.Grasp rank " + std::to_string(g.g().rank) + ", " + std::to_string(g.g().contact_count) +
               " contacts, epsilon " + formatDouble(g.g().epsilon) + ">";
      });
}

// a list as a sequence of grasps (indexed, sliced, iterated), its header and its texts
py::class_<PyList> registerListSequence(py::module_& m) {
  py::class_<PyList> c(m, "GraspList", "A ranked grasp list (best first). Columns over all grasps are numpy arrays.", py::dynamic_attr());
  c.def("__len__", [](const PyList& l) { return l.list->grasps.size(); })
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
      .def("yaml", [](const PyList& l) { return graspListYaml(*l.list); }, "the list as graspgen writes it (YAML)")
      .def("csv", [](const PyList& l) { return graspListCsv(*l.list); }, "the list as graspgen writes it (CSV)")
      .def("__repr__", [](const PyList& l) {
        return "<graspgen.GraspList " + std::to_string(l.list->grasps.size()) + " grasps, hand " + l.list->header.hand_name + ">";
      });
  return c;
}

// the list's columns over all grasps, as numpy arrays
void registerListColumns(py::class_<PyList>& c) {
  c.def_property_readonly("ranks", [](const PyList& l) { return column(*l.list, [](const Grasp& g) { return double(g.rank); }); })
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
      .def_property_readonly("load_capacity", [](const PyList& l) {
        return column(*l.list, [](const Grasp& g) { return g.holding.has_load_capacity ? g.holding.load_capacity : std::nan(""); });
      }, "NaN where the list has no load capacity (ranking other than holding)")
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
      }, "N x J joint values in the order of joint_names");
}

// reading and writing list files
void registerListFiles(py::module_& m) {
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
}

}  // namespace

void registerGraspLists(py::module_& m) {
  registerGrasp(m);
  py::class_<PyList> list = registerListSequence(m);
  registerListColumns(list);
  registerListMotions(m, list);
  registerListFiles(m);
}

}  // namespace graspgen::python
