// The chain report (docs/chains.md, section 2): bearing chains from the intruder tracked over
// the run, their breaks, creep of their labelled grains and F_D around the breaks. One
// event sink, the same in-situ (`simulate --analyze chains`) and offline
// (`track-chains run.h5`): it reads only the stream's Frame, DragSample and RunInfo, so
// both give the same files byte for byte. At the end it writes DIR/chains/:
//   chains.csv, creep.csv, creep_mean.csv       (the stable columns, then extra ones)
//   creep_extent.csv, breaks.csv, drag_breaks.csv
//   figures (PNG) next to the CSV they are drawn from, and prints a summary on stdout.
#pragma once
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "sim/model/event_sink.hpp"
#include "tracking/break_drag.hpp"
#include "tracking/chain_tracker.hpp"
#include "tracking/creep.hpp"

namespace chainscope::apps {

struct ChainReportOptions {
  tracking::ChainTrackerOptions tracker;  // theta_max, n_min, force, min lifetime, stride, window
  tracking::CreepOptions creep;           // fractions, still threshold
  tracking::BreakDragOptions drag;        // window around breaks
  // Chain of the per-chain figures; default: the longest-lived broken chain (ties: more
  // grains, then the lower id), or the longest-lived chain if none broke.
  std::optional<std::uint64_t> chain;
  bool figures = true;
  bool print_summary = true;  // on stdout at the end
};

// Factory for in-situ use: subscribe the result to the simulator's event bus. Creates
// DIR/chains/ now (sim::InputError if it cannot) and writes the report at on_finish.
std::unique_ptr<sim::EventSink> make_chain_report(const ChainReportOptions& options, std::filesystem::path out_dir);

// What the report found, for the command's closing line and for tests.
struct ChainReportTotals {
  std::size_t frames_tracked = 0;
  std::size_t chains = 0, broken = 0, alive_at_end = 0;
  std::optional<std::uint64_t> drawn_chain;
  std::string error;  // non-empty if writing the report failed (printed on stderr too)
};

class ChainReport final : public sim::EventSink {
 public:
  ChainReport(const ChainReportOptions& options, std::filesystem::path out_dir);
  ~ChainReport() override;
  void on_start(const sim::RunInfo& info) override;
  void on(const sim::FrameReady& e) override;
  void on(const sim::DragSampled& e) override;
  void on_finish() override;
  const ChainReportTotals& totals() const;
  const std::filesystem::path& folder() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace chainscope::apps
