#pragma once
// The URDF and SRDF text before urdfdom reads it (no urdfdom here): a small XML tag scanner, the
// checks that bound what parsing costs (nesting depth, link count, joint cycles), the count of
// <collision> elements per link, and the explanation of a file urdfdom refused (it only returns
// null). urdf_reader.cpp runs these around urdf::parseURDF.
#include <map>
#include <string>
#include <vector>

namespace graspgen::urdf_text {

// what the text says before urdfdom reads it: the <collision> elements of each <link> (urdfdom
// drops one it cannot parse, with a line on stderr, and keeps the link)
struct UrdfText {
  std::map<std::string, int> collisions_of;  // link name -> <collision> elements directly in it
  std::map<std::string, int> line_of;        // link name -> line of its <link>
};

// one linear pass over the tags: the nesting depth, the number of links, joint cycles; throws
// Error(path, line) on any of them
UrdfText precheckUrdfText(const std::string& xml, const std::string& path);

// explains a file urdfdom refused: XML structure, joints without limits, two parents, unknown links
[[noreturn]] void explainUrdfFailure(const std::string& xml, const std::string& path);

}  // namespace graspgen::urdf_text
