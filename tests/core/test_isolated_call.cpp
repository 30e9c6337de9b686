// runIsolated: whatever the work does in its child process, this process gets an answer.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <new>
#include <thread>
#include <vector>

#include "graspgen/core/error.hpp"
#include "graspgen/core/isolated_call.hpp"

using namespace graspgen;

namespace {
IsolationLimits quick() {
  IsolationLimits l;
  l.cpu_seconds = 1.0;
  l.wall_seconds = 4.0;
  return l;
}
}  // namespace

TEST(IsolatedCall, ReturnsLargeResultBytesExactly) {
  // larger than a pipe's buffer: the parent must read while the child writes
  std::string big(5 << 20, '\0');
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>(i * 7919 % 251);
  const IsolatedResult r = runIsolated([&] { return big; }, quick());
  ASSERT_EQ(r.outcome, IsolatedOutcome::Ok) << r.detail;
  EXPECT_TRUE(r.bytes == big);
}

TEST(IsolatedCall, ChildStateDoesNotLeakIntoParent) {
  int x = 1;
  const IsolatedResult r = runIsolated([&] { x = 2; return std::string("ok"); }, quick());
  EXPECT_EQ(r.outcome, IsolatedOutcome::Ok);
  EXPECT_EQ(r.bytes, "ok");
  EXPECT_EQ(x, 1);
}

TEST(IsolatedCall, ErrorIsRethrownWithItsFields) {
  try {
    runIsolated([]() -> std::string { throw Error("f.stl", "face 3", "expected x, got y", "fix it"); }, quick());
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "f.stl");
    EXPECT_EQ(e.where(), "face 3");
    EXPECT_EQ(e.problem(), "expected x, got y");
    EXPECT_EQ(e.fix(), "fix it");
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
  }
  try {
    runIsolated([]() -> std::string { throw Error("", "", "broken", "", ErrorKind::Internal); }, quick());
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Internal);
  }
}

TEST(IsolatedCall, CrashIsAnAnswer) {
  const IsolatedResult r = runIsolated([]() -> std::string { ::raise(SIGSEGV); return "unreached"; }, quick());
  EXPECT_EQ(r.outcome, IsolatedOutcome::Crashed);
  EXPECT_NE(r.detail.find("signal 11"), std::string::npos) << r.detail;
  const IsolatedResult a = runIsolated([]() -> std::string { std::abort(); }, quick());
  EXPECT_EQ(a.outcome, IsolatedOutcome::Crashed);
  const IsolatedResult e = runIsolated([]() -> std::string { ::_exit(7); }, quick());
  EXPECT_EQ(e.outcome, IsolatedOutcome::Crashed);
  EXPECT_EQ(e.detail, "exit status 7");
}

TEST(IsolatedCall, EndlessLoopEndsAtTheCpuBudget) {
  const auto t0 = std::chrono::steady_clock::now();
  const IsolatedResult r = runIsolated([]() -> std::string {
    volatile unsigned long n = 0;
    for (;;) n = n + 1;
  }, quick());
  EXPECT_EQ(r.outcome, IsolatedOutcome::TimedOut);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 4.5);
}

TEST(IsolatedCall, BlockedChildEndsAtTheWallBudget) {
  IsolationLimits l = quick();
  l.wall_seconds = 0.5;
  const auto t0 = std::chrono::steady_clock::now();
  const IsolatedResult r = runIsolated([]() -> std::string {
    ::pause();  // blocks without using CPU, like a read from a FIFO
    return "unreached";
  }, l);
  EXPECT_EQ(r.outcome, IsolatedOutcome::TimedOut);
  EXPECT_EQ(r.detail, "wall-time budget");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 3.0);
}

TEST(IsolatedCall, OutOfMemoryIsAnAnswer) {
  const IsolatedResult r = runIsolated([]() -> std::string { throw std::bad_alloc(); }, quick());
  EXPECT_EQ(r.outcome, IsolatedOutcome::OutOfMemory);
  if (sanitizerBuild()) return;  // RLIMIT_AS is not applied there (see isolated_call.hpp)
  IsolationLimits l = quick();
  l.memory_bytes = 64ull << 20;
  const IsolatedResult m = runIsolated([]() -> std::string {
    std::vector<std::vector<char>> hog;
    for (int i = 0; i < 64; ++i) hog.emplace_back(16 << 20, 'x');  // 1 GiB in 16 MiB steps
    return std::to_string(hog.size());
  }, l);
  EXPECT_EQ(m.outcome, IsolatedOutcome::OutOfMemory);
}

TEST(IsolatedCall, OtherExceptionIsFailedWithItsText) {
  const IsolatedResult r = runIsolated([]() -> std::string { throw std::runtime_error("parser gave up"); }, quick());
  EXPECT_EQ(r.outcome, IsolatedOutcome::Failed);
  EXPECT_EQ(r.detail, "parser gave up");
}

TEST(IsolatedCall, WorksFromSeveralThreadsAtOnce) {
  std::vector<std::thread> threads;
  std::vector<std::string> got(4);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] { got[t] = runIsolated([t] { return std::to_string(t * t); }, quick()).bytes; });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(got[t], std::to_string(t * t));
}
