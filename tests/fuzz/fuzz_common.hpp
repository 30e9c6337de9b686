#pragma once
// Shared by the libFuzzer harnesses (tests/fuzz/fuzz_*.cpp): a private temporary folder per
// process, and the rule every harness checks: a reader either returns or throws graspgen::Error
// of kind BadInput. Anything else (another exception, an internal error, a crash, a hang) is a
// finding. Built two ways: with -fsanitize=fuzzer (scripts/fuzz.sh) and with fuzz_replay.cpp's
// main, which runs the corpus and regression files as an ordinary test.
#include <stdlib.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "graspgen/core/error.hpp"

namespace fuzz {

inline const std::string& tempDir() {
  static const std::string dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string t = std::string(base && *base ? base : "/tmp") + "/graspgen_fuzz_XXXXXX";
    if (!::mkdtemp(&t[0])) std::abort();
    return t;
  }();
  return dir;
}

inline std::string writeFile(const std::string& name, const char* data, std::size_t size) {
  const std::string p = tempDir() + "/" + name;
  std::FILE* f = std::fopen(p.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return p;
}

// the input of a harness of a sealed file (grasp list, shard part): the bytes after the first;
// when that byte is odd, everything from the last line starting with `closing` on is dropped and
// reseal(text) appends a valid closing line, so the fuzzer also reaches the body behind the digest
template <typename Reseal>
std::string sealedInput(const std::uint8_t* data, std::size_t size, const std::string& closing, Reseal&& reseal) {
  std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] & 1) {
    const std::size_t at = text.rfind("\n" + closing);
    if (at != std::string::npos) text.resize(at + 1);
    reseal(text);
  }
  return text;
}

// runs f; a BadInput Error is the expected answer to bad input, anything else aborts
template <typename F>
void expectReturnOrBadInput(F&& f) {
  try {
    f();
  } catch (const graspgen::Error& e) {
    if (e.kind() != graspgen::ErrorKind::BadInput) {
      std::fprintf(stderr, "fuzz: internal error: %s\n", e.what());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: exception other than graspgen::Error: %s\n", e.what());
    std::abort();
  }
}

}  // namespace fuzz
