// Chain identity across frames (docs/chains.md, section 1.3), as an event consumer that
// runs the same way in-situ (subscribed to the simulator) and offline (fed by
// RunReader::replay).
//
// At each tracked frame:
//  1. an alive chain whose links (intruder link included) are not all in the frame's
//     bearing network breaks here: last present = the previous tracked frame;
//  2. the greedy paths of the frame are matched to the alive chains: a path that starts
//     with a chain's grain list (grown) or is the start of it (seen shorter) is that chain;
//     any other path with n >= n_min is a new chain, whose identity is its list now;
//  3. the labelled grains of every alive chain are recorded (for creep): the tracker keeps
//     only those positions, never whole frames.
// A chain is reported (ChainFormed, later ChainBroken or ChainUnbroken) once it has been
// alive for min_lifetime_frames tracked frames after its formation; shorter-lived chains
// still keep their identity (a path matching them is not new) but are never reported.
#pragma once
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "graph/chain_extraction.hpp"
#include "graph/contact_graph.hpp"
#include "graph/network.hpp"
#include "sim/model/event_sink.hpp"
#include "tracking/chain_events.hpp"
#include "tracking/intruder_motion.hpp"

namespace chainscope::tracking {

struct ChainTrackerOptions {
  graph::ChainExtractionOptions extraction;  // theta_max, n_min
  graph::NetworkOptions network;             // force measure and bearing threshold
  std::size_t min_lifetime_frames = 0;  // report chains alive at least this many tracked frames after formation
  std::size_t stride = 1;               // track frames whose index is a multiple of stride
  double t_begin = -std::numeric_limits<double>::infinity();  // s, track frames with time in [t_begin, t_end]
  double t_end = std::numeric_limits<double>::infinity();
  // Throws sim::InputError naming the option if a value is out of range.
  void validate() const;
};

class ChainTracker final : public sim::EventSink {
 public:
  struct Stats {
    std::size_t frames_seen = 0;
    std::size_t frames_tracked = 0;
    std::size_t chains_formed = 0;    // every chain, reported or not
    std::size_t chains_reported = 0;  // formed and alive for the minimum lifetime
    std::size_t chains_too_short = 0; // broke (or run ended) before the minimum lifetime
    std::size_t max_alive = 0;        // most chains alive at once
  };

  explicit ChainTracker(ChainTrackerOptions options = {});
  const ChainTrackerOptions& options() const { return options_; }
  // Listeners get events in subscription order.
  void subscribe(ChainListener& listener) { listeners_.push_back(&listener); }

  void on_start(const sim::RunInfo& info) override;
  void on(const sim::FrameReady& e) override;
  void on(const sim::DragSampled& e) override;  // forwarded to listeners
  void on_finish() override;

  // True if a frame of this index and time is tracked: in the window, index a multiple of
  // the stride. Idempotent, so a reader may skip frames by the same rule beforehand.
  bool selects(std::size_t index, double time) const;
  const Stats& stats() const { return stats_; }
  const Eigen::Vector2d& motion_direction() const { return motion_.direction(); }
  double mean_grain_diameter() const { return d_g_; }  // m
  double intruder_speed() const { return motion_.mean_speed(); }  // m/s, over the frames so far

 private:
  struct Alive {
    ChainRecord record;
    ChainHistory history;
    bool reported = false;
  };

  void track(const sim::Frame& frame);
  bool link_present(const Alive& a, std::size_t link) const;

  ChainTrackerOptions options_;
  graph::ChainExtractor extractor_;
  graph::ContactGraph graph_;
  sim::Bodies bodies_;
  std::vector<graph::BearingChain> paths_;
  std::vector<Alive> alive_;
  std::vector<ChainListener*> listeners_;
  std::size_t body_count_ = 0;
  std::int64_t intruder_ = -1;
  IntruderMotion motion_;  // the intruder's direction and speed, from the frames
  double d_g_ = 0.0;
  std::uint64_t next_id_ = 1;
  Stats stats_;
};

}  // namespace chainscope::tracking
