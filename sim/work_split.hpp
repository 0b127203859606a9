// How a parallel loop over n items is cut into one contiguous range per thread. The ranges
// follow the speed each thread showed on the previous calls (items per second), because the
// cores of a shared machine are rarely equally fast (on the benchmark machine one of the
// two runs the same step up to 1.5x slower; docs/performance.md, section 5.1). Contiguous
// ranges keep each core's data in its own cache from step to step, which a dynamic schedule
// loses.
//
// No result may depend on the split: the loops that use it either treat every item on its
// own, or gather per-thread output in thread order, which is the serial order for any cut.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

namespace chainscope::sim {

class WorkSplit {
 public:
  // Prepares the shares of `threads` threads (equal shares when the count changes). One
  // thread takes everything and leaves the learned shares alone, so a loop that runs
  // serially on some calls (little work) keeps its split for the next parallel one.
  void start(int threads) {
    serial_ = threads == 1;
    if (!serial_ && static_cast<int>(share_.size()) != threads) {
      share_.assign(static_cast<std::size_t>(threads), 1.0 / threads);
      seconds_.assign(static_cast<std::size_t>(threads), Seconds{});
      speed_.assign(static_cast<std::size_t>(threads), 0.0);
    }
  }
  // Range [begin, end) of thread `t` over n items.
  void range(int t, std::int64_t n, std::int64_t& begin, std::int64_t& end) const {
    if (serial_) {
      begin = 0;
      end = n;
      return;
    }
    double before = 0.0;
    for (int s = 0; s < t; ++s) before += share_[static_cast<std::size_t>(s)];
    const double upto = before + share_[static_cast<std::size_t>(t)];
    begin = cut(before, n);
    end = t + 1 == static_cast<int>(share_.size()) ? n : std::max(begin, cut(upto, n));
  }
  // Thread t took this long for its range (called by each thread in the region).
  void record(int t, double seconds) {
    if (!serial_) seconds_[static_cast<std::size_t>(t)].value = seconds;
  }
  // After the region: move the shares a step towards equal times. Shares never fall below
  // a tenth of an equal share, so a thread that was stalled once gets work again.
  void finish() {
    const std::size_t nt = share_.size();
    if (serial_ || nt < 2) return;
    double total = 0.0;
    for (std::size_t t = 0; t < nt; ++t) {
      if (!(seconds_[t].value > 0.0)) return;  // a thread without a timing: keep the split
      speed_[t] = share_[t] / seconds_[t].value;
      total += speed_[t];
    }
    double sum = 0.0;
    for (std::size_t t = 0; t < nt; ++t) {
      share_[t] = (1.0 - kRate) * share_[t] + kRate * speed_[t] / total;
      sum += share_[t];
    }
    // Normalise, then lift shares below the floor to it and take the difference from the
    // others in proportion.
    const double floor = 0.1 / static_cast<double>(nt);
    double deficit = 0.0, rest = 0.0;
    for (double& s : share_) {
      s /= sum;
      if (s < floor) {
        deficit += floor - s;
        s = floor;
      } else {
        rest += s;
      }
    }
    if (deficit > 0.0)
      for (double& s : share_)
        if (s > floor) s -= deficit * s / rest;
  }
  double share(int t) const { return share_[static_cast<std::size_t>(t)]; }
  // Walks thread t's range [begin, end) of a loop whose items are independent: calls
  // body(b, e, descending) on its pieces. Every thread but the last walks the last
  // kDownTail items of its range from the top down, so that at each cut both threads'
  // streams start at the cut and move away from it. A stream that runs up to a cut makes
  // the hardware prefetcher fetch lines past it, lines of the next thread, which that
  // thread must then take back. With the tail the two-thread step of the relaxed base-case
  // packing is about 7 % faster (BM_StepThreads); on a dense packing, whose finish gathers
  // forces for every grain, about 3 % slower (docs/performance.md, section 6).
  template <class Body>
  static void walk(int t, int threads, std::int64_t begin, std::int64_t end, Body&& body) {
    const std::int64_t tail = t + 1 < threads ? std::min(kDownTail, end - begin) : 0;
    if (end - tail > begin) body(begin, end - tail, false);
    if (tail > 0) body(end - tail, end, true);
  }
  // 512 items: 4 KB of each array of doubles.
  static constexpr std::int64_t kDownTail = 512;

 private:
  // Cut points fall on multiples of kAlign items (64 bytes of doubles), so that every range
  // starts on the alignment of its arrays. A vectorised loop over a range that starts on an
  // odd item makes its 16-byte accesses misaligned (one in four crosses a cache line),
  // which alone makes a streaming loop about 1.25x slower on that thread
  // (docs/performance.md, section 6).
  static constexpr std::int64_t kAlign = 8;
  static std::int64_t cut(double fraction, std::int64_t n) {
    const auto c = static_cast<std::int64_t>(fraction * static_cast<double>(n) / kAlign + 0.5) * kAlign;
    return std::clamp<std::int64_t>(c, 0, n);
  }
  static constexpr double kRate = 0.05;  // the split follows a change of speed within ~20 calls
  // Each thread writes its timing on a cache line of its own (a line written by two cores
  // in turn crosses between them every time).
  struct alignas(64) Seconds {
    double value = 0.0;
  };
  std::vector<double> share_, speed_;
  std::vector<Seconds> seconds_;
  bool serial_ = false;
};

}  // namespace chainscope::sim
