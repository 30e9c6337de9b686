#include "graspgen/hand/urdf_reader.hpp"

#include "graspgen/mesh/object_model.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <algorithm>

#include "graspgen/core/atomic_file.hpp"
#include "graspgen/core/error.hpp"
#include "graspgen/core/input_file.hpp"
#include "graspgen/mesh/mesh_io.hpp"
#include "graspgen/hand/urdf_text.hpp"
#include "graspgen/mesh/primitives.hpp"

namespace fs = std::filesystem;

namespace graspgen {
namespace {

using urdf_text::UrdfText;
using urdf_text::precheckUrdfText;
using urdf_text::explainUrdfFailure;

// urdfdom drops a <collision> it cannot parse (a decimal comma, an unknown geometry) and keeps
// the link: planning without that shape would be a silent wrong answer
void refuseDroppedCollisions(const urdf::ModelInterface& model, const UrdfText& text, const std::string& path) {
  for (const auto& [name, count] : text.collisions_of) {
    const urdf::LinkConstSharedPtr L = model.getLink(name);
    std::size_t kept = 0;
    if (L)
      for (const auto& c : L->collision_array) kept += c && c->geometry ? 1 : 0;
    if (L && static_cast<int>(kept) < count)
      throw Error(path, "line " + std::to_string(text.line_of.at(name)) + ", link '" + name + "'",
                  "urdfdom could not read " + std::to_string(count - static_cast<int>(kept)) + " of its " + std::to_string(count) +
                      " <collision> elements (its own message is printed above) and would drop them",
                  "fix the element: numbers with a decimal point, a known geometry (box, cylinder, sphere, mesh)");
  }
}

// sane magnitudes: a hand is well within this many metres of its palm, and any single joint
// origin, shape size or prismatic limit beyond it is a typo or a unit error
constexpr double kMaxLength = 10.0;
constexpr double kMaxJointValue = 1e3;  // |limit| in rad or m, |mimic multiplier|, |mimic offset|

void checkOrigin(const urdf::Pose& p, const std::string& urdf_path, const std::string& where) {
  const double v[7] = {p.position.x, p.position.y, p.position.z, p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z};
  for (double x : v)
    if (!std::isfinite(x)) throw Error(urdf_path, where, "expected a finite <origin>, got NaN or infinity", "fix the xyz/rpy numbers");
  if (Vec3(v[0], v[1], v[2]).norm() > kMaxLength)
    throw Error(urdf_path, where, "expected an <origin> within " + std::to_string(int(kMaxLength)) + " m, got " +
                                      std::to_string(Vec3(v[0], v[1], v[2]).norm()) + " m", "check the units (metres)");
}

Pose toPose(const urdf::Pose& p) {
  Pose X = Pose::Identity();
  X.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  Quat q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  X.linear() = q.normalized().toRotationMatrix();
  return X;
}

// the folder of package PKG below root: root itself when it is named PKG, root/PKG, or (as ROS
// crawls ROS_PACKAGE_PATH) a folder named PKG holding a package.xml a few levels down
std::vector<fs::path> packageFolders(const fs::path& root, const std::string& pkg) {
  std::vector<fs::path> found;
  std::error_code ec;
  if (root.filename() == pkg) found.push_back(root);
  found.push_back(root / pkg);
  // bounded: a wrong ROS_PACKAGE_PATH entry (/, a home folder) must not crawl a disk
  int seen = 0;
  for (fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
       it.increment(ec)) {
    if (++seen > 20000) break;
    if (it.depth() >= 3) it.disable_recursion_pending();
    if (it->is_directory(ec) && it->path().filename() == pkg && fs::is_regular_file(it->path() / "package.xml", ec) &&
        it->path() != root / pkg)
      found.push_back(it->path());
  }
  return found;
}

// a mesh file name of the URDF: relative to the URDF, file://, or package://PKG/REST, looked up
// in the package roots (hand.yaml package_paths, then ROS_PACKAGE_PATH), then in the URDF's
// folder and its parents (as PKG/REST or REST: a description checked out on its own)
std::string resolveMesh(const std::string& name, const fs::path& urdf_dir, const std::string& urdf_path, const std::string& where,
                        const std::vector<std::string>& package_paths) {
  std::vector<fs::path> tries;
  std::error_code ec;
  const fs::path dir = fs::absolute(urdf_dir.empty() ? fs::path(".") : urdf_dir, ec).lexically_normal();
  std::string fix = "put the mesh beside the URDF or give a path relative to it";
  if (name.rfind("file://", 0) == 0) {
    tries.push_back(name.substr(7));
  } else if (name.rfind("package://", 0) == 0) {
    const std::string rest = name.substr(10);
    const size_t slash = rest.find('/');
    const std::string pkg = rest.substr(0, slash);
    const std::string in_pkg = slash == std::string::npos ? "" : rest.substr(slash + 1);
    std::vector<std::string> roots = package_paths;
    if (const char* env = std::getenv("ROS_PACKAGE_PATH"))
      for (std::string e(env); !e.empty();) {
        const size_t colon = e.find(':');
        if (colon != 0) roots.push_back(e.substr(0, colon));
        e = colon == std::string::npos ? "" : e.substr(colon + 1);
      }
    for (const auto& r : roots)
      for (const fs::path& p : packageFolders(r, pkg)) tries.push_back(p / in_pkg);
    for (fs::path d = dir; !d.empty(); d = d.parent_path()) {
      tries.push_back(d / in_pkg);
      tries.push_back(d / rest);
      if (d == d.parent_path()) break;
    }
    fix = "list the folder that holds package '" + pkg + "' in hand.yaml 'package_paths' or in ROS_PACKAGE_PATH";
  } else {
    tries.push_back(fs::path(name).is_absolute() ? fs::path(name) : dir / name);
  }
  std::string tried;
  for (const auto& t : tries) {
    if (fs::is_regular_file(t, ec)) return t.lexically_normal().string();
    tried += (tried.empty() ? "" : ", ") + t.lexically_normal().string();
  }
  throw Error(urdf_path, where, "mesh file '" + name + "' not found (tried " + tried + ")", fix);
}

// the collision mesh files of one URDF: every use is listed, in order (the hand digest hashes
// them so), and each file is loaded once (a hand's fingers often share their link meshes)
class MeshFiles {
 public:
  MeshFiles(std::vector<std::string>& used, const std::vector<std::string>& package_paths)
      : used_(used), package_paths_(package_paths) {}
  const std::vector<std::string>& packagePaths() const { return package_paths_; }
  const TriangleMesh& load(const std::string& file) {
    used_.push_back(file);
    auto it = loaded_.find(file);
    if (it == loaded_.end()) it = loaded_.emplace(file, loadMesh(file).mesh).first;
    return it->second;
  }

 private:
  std::vector<std::string>& used_;
  const std::vector<std::string>& package_paths_;  // package roots searched for package:// names
  std::map<std::string, TriangleMesh> loaded_;
};

LinkShape makeShape(const urdf::Collision& c, const fs::path& urdf_dir, const std::string& urdf_path,
                    const std::string& where, MeshFiles& meshes) {
  LinkShape s;
  checkOrigin(c.origin, urdf_path, where);
  s.X_LS = toPose(c.origin);
  if (!c.geometry) throw Error(urdf_path, where, "collision element without geometry", "add a <geometry>");
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      const Vec3 size(b.dim.x, b.dim.y, b.dim.z);
      if (!(size.minCoeff() > 0) || !(size.maxCoeff() <= kMaxLength))
        throw Error(urdf_path, where, "box sizes must be positive and at most 10 m", "fix <box size>");
      s.geometry = std::make_shared<fcl::Boxd>(size);  // FCL boxes take full side lengths
      s.mesh = makeBox(size);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cy = static_cast<const urdf::Cylinder&>(*c.geometry);
      if (!(cy.radius > 0 && cy.length > 0 && cy.radius <= kMaxLength && cy.length <= kMaxLength)) throw Error(urdf_path, where, "cylinder radius and length must be positive and at most 10 m", "fix <cylinder>");
      s.geometry = std::make_shared<fcl::Cylinderd>(cy.radius, cy.length);  // along z, like URDF
      s.mesh = makeCylinder(cy.radius, cy.length, 24);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sp = static_cast<const urdf::Sphere&>(*c.geometry);
      if (!(sp.radius > 0 && sp.radius <= kMaxLength))
        throw Error(urdf_path, where, "sphere radius must be positive and at most 10 m", "fix <sphere radius>");
      s.geometry = std::make_shared<fcl::Sphered>(sp.radius);
      s.mesh = makeIcosphere(sp.radius, 2);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*c.geometry);
      const std::string file = resolveMesh(m.filename, urdf_dir, urdf_path, where, meshes.packagePaths());
      s.mesh = meshes.load(file);
      const Vec3 scale(m.scale.x, m.scale.y, m.scale.z);
      if (!scale.allFinite() || !(scale.cwiseAbs().minCoeff() > 0) || scale.cwiseAbs().maxCoeff() > 1e6)
        throw Error(urdf_path, where, "expected a finite, non-zero <mesh scale>", "fix the scale (e.g. 0.001 for millimetres)");
      for (Vec3& v : s.mesh.vertices) v = v.cwiseProduct(scale);
      if (scale.prod() < 0)  // a mirroring scale flips the triangle orientation
        for (auto& t : s.mesh.triangles) std::swap(t[1], t[2]);
      for (const Vec3& v : s.mesh.vertices)
        if (v.cwiseAbs().maxCoeff() > kMaxLength)
          throw Error(urdf_path, where, "expected a link mesh within 10 m of its link, got a vertex " + std::to_string(v.cwiseAbs().maxCoeff()) + " m away",
                      "check the units: give <mesh scale> (e.g. 0.001 for millimetres)");
      s.geometry = makeCollisionMesh(s.mesh);
      if (!s.mesh.vertices.empty()) s.p_S_witness = s.mesh.vertices.front();
      break;
    }
  }
  // bounding data once, at load: the model is shared read-only by the planner threads
  s.geometry->computeLocalAABB();
  return s;
}

}  // namespace

std::string resolveUrdfMesh(const std::string& name, const std::string& urdf_path, const std::string& where,
                            const std::vector<std::string>& package_paths) {
  return resolveMesh(name, fs::path(urdf_path).parent_path(), urdf_path, where, package_paths);
}

namespace {

// reads, checks and parses a URDF (hands and arms alike); yaml/where name the key that chose it
urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& urdf_path, const std::string& yaml, const std::string& where) {
  std::error_code ec;
  if (!fs::exists(urdf_path, ec))
    throw Error(yaml, where, "URDF file '" + urdf_path + "' does not exist", "give a path relative to " + yaml);
  const std::string xml = readInputFile(urdf_path, "a URDF file", kMaxUrdfBytes);
  if (fs::path(urdf_path).extension() == ".xacro" || xml.find("<xacro:") != std::string::npos)
    throw Error(urdf_path, "", "this is a xacro file, not a URDF: its macros must be expanded first",
                "expand it: 'xacro " + fs::path(urdf_path).filename().string() + " > hand.urdf' (ROS, or pip's xacro), then give the .urdf");
  const size_t first = xml.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || xml[first] != '<')
    throw Error(urdf_path, "line 1", "expected an XML file starting with '<'", "check that this is a URDF file");
  const UrdfText text = precheckUrdfText(xml, urdf_path);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) explainUrdfFailure(xml, urdf_path);
  refuseDroppedCollisions(*model, text, urdf_path);
  return model;
}

// one URDF joint with every check (type, axis, limits, mimic); mimic receives the mimicked name
HandJoint readJoint(const urdf::Joint& J, const std::string& urdf_path, std::string& mimic) {
  const std::string where = "joint '" + J.name + "'";
  HandJoint hj;
  hj.name = J.name;
  checkOrigin(J.parent_to_joint_origin_transform, urdf_path, where);
  hj.X_parent_joint = toPose(J.parent_to_joint_origin_transform);
  Vec3 axis(J.axis.x, J.axis.y, J.axis.z);
  switch (J.type) {
    case urdf::Joint::REVOLUTE: hj.type = JointType::Revolute; break;
    case urdf::Joint::CONTINUOUS: hj.type = JointType::Continuous; break;
    case urdf::Joint::PRISMATIC: hj.type = JointType::Prismatic; break;
    case urdf::Joint::FIXED: hj.type = JointType::Fixed; break;
    default:
      throw Error(urdf_path, where, "unsupported joint type (floating/planar)", "use revolute, continuous, prismatic or fixed");
  }
  if (hj.movable()) {
    if (!axis.allFinite() || !(axis.norm() > 1e-12)) throw Error(urdf_path, where, "joint axis is zero", "give a non-zero <axis xyz>");
    hj.axis = axis.normalized();
  }
  if (hj.type == JointType::Continuous) {
    hj.lower = -M_PI;
    hj.upper = M_PI;
  } else if (hj.movable()) {
    if (!J.limits) throw Error(urdf_path, where, "missing <limit>", "add <limit lower= upper=>");
    hj.lower = J.limits->lower;
    hj.upper = J.limits->upper;
    if (!(hj.lower <= hj.upper) || !std::isfinite(hj.lower) || !std::isfinite(hj.upper))
      throw Error(urdf_path, where, "expected limits lower <= upper, got " + std::to_string(hj.lower) + " > " + std::to_string(hj.upper), "fix <limit>");
    if (std::max(std::abs(hj.lower), std::abs(hj.upper)) > kMaxJointValue)
      throw Error(urdf_path, where, "expected limits within +-1000 (rad or m), got [" + std::to_string(hj.lower) + ", " + std::to_string(hj.upper) + "]", "fix <limit>");
  }
  mimic.clear();
  if (J.mimic) {
    mimic = J.mimic->joint_name;
    hj.mimic_multiplier = J.mimic->multiplier;
    hj.mimic_offset = J.mimic->offset;
    if (!(std::abs(hj.mimic_multiplier) <= kMaxJointValue) || !(std::abs(hj.mimic_offset) <= kMaxJointValue))
      throw Error(urdf_path, where, "expected a finite <mimic> multiplier and offset within +-1000", "fix <mimic>");
    if (!hj.movable()) throw Error(urdf_path, where, "a fixed joint cannot mimic", "remove <mimic>");
  }
  return hj;
}

HandLink readLink(const urdf::Link& L, const fs::path& dir, const std::string& urdf_path, MeshFiles& meshes) {
  HandLink hl;
  hl.name = L.name;
  int ci = 0;
  for (const auto& c : L.collision_array) {
    if (c) hl.shapes.push_back(makeShape(*c, dir, urdf_path, "link '" + L.name + "' collision " + std::to_string(ci), meshes));
    ++ci;
  }
  return hl;
}

}  // namespace

UrdfTree readUrdfTree(const std::string& urdf_path, const std::string& root_link, const std::string& hand_yaml,
                      const std::string& where_root, const std::vector<std::string>& package_paths) {
  const urdf::ModelInterfaceSharedPtr model = parseUrdf(urdf_path, hand_yaml, "key 'urdf'");
  const urdf::LinkConstSharedPtr root = model->getLink(root_link);
  if (!root) throw Error(hand_yaml, where_root, "palm link '" + root_link + "' is not a link of " + urdf_path, "use a <link name> of the URDF");

  UrdfTree tree;
  tree.robot_name = model->getName();
  const fs::path dir = fs::path(urdf_path).parent_path();
  MeshFiles meshes(tree.mesh_files, package_paths);
  std::vector<urdf::LinkConstSharedPtr> order{root};
  std::map<std::string, int> link_index;
  for (size_t i = 0; i < order.size(); ++i) {  // breadth first: parents before children
    const auto L = order[i];
    // a joint whose child is an ancestor (urdfdom accepts a cycle away from its root) would
    // make this walk endless
    if (!link_index.emplace(L->name, static_cast<int>(i)).second)
      throw Error(urdf_path, "link '" + L->name + "'", "reached twice below '" + root_link + "': the joints form a cycle (a child is its own ancestor)",
                  "remove the joint that closes the cycle");
    if (order.size() > kMaxUrdfLinks)
      throw Error(urdf_path, "", "expected at most " + std::to_string(kMaxUrdfLinks) + " links below '" + root_link + "'", "split the model");
    tree.links.push_back(readLink(*L, dir, urdf_path, meshes));
    for (const auto& J : L->child_joints) {
      std::string mimic;
      HandJoint hj = readJoint(*J, urdf_path, mimic);
      hj.parent_link = static_cast<int>(i);
      const auto child = model->getLink(J->child_link_name);
      if (!child) throw Error(urdf_path, "joint '" + J->name + "'", "child link '" + J->child_link_name + "' does not exist", "declare it");
      hj.child_link = static_cast<int>(order.size());
      order.push_back(child);
      tree.joints.push_back(hj);
      tree.mimic_of.push_back(mimic);
    }
  }
  // parent_joint of each link; joints are already in topological (breadth-first) order
  for (size_t j = 0; j < tree.joints.size(); ++j) tree.links[static_cast<size_t>(tree.joints[j].child_link)].parent_joint = static_cast<int>(j);
  return tree;
}

UrdfTree readUrdfChain(const std::string& urdf_path, const std::string& base_link, const std::string& tip_link,
                       const std::string& robot_yaml, const std::string& where_links, const std::vector<std::string>& package_paths) {
  const urdf::ModelInterfaceSharedPtr model = parseUrdf(urdf_path, robot_yaml, "key 'urdf'");
  if (!model->getLink(base_link))
    throw Error(urdf_path, "base_link", "expected a link named '" + base_link + "', got none",
                "name an existing link as base_link in " + robot_yaml + " (" + where_links + ")");
  if (!model->getLink(tip_link))
    throw Error(urdf_path, "flange_link", "expected a link named '" + tip_link + "', got none",
                "name an existing link as flange_link in " + robot_yaml + " (" + where_links + ")");
  // walk up from the tip (the cycle check above makes the walk finite)
  std::vector<urdf::LinkConstSharedPtr> chain;
  for (urdf::LinkConstSharedPtr l = model->getLink(tip_link); l; l = l->getParent()) {
    chain.push_back(l);
    if (l->name == base_link) break;
    if (chain.size() > kMaxUrdfLinks)
      throw Error(urdf_path, "link '" + tip_link + "'", "expected at most " + std::to_string(kMaxUrdfLinks) + " links above it", "split the model");
  }
  if (chain.back()->name != base_link)
    throw Error(urdf_path, "link '" + tip_link + "'",
                "expected flange_link below base_link in the tree, got no path from '" + base_link + "' to it",
                "pick base_link and flange_link on one branch of the tree");
  std::reverse(chain.begin(), chain.end());
  UrdfTree tree;
  tree.robot_name = model->getName();
  const fs::path dir = fs::path(urdf_path).parent_path();
  MeshFiles meshes(tree.mesh_files, package_paths);
  for (std::size_t i = 0; i < chain.size(); ++i) {
    tree.links.push_back(readLink(*chain[i], dir, urdf_path, meshes));
    if (i == 0) continue;
    std::string mimic;
    HandJoint hj = readJoint(*chain[i]->parent_joint, urdf_path, mimic);
    hj.parent_link = static_cast<int>(i) - 1;
    hj.child_link = static_cast<int>(i);
    tree.links.back().parent_joint = static_cast<int>(tree.joints.size());
    tree.joints.push_back(hj);
    tree.mimic_of.push_back(mimic);
  }
  return tree;
}

}  // namespace graspgen
