#pragma once
// One error type for the whole library: which file, where in it, what is wrong, how to fix it.
// Apps print what() and exit 2 for BadInput, 1 for Internal.
#include <atomic>
#include <stdexcept>
#include <string>

namespace graspgen {

enum class ErrorKind { BadInput, Internal };

class Error : public std::runtime_error {
 public:
  // file: the user's file the problem is in (may be empty); where: a YAML line, URDF element...;
  // problem: "expected ..., got ..."; fix: what the user should do (may be empty)
  Error(std::string file, std::string where, std::string problem, std::string fix = {},
        ErrorKind kind = ErrorKind::BadInput);

  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  const std::string& problem() const { return problem_; }
  const std::string& fix() const { return fix_; }
  ErrorKind kind() const { return kind_; }

 private:
  std::string file_, where_, problem_, fix_;
  ErrorKind kind_;
};

// throws Error(kind Internal) when cond is false: for broken invariants, never for user input
void ensure(bool cond, const std::string& what);

// A long computation (planning, robust quality, shake, selection) stops with Cancelled when its
// caller's cancel flag (PlannerOptions::cancel and the like) becomes true: a caller that is told
// to stop (the Python module on Ctrl-C) sets it from another thread. Checked once per frame,
// grasp or base, so the stop takes milliseconds; nothing is written (outputs are staged).
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};
inline bool cancelRequested(const std::atomic<bool>* cancel) { return cancel && cancel->load(std::memory_order_relaxed); }
inline void throwIfCancelled(const std::atomic<bool>* cancel) {
  if (cancelRequested(cancel)) throw Cancelled();
}

}  // namespace graspgen
