// SpinBarrier: no thread passes a barrier before every thread has reached it, and what a
// thread wrote before it is seen by all after it; with more threads than cores too.
#include "sim/parallel/spin_barrier.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

using chainscope::sim::SpinBarrier;

namespace {

// Each round, every thread writes its cell, waits, and checks every other thread's cell of
// that round; a second wait keeps the next round's writes out of the checks. Returns the
// number of stale reads seen.
int stale_reads(int threads, int rounds) {
  SpinBarrier barrier(threads);
  std::vector<long> cell(static_cast<std::size_t>(threads) * 16, -1);  // 16 longs apart: own lines
  std::vector<int> stale(static_cast<std::size_t>(threads), 0);
  int team = 0;
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
#pragma omp single
    team = omp_get_num_threads();
    if (team == threads) {
      for (int r = 0; r < rounds; ++r) {
        cell[static_cast<std::size_t>(t) * 16] = r;
        barrier.wait();
        for (int s = 0; s < threads; ++s)
          if (cell[static_cast<std::size_t>(s) * 16] != r) ++stale[static_cast<std::size_t>(t)];
        barrier.wait();
      }
    }
  }
  if (team != threads) return -1;
  int total = 0;
  for (const int s : stale) total += s;
  return total;
}

}  // namespace

TEST(SpinBarrier, EveryThreadSeesTheRoundOfEveryOther) {
  EXPECT_EQ(stale_reads(2, 4000), 0);
  EXPECT_EQ(stale_reads(3, 1000), 0);
}

TEST(SpinBarrier, MoreThreadsThanCoresStillMoveOn) {
  // Waiters yield their core after a while, so a team larger than the machine finishes.
  const int threads = 4 * omp_get_num_procs();
  EXPECT_EQ(stale_reads(threads, 200), 0);
}

TEST(SpinBarrier, OneThreadPassesAtOnce) { EXPECT_EQ(stale_reads(1, 1000), 0); }
