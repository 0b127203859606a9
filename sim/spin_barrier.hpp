// A barrier for the threads of one OpenMP team that waits by spinning on one cache line.
// The step of a world with every grain awake passes two barriers inside one parallel
// region. libgomp's barrier makes a futex system call every time, even for a team of one,
// and costs 1.2 us for one thread and 1.5-2.2 us for two on the benchmark machine; this one
// costs 0.3-0.6 us for two, a few percent of a two-thread step of 40-70 us
// (docs/performance.md, sections 5.1 and 6).
//
// It spins with the CPU's pause hint for about 20 us (the waits of a step are a few us),
// then yields the core on every further check, so a team with more threads than free cores
// still moves on: a waiter never holds the core a late thread needs for long.
//
// Every thread of the team must call wait() the same number of times. A thread's writes
// before wait() are visible to every thread after it (release by each arrival, acquire by
// the last; release of the new generation, acquire by the waiters).
#pragma once
#include <atomic>
#include <thread>

namespace chainscope::sim {

class SpinBarrier {
 public:
  explicit SpinBarrier(int threads) : threads_(threads) {}
  SpinBarrier(const SpinBarrier&) = delete;
  SpinBarrier& operator=(const SpinBarrier&) = delete;

  void wait() {
    // Read before arriving: the generation cannot move on until this thread has arrived.
    const unsigned generation = generation_.load(std::memory_order_relaxed);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == threads_) {
      arrived_.store(0, std::memory_order_relaxed);
      generation_.store(generation + 1, std::memory_order_release);
      return;
    }
    for (long spin = 0; generation_.load(std::memory_order_acquire) == generation; ++spin) {
      if (spin < kSpins)
        pause();
      else
        std::this_thread::yield();
    }
  }

 private:
  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  static constexpr long kSpins = 1000;  // about 20 us (a pause takes about 21 ns on the benchmark machine)
  const int threads_;
  // Separate cache lines: arrivals do not disturb the line the waiters spin on.
  alignas(64) std::atomic<int> arrived_{0};
  alignas(64) std::atomic<unsigned> generation_{0};
};

}  // namespace chainscope::sim
