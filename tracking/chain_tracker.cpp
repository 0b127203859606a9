#include "tracking/chain_tracker.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/model/errors.hpp"

namespace chainscope::tracking {

void ChainTrackerOptions::validate() const {
  extraction.validate();
  if (stride < 1) throw sim::InputError("stride = 0 is out of range: use 1 (every frame) or more");
  if (std::isnan(t_begin) || std::isnan(t_end) || t_begin > t_end)
    throw sim::InputError(fmt::format("time window {}:{} is empty: use T0:T1 with T0 <= T1 (seconds)", t_begin, t_end));
}

ChainTracker::ChainTracker(ChainTrackerOptions options)
    : options_(options), extractor_((options.validate(), options.extraction)) {}

void ChainTracker::on_start(const sim::RunInfo& info) {
  body_count_ = info.bodies.size();
  intruder_ = info.bodies.intruder_index();
  bodies_ = info.bodies;
  motion_.reset(info);
  d_g_ = info.geometry.mean_grain_diameter();
  alive_.clear();
  next_id_ = 1;
  stats_ = {};
  for (auto* l : listeners_) l->on_start(info);
}

bool ChainTracker::selects(std::size_t index, double time) const {
  return time >= options_.t_begin && time <= options_.t_end && index % options_.stride == 0;
}

void ChainTracker::on(const sim::FrameReady& e) {
  ++stats_.frames_seen;
  motion_.see(e.frame);
  if (selects(e.frame.index, e.frame.time)) track(e.frame);
}

void ChainTracker::on(const sim::DragSampled& e) {
  for (auto* l : listeners_) l->on(e);
}

bool ChainTracker::link_present(const Alive& a, std::size_t link) const {
  const auto& b = a.record.bodies;
  const auto from = link == 0 ? static_cast<std::uint32_t>(intruder_) : b[link - 1];
  return graph::has_bearing_contact(graph_, from, b[link]);
}

namespace {

// True if one list is the start of the other (or they are equal).
bool prefix_related(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  return std::equal(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(n), b.begin());
}

}  // namespace

void ChainTracker::track(const sim::Frame& frame) {
  if (frame.position.size() != 2 * body_count_)
    throw sim::InputError(fmt::format(
        "frame {} has positions for {} bodies, the run has {}: chains need the frames' positions and "
        "contacts (output.frames = true and output.contacts = true)",
        frame.index, frame.position.size() / 2, body_count_));
  const std::size_t tracked_index = stats_.frames_tracked++;
  const std::size_t formed_before = stats_.chains_formed;
  graph_.build(frame, bodies_, options_.network);
  paths_.clear();

  if (intruder_ >= 0) {
    // 1. Breaks: a chain is alive only while all its links are bearing.
    std::vector<Alive> survivors;
    survivors.reserve(alive_.size());
    for (auto& a : alive_) {
      std::vector<std::uint32_t> missing;
      for (std::size_t k = 0; k < a.record.size(); ++k)
        if (!link_present(a, k)) missing.push_back(static_cast<std::uint32_t>(k));
      if (missing.empty()) {
        survivors.push_back(std::move(a));
        continue;
      }
      a.record.broken_frame = frame.index;
      a.record.broken_time = frame.time;
      a.record.missing_links = std::move(missing);
      if (a.reported) {
        for (auto* l : listeners_) l->on(ChainBroken{a.record, a.history, frame, graph_});
      } else {
        ++stats_.chains_too_short;
      }
    }
    alive_ = std::move(survivors);

    // 2. Paths of this frame: the same chain (grown or seen shorter), or a new one.
    extractor_.paths(frame, graph_, paths_);
    const std::size_t old_count = alive_.size();
    for (const auto& p : paths_) {
      bool known = false;
      for (std::size_t i = 0; i < old_count; ++i) {
        if (!prefix_related(p.bodies, alive_[i].record.bodies)) continue;
        known = true;
        alive_[i].record.longest_seen = std::max(alive_[i].record.longest_seen, p.size());
      }
      if (known || p.size() < options_.extraction.n_min) continue;
      Alive a;
      a.record.bodies = p.bodies;
      a.record.formed_frame = frame.index;
      a.record.formed_time = frame.time;
      a.record.longest_seen = p.size();
      // End-to-end direction g1 -> gn (intruder centre -> g1 for a one-grain chain),
      // measured from the line of motion; parallel within 45 degrees of it either way.
      const auto at = [&](std::uint32_t b) {
        return Eigen::Vector2d(frame.position[2 * b], frame.position[2 * b + 1]);
      };
      const std::uint32_t first = p.size() > 1 ? p.bodies.front() : static_cast<std::uint32_t>(intruder_);
      const Eigen::Vector2d d = at(p.bodies.back()) - at(first);
      const Eigen::Vector2d& m = motion_.direction();
      const double cross = m.x() * d.y() - m.y() * d.x();
      a.record.angle_deg = std::atan2(cross, m.dot(d)) * 180.0 / std::numbers::pi;
      const double axial = std::min(std::abs(a.record.angle_deg), 180.0 - std::abs(a.record.angle_deg));
      a.record.orientation = axial <= 45.0 ? ChainOrientation::kParallel : ChainOrientation::kTransverse;
      a.history.grains = p.size();
      alive_.push_back(std::move(a));
      ++stats_.chains_formed;
    }
    stats_.max_alive = std::max(stats_.max_alive, alive_.size());

    // 3. Record the labelled grains of every alive chain at this frame.
    for (auto& a : alive_) {
      auto& r = a.record;
      r.last_frame = frame.index;
      r.last_time = frame.time;
      r.lifetime_frames = a.history.size();  // tracked frames since formation
      a.history.frames.push_back(frame.index);
      a.history.times.push_back(frame.time);
      for (const auto b : r.bodies) {
        a.history.xy.push_back(frame.position[2 * b]);
        a.history.xy.push_back(frame.position[2 * b + 1]);
        if (graph::touches_wall(graph_, b)) r.reaches_wall = true;
      }
    }

    // 4. Report chains that have now lived long enough, in formation order.
    for (auto& a : alive_) {
      if (a.reported || a.record.lifetime_frames < options_.min_lifetime_frames) continue;
      a.reported = true;
      a.record.id = next_id_++;
      ++stats_.chains_reported;
      for (auto* l : listeners_) l->on(ChainFormed{a.record, frame, graph_});
    }
  }
  for (auto* l : listeners_) l->on(FrameTracked{frame, graph_, paths_, tracked_index, stats_.chains_formed - formed_before});
}

void ChainTracker::on_finish() {
  for (const auto& a : alive_) {
    if (a.reported) {
      for (auto* l : listeners_) l->on(ChainUnbroken{a.record, a.history});
    } else {
      ++stats_.chains_too_short;
    }
  }
  alive_.clear();
  for (auto* l : listeners_) l->on_finish();
}

}  // namespace chainscope::tracking
