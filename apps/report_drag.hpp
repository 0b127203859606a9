// The drag report (docs/analyses.md, sections 8 and 10): an EventSink writing
//   DIR/drag/drag.csv          time, fx, fy, magnitude, force_max   (every drag sample)
//   DIR/drag/drag_summary.csv  window_start, window_end, mean, stderr, std, max,
//                              intruder_floor_friction, samples
// a table on stdout and DIR/drag/drag.png (F_D(t), the window shaded, the mean dashed).
// The window is given, or the one in which the intruder's centre is in the ROI's x-range
// (from the intruder's positions in the analysed frames, or from its path when the run
// file holds no positions); its start and end in the summary are those of the first and
// last drag sample inside it. Same bytes in-situ and offline.
#pragma once
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "sim/io/csv_writer.hpp"
#include "graph/regions.hpp"
#include "graph/time_window.hpp"
#include "sim/model/event_sink.hpp"

namespace chainscope::apps {

struct DragOptions {
  std::optional<graph::TimeWindow> window;  // nullopt: the intruder's centre in the ROI's x-range
  double roi_fraction = 0.4;                // the ROI of the default window
  std::size_t stride = 1;                   // frames used for the intruder's trajectory
  bool print_table = true;
  bool figures = true;
};

class DragReport final : public sim::EventSink {
 public:
  DragReport(const DragOptions& options, std::filesystem::path out_dir);
  void on_start(const sim::RunInfo& info) override;
  void on(const sim::FrameReady& e) override;
  void on(const sim::DragSampled& e) override;
  void on_finish() override;
  std::size_t samples() const { return samples_.size(); }

 private:
  DragOptions options_;
  std::filesystem::path out_dir_, folder_;
  sim::RunInfo info_;
  graph::Box roi_;
  std::int64_t intruder_ = -1;
  sim::CsvWriter csv_;
  std::vector<sim::DragSample> samples_;
  std::vector<double> frame_times_, intruder_x_;
  bool started_ = false, finished_ = false;
};

std::unique_ptr<sim::EventSink> make_drag_report(const DragOptions& options, std::filesystem::path out_dir);

}  // namespace chainscope::apps
