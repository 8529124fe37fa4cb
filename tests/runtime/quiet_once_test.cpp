// runtime/quiet_once.cpp, the pthread_once of the apart program and the benchmarks: what
// std::call_once promises, on many threads, with a slow init others wait for, and with an init
// that throws (the flag stays unset and the next call runs it again).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

extern "C" unsigned long apart_quiet_once_calls();

namespace {

TEST(QuietOnce, IsThePthreadOnceStdCallOnceRunsOn) {
  const unsigned long before = apart_quiet_once_calls();
  std::once_flag flag;
  std::call_once(flag, [] {});
  EXPECT_GT(apart_quiet_once_calls(), before);
}

TEST(QuietOnce, EachInitRunsOnceAcrossThreadsAndIsSeenDone) {
  constexpr int kFlags = 2000, kThreads = 6;
  std::vector<std::once_flag> flags(kFlags);
  std::vector<std::atomic<int>> runs(kFlags);
  std::vector<int> values(kFlags, 0);
  std::atomic<int> wrong{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < kFlags; ++k) {
        const int f = (k * 7 + t * 13) % kFlags;  // the threads meet on every flag in other orders
        std::call_once(flags[f], [&] {
          runs[f].fetch_add(1);
          values[f] = f + 1;  // a plain write: the call_once must publish it
        });
        if (values[f] != f + 1) wrong.fetch_add(1);
      }
    });
  for (std::thread& t : threads) t.join();
  for (int f = 0; f < kFlags; ++f) EXPECT_EQ(runs[f].load(), 1) << f;
  EXPECT_EQ(wrong.load(), 0);
}

TEST(QuietOnce, OthersWaitForASlowInit) {
  std::once_flag flag;
  std::atomic<bool> done{false};
  std::atomic<int> early{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      std::call_once(flag, [&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        done = true;
      });
      if (!done) early.fetch_add(1);
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(early.load(), 0);
}

TEST(QuietOnce, AnInitThatThrowsLeavesTheFlagUnset) {
  std::once_flag flag;
  int runs = 0;
  EXPECT_THROW(std::call_once(flag, [&] {
    ++runs;
    throw std::runtime_error("first");
  }), std::runtime_error);
  std::call_once(flag, [&] { ++runs; });
  std::call_once(flag, [&] { ++runs; });
  EXPECT_EQ(runs, 2);
  // And a waiter takes over when the running init throws.
  std::once_flag shared;
  std::atomic<int> attempts{0}, successes{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      try {
        std::call_once(shared, [&] {
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
          if (attempts.fetch_add(1) == 0) throw std::runtime_error("first attempt");
          successes.fetch_add(1);
        });
      } catch (const std::runtime_error&) {
      }
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(attempts.load(), 2);
  EXPECT_EQ(successes.load(), 1);
}

}  // namespace
