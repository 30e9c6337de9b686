#pragma once
// Outputs are written to a temporary file beside the target and renamed into place, so an
// interrupted run leaves the old file or none, never half a file.
#include <filesystem>
#include <string>

namespace graspgen {

// writes content to path atomically; creates the parent folder; throws Error naming the path
void writeFileAtomic(const std::filesystem::path& path, const std::string& content);

// reads a whole file; throws Error naming the path when it cannot be read
std::string readFile(const std::filesystem::path& path);

}  // namespace graspgen
