#include "graspgen/hand/urdf_text.hpp"

#include <set>

#include "graspgen/core/error.hpp"
#include "graspgen/core/input_file.hpp"
#include "graspgen/hand/urdf_reader.hpp"

namespace graspgen {
namespace urdf_text {
namespace {

// one XML start/end tag of the file, with the attributes we look at
struct Tag {
  std::string name;
  bool closing = false, self_closing = false;
  std::map<std::string, std::string> attr;
  int line = 1;
};

// a small tokenizer good enough to explain why urdfdom refused a file (urdfdom only returns null)
std::vector<Tag> scanTags(const std::string& xml, const std::string& path) {
  std::vector<Tag> tags;
  int line = 1;
  size_t i = 0;
  auto countLines = [&](size_t from, size_t to) {
    for (size_t k = from; k < to && k < xml.size(); ++k) line += xml[k] == '\n';
  };
  while (true) {
    const size_t lt = xml.find('<', i);
    if (lt == std::string::npos) break;
    countLines(i, lt);
    const auto skipTo = [&](const char* end, const char* what) {
      const size_t e = xml.find(end, lt);
      if (e == std::string::npos)
        throw Error(path, "line " + std::to_string(line), std::string("unterminated ") + what, "close it");
      countLines(lt, e);
      i = e + std::string(end).size();
    };
    if (xml.compare(lt, 4, "<!--") == 0) { skipTo("-->", "comment"); continue; }
    if (xml.compare(lt, 9, "<![CDATA[") == 0) { skipTo("]]>", "CDATA section"); continue; }
    if (xml.compare(lt, 2, "<?") == 0) { skipTo("?>", "processing instruction"); continue; }
    if (xml.compare(lt, 2, "<!") == 0) { skipTo(">", "declaration"); continue; }
    const size_t gt = xml.find('>', lt);
    if (gt == std::string::npos) throw Error(path, "line " + std::to_string(line), "unterminated tag", "close it with '>'");
    Tag t;
    t.line = line;
    std::string body = xml.substr(lt + 1, gt - lt - 1);
    countLines(lt, gt);
    i = gt + 1;
    if (!body.empty() && body[0] == '/') { t.closing = true; body.erase(0, 1); }
    if (!body.empty() && body.back() == '/') { t.self_closing = true; body.pop_back(); }
    size_t k = 0;
    while (k < body.size() && !std::isspace(static_cast<unsigned char>(body[k]))) ++k;
    t.name = body.substr(0, k);
    while (k < body.size()) {  // attributes: key="value" or key='value'
      while (k < body.size() && std::isspace(static_cast<unsigned char>(body[k]))) ++k;
      const size_t eq = body.find('=', k);
      if (eq == std::string::npos) break;
      std::string key = body.substr(k, eq - k);
      while (!key.empty() && std::isspace(static_cast<unsigned char>(key.back()))) key.pop_back();
      size_t q = eq + 1;
      while (q < body.size() && std::isspace(static_cast<unsigned char>(body[q]))) ++q;
      if (q >= body.size() || (body[q] != '"' && body[q] != '\''))
        throw Error(path, "line " + std::to_string(t.line), "attribute '" + key + "' of <" + t.name + "> is not quoted", "write " + key + "=\"...\"");
      const size_t qe = body.find(body[q], q + 1);
      if (qe == std::string::npos) throw Error(path, "line " + std::to_string(t.line), "unterminated attribute value", "close the quote");
      t.attr[key] = body.substr(q + 1, qe - q - 1);
      k = qe + 1;
    }
    tags.push_back(std::move(t));
  }
  return tags;
}

// nesting a URDF needs (robot > link > collision > geometry > mesh, plus xacro leftovers and
// <gazebo> blocks); TinyXML, which urdfdom calls, parses recursively and overflows the stack on
// tens of thousands of levels
constexpr int kMaxXmlDepth = 64;

}  // namespace

// one linear pass over the tags, before urdfdom sees the text: the nesting depth, the number of
// links (both bound what the parser and the checks below cost), a link with two parent joints,
// and joints that form a cycle (a child that is its own ancestor: urdfdom accepts a cycle away
// from its root, and its links, holding their children by shared_ptr, then leak)
UrdfText precheckUrdfText(const std::string& xml, const std::string& path) {
  const std::vector<Tag> tags = scanTags(xml, path);
  UrdfText text;
  std::vector<const Tag*> open;  // the elements around the current tag
  std::size_t links = 0;
  std::map<std::string, std::string> parent_of;  // child link -> parent link (first joint naming it)
  std::map<std::string, int> joint_line_of;      // child link -> line of that joint
  std::map<std::string, std::string> joint_of;   // child link -> name of that joint
  std::string parent, child;
  const Tag* joint = nullptr;
  for (const Tag& t : tags) {
    const std::string at = "line " + std::to_string(t.line);
    if (t.closing) {
      if (!open.empty() && open.back()->name == t.name) open.pop_back();
      if (joint && t.name == "joint") joint = nullptr;
      continue;
    }
    const Tag* up = open.empty() ? nullptr : open.back();
    if (t.name == "link" && up && up->name == "robot" && t.attr.count("name")) {
      if (++links > kMaxUrdfLinks)
        throw Error(path, at, "expected at most " + std::to_string(kMaxUrdfLinks) + " links", "split the model");
      text.collisions_of[t.attr.at("name")];
      text.line_of[t.attr.at("name")] = t.line;
    }
    if (t.name == "collision" && up && up->name == "link" && up->attr.count("name")) ++text.collisions_of[up->attr.at("name")];
    if (t.name == "joint" && t.attr.count("type")) { joint = &t; parent.clear(); child.clear(); }
    if (joint && (t.name == "parent" || t.name == "child") && t.attr.count("link")) (t.name == "parent" ? parent : child) = t.attr.at("link");
    if (joint && (t.self_closing ? &t == joint : false)) joint = nullptr;
    if (!t.self_closing) {
      open.push_back(&t);
      if (static_cast<int>(open.size()) > kMaxXmlDepth)
        throw Error(path, at, "expected XML nested at most " + std::to_string(kMaxXmlDepth) + " elements deep, got more",
                    "check the file: a URDF needs a few levels");
    }
    // a joint's parent and child are known once both were seen. A second parent is refused here,
    // before urdfdom: its tree building links the child to both (a self-loop to itself) by
    // shared_ptr before it fails, and that cycle leaks
    if (joint && !parent.empty() && !child.empty()) {
      const std::string jn = joint->attr.count("name") ? joint->attr.at("name") : "?";
      if (parent_of.count(child))
        throw Error(path, "line " + std::to_string(joint->line) + ", joint '" + jn + "'",
                    "link '" + child + "' already has parent joint '" + joint_of[child] + "' (a URDF must be a tree: no cycles, one parent per link)",
                    "remove one of the two joints");
      parent_of[child] = parent;
      joint_line_of[child] = joint->line;
      joint_of[child] = jn;
      parent.clear();
      child.clear();
    }
  }
  // cycles: each link's walk up stops at a link already known to reach a root, so every link is
  // walked once (linear); a walk that meets itself is a cycle
  std::map<std::string, int> state;  // 1: on the current walk, 2: reaches a root
  for (const auto& kv : parent_of) {
    std::vector<std::string> walk;
    std::string l = kv.first;
    while (true) {
      const auto st = state.find(l);
      if (st != state.end() && st->second == 2) break;
      if (st != state.end() && st->second == 1)
        throw Error(path, "line " + std::to_string(joint_line_of[l]) + ", link '" + l + "'",
                    "the joints form a cycle: link '" + l + "' is its own ancestor", "remove the joint that closes the cycle");
      state[l] = 1;
      walk.push_back(l);
      const auto up = parent_of.find(l);
      if (up == parent_of.end()) break;
      l = up->second;
    }
    for (const auto& w : walk) state[w] = 2;
  }
  return text;
}

// explains a file urdfdom refused: XML structure, joints without limits, two parents, unknown links
[[noreturn]] void explainUrdfFailure(const std::string& xml, const std::string& path) {
  const std::vector<Tag> tags = scanTags(xml, path);
  std::vector<const Tag*> stack;
  std::set<std::string> links;
  std::map<std::string, std::string> parent_joint_of;  // child link -> joint
  for (const Tag& t : tags)
    if (!t.closing && t.name == "link" && t.attr.count("name")) links.insert(t.attr.at("name"));
  const Tag* joint = nullptr;
  bool has_limit = false;
  for (const Tag& t : tags) {
    const std::string at = "line " + std::to_string(t.line);
    if (t.closing) {
      if (stack.empty() || stack.back()->name != t.name)
        throw Error(path, at, "malformed XML: </" + t.name + "> does not close " +
                                  (stack.empty() ? std::string("any open element") : "<" + stack.back()->name + "> of line " + std::to_string(stack.back()->line)),
                    "balance the XML elements");
      stack.pop_back();
    } else if (!t.self_closing) {
      stack.push_back(&t);
    }
    if (!t.closing && t.name == "joint" && t.attr.count("type")) { joint = &t; has_limit = false; }
    if (joint && !t.closing && t.name == "limit") has_limit = true;
    if (joint && !t.closing && (t.name == "parent" || t.name == "child")) {
      const std::string l = t.attr.count("link") ? t.attr.at("link") : "";
      const std::string jn = joint->attr.count("name") ? joint->attr.at("name") : "?";
      if (!links.count(l))
        throw Error(path, at + ", joint '" + jn + "'", "<" + t.name + " link=\"" + l + "\"> names no <link> of the file", "declare the link or fix the name");
      if (t.name == "child") {
        if (parent_joint_of.count(l))
          throw Error(path, at + ", joint '" + jn + "'", "link '" + l + "' already has parent joint '" + parent_joint_of[l] + "' (a URDF must be a tree: no cycles, one parent per link)",
                      "remove one of the two joints");
        parent_joint_of[l] = jn;
      }
    }
    if (joint && (t.closing || t.self_closing) && t.name == "joint") {
      const std::string type = joint->attr.at("type");
      if ((type == "revolute" || type == "prismatic") && !has_limit)
        throw Error(path, "line " + std::to_string(joint->line) + ", joint '" + (joint->attr.count("name") ? joint->attr.at("name") : "?") + "'",
                    "a " + type + " joint needs a <limit lower= upper= effort= velocity=>", "add the limit element");
      joint = nullptr;
    }
  }
  if (!stack.empty())
    throw Error(path, "line " + std::to_string(stack.back()->line), "malformed XML: <" + stack.back()->name + "> is never closed", "close the element");
  if (tags.empty() || tags.front().name != "robot")
    throw Error(path, "", "expected a URDF <robot> element at the top", "check that this is a URDF file");
  throw Error(path, "", "urdfdom could not parse the URDF (its own message is printed above)",
              "check joint types, names, and that every link except one has a parent");
}

}  // namespace urdf_text

void refuseUrdfJointCycles(const std::string& xml, const std::string& urdf_path) { urdf_text::precheckUrdfText(xml, urdf_path); }

std::vector<std::pair<std::string, std::string>> readSrdfDisabledCollisions(const std::string& srdf_path) {
  const std::string xml = readInputFile(srdf_path, "an SRDF file", kMaxUrdfBytes);
  std::vector<std::pair<std::string, std::string>> pairs;
  int depth = 0;
  for (const urdf_text::Tag& t : urdf_text::scanTags(xml, srdf_path)) {
    if (t.closing) { --depth; continue; }
    if (!t.self_closing && ++depth > urdf_text::kMaxXmlDepth)
      throw Error(srdf_path, "line " + std::to_string(t.line), "expected XML nested at most " + std::to_string(urdf_text::kMaxXmlDepth) + " elements deep", "check the file");
    if (t.name != "disable_collisions") continue;
    if (!t.attr.count("link1") || !t.attr.count("link2"))
      throw Error(srdf_path, "line " + std::to_string(t.line), "<disable_collisions> needs link1= and link2=", "name both links");
    pairs.emplace_back(t.attr.at("link1"), t.attr.at("link2"));
  }
  return pairs;
}

}  // namespace graspgen
