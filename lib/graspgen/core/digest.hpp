#pragma once
// FNV-1a 64: the content digest of job inputs and part files (fast, dependency-free; it guards
// against accidents such as a foreign or cut file, not against forgery).
#include <cstdint>
#include <string>

namespace graspgen {

std::uint64_t fnv1a64(const std::string& bytes, std::uint64_t h = 0xcbf29ce484222325ULL);
// 16 lower-case hex digits
std::string hex16(std::uint64_t v);

}  // namespace graspgen
