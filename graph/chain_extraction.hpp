// Bearing chains rooted at the intruder (docs/chains.md, section 1.2). From each bearing
// contact of the intruder with a grain g1, walk greedily: at grain g_k take the strongest
// bearing link to a grain not yet in the path whose direction turns by at most theta_max
// from the previous link's direction (for g1 the previous direction is intruder centre ->
// g1). Labels 1..n from the intruder outwards. Walls and the intruder are never chain
// grains. A chain is a path with n >= n_min; it reaches a wall if one of its grains has a
// contact (any force) with a wall in that frame. Which contacts are bearing is
// ContactGraph's rule (graph/network.hpp): written once.
#pragma once
#include <cstdint>
#include <vector>

#include "graph/contact_graph.hpp"
#include "sim/model/frame.hpp"

namespace chainscope::graph {

struct ChainExtractionOptions {
  double theta_max_deg = 45.0;  // largest turning angle between successive links, degrees
  std::size_t n_min = 3;        // shortest chain kept, grains
  // Throws sim::InputError naming the option if a value is out of range.
  void validate() const;
};

struct BearingChain {
  std::vector<std::uint32_t> bodies;  // body index of labels 1..n
  bool reaches_wall = false;
  std::size_t size() const { return bodies.size(); }
};

// True if bodies a and b touch through a bearing contact in this graph's frame.
bool has_bearing_contact(const ContactGraph& graph, std::uint32_t a, std::uint32_t b);
// True if `body` has a contact (bearing or not) with one of the four walls.
bool touches_wall(const ContactGraph& graph, std::uint32_t body);

// Walks greedy paths in one frame. Keeps scratch storage between frames.
class ChainExtractor {
 public:
  explicit ChainExtractor(ChainExtractionOptions options = {});
  const ChainExtractionOptions& options() const { return options_; }

  // Every greedy path (any length >= 1), one per bearing intruder-grain contact, in
  // ascending order of g1. `graph` must have been built from `frame`.
  void paths(const sim::Frame& frame, const ContactGraph& graph, std::vector<BearingChain>& out);

  // The chains of a frame: paths with n >= n_min.
  std::vector<BearingChain> chains(const sim::Frame& frame, const ContactGraph& graph);

 private:
  ChainExtractionOptions options_;
  double cos_max_ = 0.0;
  std::vector<std::uint32_t> stamp_;  // per body: number of the path that visited it
  std::uint32_t path_number_ = 0;
  std::vector<std::uint32_t> roots_;
};

// Convenience for one frame: builds the contact graph and returns the chains (n >= n_min).
// Empty if the run has no intruder.
std::vector<BearingChain> extract_chains(const sim::Frame& frame, const sim::Bodies& bodies,
                                         const ChainExtractionOptions& options = {},
                                         const NetworkOptions& network = {});

}  // namespace chainscope::graph
