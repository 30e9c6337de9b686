#include "graspgen/core/atomic_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "graspgen/core/error.hpp"
#include "graspgen/core/output_set.hpp"

namespace graspgen {

void writeFileAtomic(const std::filesystem::path& path, const std::string& content) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  if (ec) throw Error(path.string(), {}, "cannot create folder: " + ec.message(), "check the output path and permissions");
  const fs::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  // SIGINT/SIGTERM remove it (installSignalCleanup); a failure removes it here
  struct Registered {
    int slot;
    ~Registered() { unregisterTemporary(slot); }
  } registered{registerTemporary(tmp.string())};
  {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw Error(path.string(), {}, "cannot open for writing", "check the output path and permissions");
    const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size() &&
                    std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
    std::fclose(f);
    if (!ok) {
      fs::remove(tmp, ec);
      throw Error(path.string(), {}, "write failed (disk full?)", "free disk space or choose another --out");
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(path.string(), {}, "cannot move the finished file into place", "check permissions");
  }
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), {}, "cannot read file (missing or unreadable)", "check the path");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace graspgen
