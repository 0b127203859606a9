#include "tracking/break_drag.hpp"

#include <fmt/core.h>

#include <cmath>
#include <limits>

#include "sim/model/errors.hpp"

namespace chainscope::tracking {

void BreakDragOptions::validate() const {
  if (!(window >= 0.0) || std::isinf(window))
    throw sim::InputError(fmt::format("drag window {} s is out of range: use a value >= 0 (0: 0.2 t_c)", window));
}

double drag_magnitude(const sim::DragSample& s) { return std::hypot(s.force[0], s.force[1]); }

BreakDragCollector::BreakDragCollector(BreakDragOptions options) : options_(options) { options_.validate(); }

void BreakDragCollector::on_start(const sim::RunInfo& info) {
  motion_.reset(info);
  d_g_ = info.geometry.mean_grain_diameter();
  window_ = options_.window;
  fixed_ = false;
  recent_.clear();
  breaks_.clear();
  first_open_ = 0;
}

void BreakDragCollector::on(const sim::DragSampled& e) {
  recent_.push_back(e.sample);
  for (std::size_t i = first_open_; i < breaks_.size(); ++i) {
    auto& b = breaks_[i];
    if (b.complete) continue;
    if (e.sample.time <= b.broken_time + window_) b.samples.push_back(e.sample);
    if (e.sample.time >= b.broken_time + window_) b.complete = true;
  }
  while (first_open_ < breaks_.size() && breaks_[first_open_].complete) finalize(breaks_[first_open_++]);
}

void BreakDragCollector::on(const FrameTracked& e) {
  // By default 0.2 t_c, t_c = d_g / V0 with V0 the intruder's mean speed over the frames
  // so far, until the first break fixes it for every break (for the speed drive, V0 from
  // the first frame on).
  motion_.see(e.frame);
  if (!(options_.window > 0.0) && !fixed_) {
    const double v0 = motion_.mean_speed();
    window_ = v0 > 0.0 ? 0.2 * (d_g_ / v0) : 0.0;
  }
  // A break found later has last_time >= this frame's time: older samples are not needed.
  const double keep_from = e.frame.time - window_;
  while (!recent_.empty() && recent_.front().time < keep_from) recent_.pop_front();
}

void BreakDragCollector::on(const ChainBroken& e) {
  fixed_ = true;
  BreakDrag b;
  b.chain = e.chain.id;
  b.broken_link = e.chain.broken_link().value_or(0);
  b.orientation = e.chain.orientation;
  b.last_time = e.chain.last_time;
  b.broken_time = *e.chain.broken_time;
  b.window = window_;
  for (const auto& s : recent_)
    if (s.time >= b.last_time - window_ && s.time <= b.broken_time + window_) b.samples.push_back(s);
  b.complete = !b.samples.empty() && b.samples.back().time >= b.broken_time + window_;
  breaks_.push_back(std::move(b));
  // Every break has the same window, so breaks complete in the order they are detected.
  while (first_open_ < breaks_.size() && breaks_[first_open_].complete) finalize(breaks_[first_open_++]);
}

void BreakDragCollector::on_finish() {
  for (std::size_t i = first_open_; i < breaks_.size(); ++i) finalize(breaks_[i]);
  first_open_ = breaks_.size();
}

void BreakDragCollector::finalize(BreakDrag& b) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double before = 0.0, after = 0.0;
  std::size_t n_before = 0, n_after = 0;
  double best_last = std::numeric_limits<double>::infinity(), best_broken = best_last;
  b.fd_last = b.fd_broken = nan;
  for (const auto& s : b.samples) {
    const double f = drag_magnitude(s);
    if (s.time <= b.last_time) { before += f; ++n_before; }
    if (s.time >= b.broken_time) { after += f; ++n_after; }
    // Nearest sample; ties go to the earlier one (samples arrive in time order).
    if (std::abs(s.time - b.last_time) < best_last) { best_last = std::abs(s.time - b.last_time); b.fd_last = f; }
    if (std::abs(s.time - b.broken_time) < best_broken) { best_broken = std::abs(s.time - b.broken_time); b.fd_broken = f; }
  }
  b.fd_before_mean = n_before ? before / static_cast<double>(n_before) : nan;
  b.fd_after_mean = n_after ? after / static_cast<double>(n_after) : nan;
}

}  // namespace chainscope::tracking
