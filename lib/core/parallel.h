// Runs independent jobs 0..n-1 on all cores. Each job writes only its own slot, so results do
// not depend on the number of threads or on scheduling. The first exception (by job order among
// those thrown) is rethrown after all threads have stopped.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace apart {

inline size_t default_threads() { return std::max<size_t>(1, std::thread::hardware_concurrency()); }

template <class Job>
void parallel_for(size_t n, Job job, size_t threads = 0) {
  threads = std::clamp<size_t>(threads ? threads : default_threads(), 1, std::max<size_t>(n, 1));
  std::atomic<size_t> next = 0;
  std::mutex failure;
  size_t failed_at = n;
  std::exception_ptr error;
  auto work = [&] {
    for (size_t i; (i = next++) < n;) {
      try {
        job(i);
      } catch (...) {
        std::lock_guard lock(failure);
        if (i < failed_at) failed_at = i, error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace apart
