#pragma once
// Adds the seconds a scope takes to a stage's counter (the per-stage figures of the summary).
#include <chrono>

namespace graspgen {

class StageTimer {
 public:
  explicit StageTimer(double& acc) : acc_(acc), t0_(std::chrono::steady_clock::now()) {}
  ~StageTimer() { acc_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  double& acc_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace graspgen
