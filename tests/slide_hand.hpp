#pragma once
// A two-finger hand of prismatic slides for tests, whose numbers are known by construction: palm at
// the origin; fingers slide along +x (left, from x = -0.05) and -x (right, from x = 0.05) at
// z = 0.1, each in [0, travel] m (default 0.05: they meet at x = 0); fingertip spheres r = 1 cm;
// q = 0.02 puts them on the faces x = -+0.02 of a 4 cm box centred at z = 0.1. mimic: the right
// slide follows the left one (q_right = q_left, one actuated joint).
#include <filesystem>
#include <fstream>
#include <string>

namespace graspgen::test {

// writes NAME.urdf and hand.yaml into dir; returns the hand.yaml path
inline std::string writeSlideHand(const std::filesystem::path& dir, const std::string& name, bool mimic = false, double travel = 0.05) {
  std::ofstream(dir / (name + ".urdf")) << "<robot name=\"" << name << R"(">
  <link name="palm"><collision><origin xyz="0 0 0.01"/><geometry><box size="0.12 0.04 0.02"/></geometry></collision></link>
  <link name="left_tip"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <link name="right_tip"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <joint name="left" type="prismatic"><parent link="palm"/><child link="left_tip"/>
    <origin xyz="-0.05 0 0.1"/><axis xyz="1 0 0"/><limit lower="0" upper=")" << travel << R"(" effort="10" velocity="1"/></joint>
  <joint name="right" type="prismatic"><parent link="palm"/><child link="right_tip"/>
    <origin xyz="0.05 0 0.1"/><axis xyz="-1 0 0"/><limit lower="0" upper=")" << travel << R"(" effort="10" velocity="1"/>)"
                                                << (mimic ? "\n    <mimic joint=\"left\" multiplier=\"1\" offset=\"0\"/>" : "") << R"(</joint>
</robot>
)";
  std::ofstream(dir / "hand.yaml") << "name: " << name << "\nurdf: " << name << R"(.urdf
palm_link: palm
fingers:
  - {name: left, tip_link: left_tip, tip_offset: [0, 0, 0], tip_radius: 0.01}
  - {name: right, tip_link: right_tip, tip_offset: [0, 0, 0], tip_radius: 0.01}
)";
  return (dir / "hand.yaml").string();
}

}  // namespace graspgen::test
