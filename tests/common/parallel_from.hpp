// A guard for tests whose worlds are small: every loop runs in parallel from `items` on,
// and the threshold and OpenMP's thread count are put back when the guard goes.
#pragma once
#include <omp.h>

#include <cstdint>

#include "sim/world.hpp"

namespace chainscope::testing {

class ParallelFrom {
 public:
  explicit ParallelFrom(std::int64_t items) : items_(sim::World::parallel_min()), threads_(omp_get_max_threads()) {
    sim::World::set_parallel_min(items);
  }
  ParallelFrom(const ParallelFrom&) = delete;
  ParallelFrom& operator=(const ParallelFrom&) = delete;
  ~ParallelFrom() {
    sim::World::set_parallel_min(items_);
    omp_set_num_threads(threads_);
  }

 private:
  std::int64_t items_;
  int threads_;
};

}  // namespace chainscope::testing
