#pragma once
// A fresh scratch folder per call (mkdtemp under $TMPDIR or /tmp), removed when the test process
// ends: tests running in parallel (ctest -j, one process per test) never share a path such as
// one bad.yaml or one workspace cache.
#include <stdlib.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace graspgen::test {

inline std::filesystem::path scratchDir(const std::string& tag) {
  static std::mutex mutex;
  static std::vector<std::string> made;
  std::lock_guard<std::mutex> lock(mutex);
  std::string t = (std::filesystem::temp_directory_path() / ("graspgen_" + tag + "_XXXXXX")).string();
  if (!::mkdtemp(&t[0])) std::abort();
  if (made.empty())
    std::atexit([] {
      std::error_code ec;
      for (const auto& d : made) std::filesystem::remove_all(d, ec);
    });
  made.push_back(t);
  return t;
}

}  // namespace graspgen::test
