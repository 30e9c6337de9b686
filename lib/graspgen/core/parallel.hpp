#pragma once
// Work over independent items on a few threads: the items are taken in index order from a shared
// counter, each thread with its own scratch, so a result depends only on its item (same bytes for
// any thread count).
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

#include "graspgen/core/error.hpp"

namespace graspgen {

// threads <= 0: every core; never more threads than items (at least one)
inline int workerCount(int threads, std::size_t items) {
  const int t = threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
  return int(std::min<std::size_t>(std::size_t(t), std::max<std::size_t>(1, items)));
}

// body(scratch, i) for every i in [0, n), on workerCount(threads, n) threads, each with its own
// scratch = make_scratch(); once *cancel is set no item is started and Cancelled is thrown
template <class MakeScratch, class Body>
void parallelFor(std::size_t n, int threads, const std::atomic<bool>* cancel, MakeScratch make_scratch, Body body) {
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    auto scratch = make_scratch();
    for (std::size_t i = next++; i < n && !cancelRequested(cancel); i = next++) body(scratch, i);
  };
  const int t = workerCount(threads, n);
  if (t == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int k = 0; k < t; ++k) pool.emplace_back(work);
    for (auto& th : pool) th.join();
  }
  throwIfCancelled(cancel);  // some items were not done
}

}  // namespace graspgen
