// What the chain tracker tells its listeners (docs/chains.md, section 1.5; docs/analyses.md,
// section 1): ChainFormed when a chain qualifies (formed, and alive for the minimum
// lifetime), ChainBroken at the first tracked frame where one of its links is missing,
// ChainUnbroken at the end for chains still alive, FrameTracked after every tracked frame;
// drag samples are passed on as they come.
#pragma once
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "graph/chain_extraction.hpp"
#include "graph/contact_graph.hpp"
#include "sim/model/event_sink.hpp"
#include "sim/model/frame.hpp"

namespace chainscope::tracking {

// Parallel: the end-to-end direction is within 45 degrees of the line of motion.
enum class ChainOrientation : std::uint8_t { kParallel, kTransverse };
std::string_view to_string(ChainOrientation o);

// Unit direction of the intruder's motion, start -> end (+x if they coincide).
Eigen::Vector2d motion_direction(const sim::RunGeometry& geometry);

struct ChainRecord {
  std::uint64_t id = 0;                // 1, 2, ... in order of formation (reported chains only)
  std::vector<std::uint32_t> bodies;   // identity: body index of labels 1..n at formation
  std::size_t formed_frame = 0;        // Frame::index of the first frame present
  double formed_time = 0.0;            // s
  std::size_t last_frame = 0;          // Frame::index of the last frame present
  double last_time = 0.0;              // s
  std::optional<std::size_t> broken_frame;  // first tracked frame with a link missing
  std::optional<double> broken_time;        // s
  // Missing links at the break, ascending; link k joins label k and k+1, link 0 is the
  // intruder link. The first is "the" broken link (report column broken_link,
  // docs/chains.md, section 2).
  std::vector<std::uint32_t> missing_links;
  std::size_t lifetime_frames = 0;     // tracked frames from formation to the last present
  ChainOrientation orientation = ChainOrientation::kParallel;
  double angle_deg = 0.0;  // end-to-end direction (g1 -> gn at formation) from the motion, (-180, 180]
  bool reaches_wall = false;     // a grain of the chain touched a wall in a frame it was alive
  std::size_t longest_seen = 0;  // longest path seen as this chain (grown chains), grains

  std::size_t size() const { return bodies.size(); }
  double lifetime() const { return last_time - formed_time; }  // s
  bool broken() const { return broken_time.has_value(); }
  std::optional<std::uint32_t> broken_link() const {
    if (missing_links.empty()) return std::nullopt;
    return missing_links.front();
  }
};

// Positions of a chain's labelled grains at each tracked frame while it was alive
// (formation to last present), as stored (float32), for creep.
struct ChainHistory {
  std::vector<std::size_t> frames;  // Frame::index
  std::vector<double> times;        // s
  std::vector<float> xy;            // [frame][label - 1][2], m
  std::size_t grains = 0;
  std::size_t size() const { return times.size(); }
  Eigen::Vector2d position(std::size_t k, std::size_t label) const {
    const std::size_t i = 2 * (k * grains + (label - 1));
    return {static_cast<double>(xy[i]), static_cast<double>(xy[i + 1])};
  }
};

struct ChainFormed {
  const ChainRecord& chain;
  const sim::Frame& frame;          // the frame at which it qualified (its formation frame if min lifetime is 0)
  const graph::ContactGraph& graph; // that frame's contact graph
};
struct ChainBroken {
  const ChainRecord& chain;
  const ChainHistory& history;
  const sim::Frame& frame;          // the first frame with a link missing
  const graph::ContactGraph& graph;  // that frame's contact graph (bearing split included)
};
struct ChainUnbroken {
  const ChainRecord& chain;
  const ChainHistory& history;
};
struct FrameTracked {
  const sim::Frame& frame;
  const graph::ContactGraph& graph;
  const std::vector<graph::BearingChain>& paths;  // all greedy paths of the frame, any length
  std::size_t tracked_index = 0;                  // 0, 1, ... over tracked frames
  std::size_t chains_formed = 0;  // chains that formed at this frame, reported yet or not
};

class ChainListener {
 public:
  virtual ~ChainListener() = default;
  virtual void on_start(const sim::RunInfo& info) {}
  virtual void on(const ChainFormed& e) {}
  virtual void on(const ChainBroken& e) {}
  virtual void on(const FrameTracked& e) {}
  virtual void on(const ChainUnbroken& e) {}
  virtual void on(const sim::DragSampled& e) {}  // every drag sample of the run, window or not
  virtual void on_finish() {}
};

}  // namespace chainscope::tracking
