#include "hand_mjcf.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <urdf_parser/urdf_parser.h>

namespace replay {
namespace fs = std::filesystem;
namespace {

// a folder named PKG holding package.xml, up to 3 levels below dir
std::string findPackage(const fs::path& dir, const std::string& pkg, int depth) {
  std::error_code ec;
  if (dir.filename() == pkg && fs::exists(dir / "package.xml", ec)) return dir.string();
  if (depth == 0 || !fs::is_directory(dir, ec)) return "";
  std::vector<fs::path> subs;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory(ec)) subs.push_back(e.path());
  std::sort(subs.begin(), subs.end());  // deterministic choice
  for (const auto& s : subs) {
    const std::string hit = findPackage(s, pkg, depth - 1);
    if (!hit.empty()) return hit;
  }
  return "";
}

std::string resolveMesh(const std::string& uri, const fs::path& urdf_dir, const std::vector<std::string>& package_paths) {
  std::error_code ec;
  if (uri.rfind("file://", 0) == 0) return uri.substr(7);
  if (uri.rfind("package://", 0) != 0) {
    const fs::path p(uri);
    return (p.is_absolute() ? p : urdf_dir / p).string();
  }
  std::string rest = uri.substr(10);
  while (!rest.empty() && rest[0] == '/') rest.erase(0, 1);  // package:///NAME.stl (the LEAP's)
  const std::size_t slash = rest.find('/');
  const std::string pkg = slash == std::string::npos ? "" : rest.substr(0, slash);
  const std::string tail = slash == std::string::npos ? rest : rest.substr(slash + 1);
  std::vector<std::string> roots = package_paths;
  if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
    std::stringstream s(env);
    for (std::string r; std::getline(s, r, ':');)
      if (!r.empty()) roots.push_back(r);
  }
  std::vector<std::string> tried;
  for (const auto& r : roots) {
    const fs::path root(r);
    std::vector<fs::path> cands = {root / pkg / tail};
    if (root.filename() == pkg) cands.push_back(root / tail);
    const std::string found = pkg.empty() ? "" : findPackage(root, pkg, 3);
    if (!found.empty()) cands.push_back(fs::path(found) / tail);
    for (const auto& c : cands) {
      tried.push_back(c.string());
      if (fs::is_regular_file(c, ec)) return c.string();
    }
  }
  for (fs::path d = urdf_dir; !d.empty(); d = d.parent_path()) {
    for (const auto& c : {d / tail, d / pkg / tail, d / rest}) {
      tried.push_back(c.string());
      if (fs::is_regular_file(c, ec)) return c.string();
    }
    if (d == d.parent_path()) break;
  }
  std::string msg = uri + ": mesh not found; tried";
  for (std::size_t i = 0; i < tried.size() && i < 12; ++i) msg += " " + tried[i];
  throw InputError(msg + " (set ROS_PACKAGE_PATH or the hand.yaml's package_paths)");
}

std::string poseAttrs(const urdf::Pose& p) {
  double w, x, y, z;
  p.rotation.getQuaternion(x, y, z, w);
  return "pos=\"" + num(p.position.x) + " " + num(p.position.y) + " " + num(p.position.z) + "\" quat=\"" + num(w) +
         " " + num(x) + " " + num(y) + " " + num(z) + "\"";
}

struct Builder {
  fs::path urdf_dir;
  std::vector<std::string> package_paths;
  JointGains gains;
  HandMjcf out;
  int mesh_count = 0;

  std::string geom(const urdf::Collision& c) {
    const std::string common = " class=\"hand\" " + poseAttrs(c.origin);
    const urdf::Geometry* g = c.geometry.get();
    if (!g) return "";
    if (g->type == urdf::Geometry::BOX) {
      const auto& s = static_cast<const urdf::Box*>(g)->dim;
      return "<geom type=\"box\" size=\"" + num(s.x / 2) + " " + num(s.y / 2) + " " + num(s.z / 2) + "\"" + common + "/>\n";
    }
    if (g->type == urdf::Geometry::SPHERE)
      return "<geom type=\"sphere\" size=\"" + num(static_cast<const urdf::Sphere*>(g)->radius) + "\"" + common + "/>\n";
    if (g->type == urdf::Geometry::CYLINDER) {
      const auto* cy = static_cast<const urdf::Cylinder*>(g);
      return "<geom type=\"cylinder\" size=\"" + num(cy->radius) + " " + num(cy->length / 2) + "\"" + common + "/>\n";
    }
    const auto* m = static_cast<const urdf::Mesh*>(g);
    const std::string file = resolveMesh(m->filename, urdf_dir, package_paths);
    const TriMesh mesh = loadMesh(file, Vec3(m->scale.x, m->scale.y, m->scale.z));
    const std::string name = "hand_mesh" + std::to_string(mesh_count++);
    std::string verts;
    for (const auto& v : mesh.vertices) verts += num(v.x()) + " " + num(v.y()) + " " + num(v.z()) + " ";
    out.assets += "<mesh name=\"" + name + "\" vertex=\"" + verts + "\"/>\n";
    return "<geom type=\"mesh\" mesh=\"" + name + "\"" + common + "/>\n";
  }

  // URDF inertial when it has a mass, else a small default (the hand is position controlled and
  // its palm held: link masses only set how fast the fingers follow their targets)
  static std::string inertial(const urdf::Link& l) {
    if (l.inertial && l.inertial->mass > 1e-6) {
      // MJCF takes fullinertia without an orientation: the URDF's inertia rotated into the link frame
      const auto& i = *l.inertial;
      double w, x, y, z;
      i.origin.rotation.getQuaternion(x, y, z, w);
      const Eigen::Matrix3d R = Quat(w, x, y, z).normalized().toRotationMatrix();
      Eigen::Matrix3d In;
      In << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
      Eigen::Matrix3d Ib = R * In * R.transpose();
      // a URDF inertia that is no inertia (a zero or negative principal moment: public hands have
      // them on massless tip links) is replaced by a sphere's of 1 cm radius
      const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(Ib).eigenvalues();
      if (!(ev.minCoeff() > 1e-12) || ev(0) + ev(1) < ev(2)) Ib = Eigen::Matrix3d::Identity() * 0.4 * i.mass * 1e-4;
      const auto& p = i.origin.position;
      return "<inertial pos=\"" + num(p.x) + " " + num(p.y) + " " + num(p.z) + "\" mass=\"" + num(i.mass) + "\" fullinertia=\"" +
             num(Ib(0, 0)) + " " + num(Ib(1, 1)) + " " + num(Ib(2, 2)) + " " + num(Ib(0, 1)) + " " + num(Ib(0, 2)) + " " +
             num(Ib(1, 2)) + "\"/>\n";
    }
    return "<inertial pos=\"0 0 0\" mass=\"0.02\" diaginertia=\"2e-6 2e-6 2e-6\"/>\n";
  }

  std::string jointXml(const urdf::Joint& j) {
    HandJoint hj;
    hj.name = j.name;
    hj.prismatic = j.type == urdf::Joint::PRISMATIC;
    hj.limited = j.type != urdf::Joint::CONTINUOUS && j.limits && j.limits->upper > j.limits->lower;
    if (hj.limited) hj.lower = j.limits->lower, hj.upper = j.limits->upper;
    if (j.mimic) hj.mimic_of = j.mimic->joint_name, hj.multiplier = j.mimic->multiplier, hj.offset = j.mimic->offset;
    out.joints.push_back(hj);
    // a mimic joint follows its source, whose limits hold: its own are not enforced (the Robotiq's
    // inner fingers mimic x -1 with limits [0, 0.8757] that leave the source no range; MoveIt too
    // ignores mimic limits)
    const std::string range = hj.limited && hj.mimic_of.empty() ? " limited=\"true\" range=\"" + num(hj.lower) + " " + num(hj.upper) + "\"" : " limited=\"false\"";
    const std::string dyn = hj.prismatic ? " damping=\"" + num(gains.damping_prismatic) + "\"" : "";
    std::string xml = "<joint name=\"" + j.name + "\" type=\"" + (hj.prismatic ? "slide" : "hinge") + "\" axis=\"" +
                      num(j.axis.x) + " " + num(j.axis.y) + " " + num(j.axis.z) + "\"" + range + dyn + "/>\n";
    if (!hj.mimic_of.empty()) {
      out.equality += "<joint joint1=\"" + j.name + "\" joint2=\"" + hj.mimic_of + "\" polycoef=\"" + num(hj.offset) + " " +
                      num(hj.multiplier) + " 0 0 0\" solref=\"0.008 1\" solimp=\"0.95 0.99 0.001\"/>\n";
    } else {
      const double kp = hj.prismatic ? gains.kp_prismatic : gains.kp;
      const double f = hj.prismatic ? gains.force_prismatic : gains.force;
      const std::string ctrl = hj.limited ? " ctrllimited=\"true\" ctrlrange=\"" + num(hj.lower) + " " + num(hj.upper) + "\"" : "";
      out.actuators += "<position name=\"" + j.name + "\" joint=\"" + j.name + "\" kp=\"" + num(kp) +
                       "\" forcelimited=\"true\" forcerange=\"" + num(-f) + " " + num(f) + "\"" + ctrl + "/>\n";
    }
    return xml;
  }

  std::string body(const urdf::Link& l, const urdf::Joint* parent_joint) {
    std::string xml = "<body name=\"" + l.name + "\"" + (parent_joint ? " " + poseAttrs(parent_joint->parent_to_joint_origin_transform) : "") + ">\n";
    xml += inertial(l);
    if (parent_joint && parent_joint->type != urdf::Joint::FIXED && parent_joint->type != urdf::Joint::FLOATING &&
        parent_joint->type != urdf::Joint::PLANAR)
      xml += jointXml(*parent_joint);
    for (const auto& c : l.collision_array)
      if (c) xml += geom(*c);
    for (const auto& child : l.child_links) xml += body(*child, child->parent_joint.get());
    return xml + "</body>\n";
  }
};

}  // namespace

HandMjcf handMjcf(const std::string& urdf_path, const std::string& palm_link,
                  const std::vector<std::string>& package_paths, const JointGains& gains) {
  std::ifstream in(urdf_path);
  if (!in) throw InputError(urdf_path + ": cannot open the hand's URDF (the list header's hand.urdf; or pass --urdf)");
  std::stringstream s;
  s << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(s.str());
  if (!model) throw InputError(urdf_path + ": urdfdom cannot parse the URDF");
  const urdf::LinkConstSharedPtr root = palm_link.empty() ? model->getRoot() : model->getLink(palm_link);
  if (!root) throw InputError(urdf_path + ": no link \"" + palm_link + "\" (hand.yaml palm_link)");
  Builder b;
  b.urdf_dir = fs::path(urdf_path).parent_path();
  b.package_paths = package_paths;
  b.gains = gains;
  b.out.root_link = root->name;
  b.out.body = b.body(*root, nullptr);
  return b.out;
}

}  // namespace replay
