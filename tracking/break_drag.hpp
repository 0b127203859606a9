// F_D(t) around each chain break (docs/chains.md, section 1.7): the drag samples in
// [last_time - window, broken_time + window] of every reported broken chain, with the mean
// F_D before (over [last_time - window, last_time]) and after (over
// [broken_time, broken_time + window]). Keeps only the samples a future break can need.
#pragma once
#include <cstdint>
#include <deque>
#include <vector>

#include "sim/model/run_info.hpp"
#include "tracking/chain_events.hpp"
#include "tracking/intruder_motion.hpp"

namespace chainscope::tracking {

struct BreakDragOptions {
  // Half-width of the window, s; 0 means 0.2 t_c, t_c = d_g / V0 (0.33 s in the base case).
  double window = 0.0;
  void validate() const;
};

struct BreakDrag {
  std::uint64_t chain = 0;
  std::uint32_t broken_link = 0;
  ChainOrientation orientation = ChainOrientation::kParallel;
  double last_time = 0.0, broken_time = 0.0;  // s
  double window = 0.0;                        // s, half-width used
  std::vector<sim::DragSample> samples;       // in [last_time - window, broken_time + window]
  // |F_D| in N; NaN when no sample falls in the range.
  double fd_last = 0.0;         // sample nearest last_time
  double fd_broken = 0.0;       // sample nearest broken_time
  double fd_before_mean = 0.0;  // mean over [last_time - window, last_time]
  double fd_after_mean = 0.0;   // mean over [broken_time, broken_time + window]
  bool complete = false;        // the run went on for the whole window after the break
};

double drag_magnitude(const sim::DragSample& s);  // |F_D|, N

class BreakDragCollector final : public ChainListener {
 public:
  explicit BreakDragCollector(BreakDragOptions options = {});
  void on_start(const sim::RunInfo& info) override;
  void on(const sim::DragSampled& e) override;
  void on(const FrameTracked& e) override;
  void on(const ChainBroken& e) override;
  void on_finish() override;

  double window() const { return window_; }  // s, the half-width in use
  // Every reported break, in the order the breaks happened; final after on_finish.
  const std::vector<BreakDrag>& breaks() const { return breaks_; }

 private:
  void finalize(BreakDrag& b) const;
  BreakDragOptions options_;
  IntruderMotion motion_;
  double d_g_ = 0.0;
  bool fixed_ = false;  // the default window, fixed by the first break
  double window_ = 0.0;
  std::deque<sim::DragSample> recent_;  // samples a break detected later can still need
  std::vector<BreakDrag> breaks_;
  std::size_t first_open_ = 0;           // breaks_[first_open_..] still collect samples
};

}  // namespace chainscope::tracking
