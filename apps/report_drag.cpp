#include "apps/report_drag.hpp"

#include <fmt/core.h>

#include <cmath>

#include "apps/plot.hpp"
#include "apps/report_options.hpp"
#include "graph/drag_statistics.hpp"
#include "sim/model/errors.hpp"

namespace chainscope::apps {

DragReport::DragReport(const DragOptions& options, std::filesystem::path out_dir)
    : options_(options), out_dir_(std::move(out_dir)) {
  if (options_.stride < 1) throw sim::InputError("drag: the stride must be at least 1");
}

void DragReport::on_start(const sim::RunInfo& info) {
  info_ = info;
  roi_ = graph::Regions(graph::cell_box(info), {3, 3, options_.roi_fraction}).roi();
  intruder_ = info.bodies.intruder_index();
  folder_ = make_report_folder(out_dir_, "drag");
  csv_.open(folder_ / "drag.csv", {"time", "fx", "fy", "magnitude", "force_max"});
  samples_.clear();
  frame_times_.clear();
  intruder_x_.clear();
  started_ = true;
  finished_ = false;
}

void DragReport::on(const sim::FrameReady& e) {
  // The intruder's trajectory gives the default window only.
  if (!started_ || intruder_ < 0 || options_.window || e.frame.index % options_.stride != 0) return;
  frame_times_.push_back(e.frame.time);
  if (!e.frame.position.empty()) {
    intruder_x_.push_back(e.frame.position[2 * static_cast<std::size_t>(intruder_)]);
    return;
  }
  // Stored without positions (output.frames = false): the frame's intruder state (stored,
  // or in an older file where its path puts it), rounded as a stored position is. An older
  // file without its scene cannot say where the intruder was.
  if (info_.scene_toml.empty())
    throw sim::InputError("drag: the run file holds neither positions nor its scene, so the intruder's path is "
                          "unknown; give the averaging window with --window T0:T1");
  intruder_x_.push_back(static_cast<float>(e.frame.intruder_position[0]));
}

void DragReport::on(const sim::DragSampled& e) {
  if (!started_) return;
  const auto& s = e.sample;
  samples_.push_back(s);
  csv_.row(s.time, s.force[0], s.force[1], graph::drag_magnitude(s), s.force_max);
}

void DragReport::on_finish() {
  if (!started_ || finished_) return;
  finished_ = true;
  csv_.close();
  const graph::TimeWindow asked =
      options_.window ? *options_.window : graph::window_inside(frame_times_, intruder_x_, roi_.xmin, roi_.xmax);
  graph::TimeWindow window;  // narrowed to the samples inside
  for (const auto& s : samples_)
    if (asked.contains(s.time)) {
      if (window.empty()) window.start = s.time;
      window.end = s.time;
    }
  const graph::DragStatistics st = graph::drag_statistics(samples_, window, info_.intruder_floor_friction);
  {
    sim::CsvWriter csv(folder_ / "drag_summary.csv", {"window_start", "window_end", "mean", "stderr", "std", "max",
                                                 "intruder_floor_friction", "samples"});
    csv.row(window.start, window.end, st.mean, st.std_error, st.std, st.max, st.intruder_floor_friction, st.samples);
  }
  if (options_.print_table) {
    fmt::print("drag: {} samples", samples_.size());
    if (st.samples == 0) {
      fmt::print("; none in the averaging window{}\n",
                 options_.window ? "" : " (the intruder's centre never was in the ROI's x-range; try --window T0:T1)");
    } else {
      fmt::print("; window t = {:.4g} .. {:.4g} s ({} samples{})\n", window.start, window.end, st.samples,
                 options_.window ? "" : ", intruder's centre in the ROI's x-range");
      fmt::print("  mean F_D = {:.5g} N +- {:.2g} N (block-averaged stderr)\n", st.mean, st.std_error);
      fmt::print("  std      = {:.5g} N, max = {:.5g} N\n", st.std, st.max);
    }
    fmt::print("  intruder floor friction mu_iw m_int g = {:.5g} N (not part of F_D)\n", st.intruder_floor_friction);
    fmt::print("files: {}\n", folder_.string());
  }
  if (options_.figures && !samples_.empty()) {
    plot::Figure fig(1, 1, 1100, 560);
    auto& ax = fig.panel(0, 0);
    ax.title = "Drag on the intruder F_D(t) = |sum of grain forces| (shaded: averaging window)";
    ax.xlabel = "t (s)";
    ax.ylabel = "F_D (N)";
    std::vector<double> t, f;
    t.reserve(samples_.size());
    f.reserve(samples_.size());
    for (const auto& s : samples_) t.push_back(s.time), f.push_back(graph::drag_magnitude(s));
    auto& line = ax.add_line("F_D", std::move(t), std::move(f));
    line.width = 1.0;
    if (!window.empty()) {
      ax.spans.push_back({window.start, window.end, plot::kWindowShade, "window"});
      ax.add_hline(fmt::format("mean {:.3g} N", st.mean), st.mean, plot::kPalette[1]);
    }
    plot::save(fig, folder_ / "drag.png");
  }
}

std::unique_ptr<sim::EventSink> make_drag_report(const DragOptions& options, std::filesystem::path out_dir) {
  return std::make_unique<DragReport>(options, std::move(out_dir));
}

}  // namespace chainscope::apps
