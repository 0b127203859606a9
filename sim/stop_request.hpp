// A request to stop a run at the next step boundary, e.g. from a signal handler: a
// lock-free atomic, so setting it is async-signal-safe. Simulation checks it between
// blocks of steps (at most 1024 apart) and throws Stopped, after delivering every step
// done (sim/simulation.hpp).
#pragma once
#include <atomic>

namespace chainscope::sim {

class StopRequest {
 public:
  static_assert(std::atomic<int>::is_always_lock_free);
  // `signal`: the number of the signal that asked (> 0).
  void request(int signal) noexcept { signal_.store(signal, std::memory_order_relaxed); }
  bool requested() const noexcept { return signal_.load(std::memory_order_relaxed) != 0; }
  int signal() const noexcept { return signal_.load(std::memory_order_relaxed); }

 private:
  std::atomic<int> signal_{0};
};

}  // namespace chainscope::sim
