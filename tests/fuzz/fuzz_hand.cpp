// libFuzzer harness: hand.yaml + URDF (hand_loader.cpp, urdf_reader.cpp, urdfdom). The input is
// hand.yaml, a line '%%URDF%%', then the URDF (written as hand.urdf beside it; a box mesh
// 'box.obj' is there too for <mesh> elements).
#include <cstring>

#include "fuzz_common.hpp"
#include "graspgen/hand/hand_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool once = [] {
    static const char box[] =
        "v 0 0 0\nv 0.01 0 0\nv 0 0.01 0\nv 0.01 0.01 0\nv 0 0 0.01\nv 0.01 0 0.01\nv 0 0.01 0.01\nv 0.01 0.01 0.01\n"
        "f 1 3 2\nf 2 3 4\nf 5 6 7\nf 6 8 7\nf 1 2 5\nf 2 6 5\nf 3 7 4\nf 4 7 8\nf 1 5 3\nf 3 5 7\nf 2 4 6\nf 4 8 6\n";
    fuzz::writeFile("box.obj", box, std::strlen(box));
    return true;
  }();
  (void)once;
  const std::string s(reinterpret_cast<const char*>(data), size);
  const std::string sep = "%%URDF%%\n";
  const std::size_t at = s.find(sep);
  const std::string yaml = at == std::string::npos ? s : s.substr(0, at);
  const std::string urdf = at == std::string::npos ? std::string() : s.substr(at + sep.size());
  fuzz::writeFile("hand.urdf", urdf.data(), urdf.size());
  const std::string p = fuzz::writeFile("hand.yaml", yaml.data(), yaml.size());
  fuzz::expectReturnOrBadInput([&] { graspgen::loadHand(p); });
  return 0;
}
