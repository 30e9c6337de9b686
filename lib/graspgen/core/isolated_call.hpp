#pragma once
// Runs untrusted work (a third-party parser on a user's file) in a forked child process with a
// CPU-time, wall-time and memory budget, so that a crash, a hang or a runaway allocation there
// ends the child and becomes an answer here, never the end of this process. The child hands its
// result back through a pipe as bytes; a graspgen::Error it throws is rethrown here unchanged.
#include <cstdint>
#include <functional>
#include <string>

namespace graspgen {

struct IsolationLimits {
  double cpu_seconds = 60.0;    // RLIMIT_CPU of the child (SIGXCPU ends it)
  double wall_seconds = 180.0;  // the child is killed after this (it may block, e.g. on a FIFO)
  // extra address space the child may map beyond what it inherits (RLIMIT_AS); 0 = no limit.
  // Not applied in sanitizer builds (their shadow memory reserves terabytes of address space).
  std::uint64_t memory_bytes = 0;
};

enum class IsolatedOutcome { Ok, Crashed, TimedOut, OutOfMemory, Failed };

struct IsolatedResult {
  IsolatedOutcome outcome = IsolatedOutcome::Failed;
  std::string bytes;     // Ok: what work() returned
  std::string detail;    // Crashed: "signal 11 (Segmentation fault)" or "exit status 1"; Failed: the exception's text
};

// work() runs in the child; it returns the result bytes or throws. An Error it throws is rethrown
// in the caller; std::bad_alloc gives OutOfMemory; another exception gives Failed. The child
// exits with _exit (no atexit handlers, no stdio flush of the parent's buffers), restores the
// default SIGINT/SIGTERM actions and dies with this process. Throws Error (Internal) when no
// child can be started.
IsolatedResult runIsolated(const std::function<std::string()>& work, const IsolationLimits& limits);

// true in a build whose sanitizers make RLIMIT_AS unusable (the limit is then not applied)
bool sanitizerBuild();

}  // namespace graspgen
