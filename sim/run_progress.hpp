// How far a run has got: the counters and accumulators of the run loop (sim/simulation.cpp)
// that a checkpoint stores with the world (sim/run_state.hpp) and a resumed run starts from.
#pragma once
#include <cstdint>

namespace chainscope::sim {

struct RunProgress {
  std::int64_t next_step = 1;  // the first step not done yet
  std::int64_t frames = 0;     // frames delivered
  double held_sum = 0.0;       // fraction of grains held, summed over the frames
  // The drag sample being accumulated: sums of F_D over its steps, its largest |F_D|, its steps.
  double acc_x = 0.0, acc_y = 0.0, acc_max = 0.0;
  std::int64_t acc_n = 0;
  double drag_sum = 0.0;  // |F_D| summed over the drag samples delivered
  std::int64_t drag_n = 0;
  std::int64_t idle_frames = 0, idle_contacts = 0;  // speed.frame_skip = false
  // The world's counters when the run began (summaries cover the whole run).
  std::int64_t builds_at_start = 0, awake_at_start = 0, wakes_at_start = 0;
  double wall_seconds = 0.0;  // stepping so far, s

  // Calls v(name, member) for every member, in a fixed order.
  template <class V>
  void visit_state(V& v) {
    v("next_step", next_step);
    v("frames", frames);
    v("held_sum", held_sum);
    v("acc_x", acc_x);
    v("acc_y", acc_y);
    v("acc_max", acc_max);
    v("acc_n", acc_n);
    v("drag_sum", drag_sum);
    v("drag_n", drag_n);
    v("idle_frames", idle_frames);
    v("idle_contacts", idle_contacts);
    v("builds_at_start", builds_at_start);
    v("awake_at_start", awake_at_start);
    v("wakes_at_start", wakes_at_start);
    v("wall_seconds", wall_seconds);
  }
};

}  // namespace chainscope::sim
