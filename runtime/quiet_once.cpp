// pthread_once for the apart program and the benchmarks (CMake apart_fast_runtime), in place of
// glibc's. CGAL 5.5's lazy exact kernel guards each number's exact value with std::call_once,
// which libstdc++ runs on pthread_once, and glibc's ends every first call with a futex wake, a
// system call, whether or not a thread waits: on this machine's virtual CPUs that was a fifth of
// the time of the joints stage and of the cone unions (docs/dependencies.md). Here a thread that
// finds the work done returns at once, the one that does it wakes others only where one waits,
// and an exception thrown by the init routine leaves the flag unset and passes on, as
// std::call_once requires. Executables only: a library, the Python module or a host program
// keeps its own (as with mimalloc).
#include <pthread.h>

#include <atomic>
#include <condition_variable>
#include <mutex>

namespace {

enum : int { kNotRun = 0, kRunning = 1, kDone = 2 };

std::mutex waiting_lock;
std::condition_variable finished;
std::atomic<int> waiters{0};
std::atomic<unsigned long> once_calls{0};

std::atomic<int>& state_of(pthread_once_t* control) {
  static_assert(sizeof(pthread_once_t) == sizeof(std::atomic<int>) && std::atomic<int>::is_always_lock_free);
  return *reinterpret_cast<std::atomic<int>*>(control);
}

// After the state left kRunning: wake the threads that wait (seq_cst on both sides: either this
// thread sees a waiter, or the waiter sees the new state before it sleeps).
void settle(std::atomic<int>& state, int to) {
  state.store(to, std::memory_order_seq_cst);
  if (waiters.load(std::memory_order_seq_cst) == 0) return;
  { std::lock_guard<std::mutex> hold(waiting_lock); }
  finished.notify_all();
}

}  // namespace

// How many times this pthread_once was entered (the test checks that it is the one called).
extern "C" unsigned long apart_quiet_once_calls() { return once_calls.load(); }

extern "C" int pthread_once(pthread_once_t* control, void (*init)(void)) {
  once_calls.fetch_add(1, std::memory_order_relaxed);
  std::atomic<int>& state = state_of(control);
  for (;;) {
    int seen = state.load(std::memory_order_acquire);
    if (seen == kDone) return 0;
    if (seen == kNotRun && state.compare_exchange_strong(seen, kRunning, std::memory_order_acquire)) {
      try {
        init();
      } catch (...) {
        settle(state, kNotRun);
        throw;
      }
      settle(state, kDone);
      return 0;
    }
    waiters.fetch_add(1, std::memory_order_seq_cst);
    {
      std::unique_lock<std::mutex> hold(waiting_lock);
      finished.wait(hold, [&] { return state.load(std::memory_order_seq_cst) != kRunning; });
    }
    waiters.fetch_sub(1, std::memory_order_seq_cst);
  }
}
