// The contact graph of one frame (docs/analyses.md, section 2) as a Boost.Graph
// adjacency_list: one vertex per body (grains 0..N-1, the intruder at N) plus four wall
// vertices (left, right, bottom, top at B..B+3), one edge per contact carrying its force,
// normal and contact point. Bearing and dissipative networks are boost::filtered_graph
// views by the rule of network.hpp. Connected components and the intruder's bearing
// component do not pass through walls: a wall touches grains all around the cell, and
// joining them through it would make one "chain" of grains that do not press on each other.
//
// build() reuses the previous frame's storage (edge vectors keep their capacity), so a
// stream of frames runs without allocation in steady state; cost O(bodies + contacts).
#pragma once
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <cstdint>
#include <vector>

#include "graph/network.hpp"
#include "sim/model/run_info.hpp"

namespace chainscope::graph {

struct ContactEdge {
  std::uint32_t contact = 0;     // index in Frame::contacts
  float force = 0.0f;            // f by the chosen measure, N
  float normal_force = 0.0f;     // N, >= 0
  float tangential_force = 0.0f; // N, along t = (-n_y, n_x)
  float normal[2] = {0.0f, 0.0f};  // unit, from the contact's body_a towards body_b
  float point[2] = {0.0f, 0.0f};   // m
  bool bearing = false;          // f above the frame's threshold
};

// vecS edge list: edges(g) runs in contact order and clearing keeps capacity.
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                    ContactEdge, boost::no_property, boost::vecS>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;
using Edge = boost::graph_traits<Graph>::edge_descriptor;

// Keeps the edges of one network.
struct NetworkEdgeFilter {
  const Graph* graph = nullptr;
  Network network = Network::kAll;
  bool operator()(const Edge& e) const {
    if (network == Network::kAll) return true;
    return (*graph)[e].bearing == (network == Network::kBearing);
  }
};
// Keeps body vertices (drops the four wall vertices).
struct BodyVertexFilter {
  std::size_t body_count = 0;
  bool operator()(const Vertex& v) const { return v < body_count; }
};

using NetworkView = boost::filtered_graph<Graph, NetworkEdgeFilter>;
using BodyNetworkView = boost::filtered_graph<Graph, NetworkEdgeFilter, BodyVertexFilter>;

class ContactGraph {
 public:
  // Rebuilds the graph from a frame. `bodies` is RunInfo::bodies (grains, then the intruder).
  void build(const sim::Frame& frame, const sim::Bodies& bodies, const NetworkOptions& options = {});

  const Graph& graph() const { return graph_; }
  // All contacts, or only the bearing or dissipative ones; walls included.
  NetworkView view(Network network) const;
  // Same without the wall vertices (what components are computed on).
  BodyNetworkView body_view(Network network) const;

  std::size_t body_count() const { return body_count_; }
  std::size_t grain_count() const { return grain_count_; }
  std::int64_t intruder() const { return intruder_; }  // -1 if the run has none
  bool is_grain(Vertex v) const { return v < body_count_ && v != static_cast<Vertex>(intruder_); }
  bool is_wall(Vertex v) const { return v >= body_count_; }
  // Vertex of a contact's body: a body index, or a sim::WallId (-1..-4).
  Vertex vertex_of(std::int32_t body) const {
    return body >= 0 ? static_cast<Vertex>(body) : static_cast<Vertex>(body_count_ + static_cast<std::size_t>(-body - 1));
  }

  double threshold() const { return threshold_; }    // N, the bearing threshold of this frame
  double mean_force() const { return mean_force_; }  // N, mean f over all contacts
  std::size_t contact_count(Network network) const;

  // Connected components of a network over the bodies (walls not traversed). Writes one
  // component id per vertex into `component` (walls get -1) and returns the number of
  // components (an isolated body is a component of its own).
  std::size_t components(Network network, std::vector<int>& component) const;

  // Bodies reached from the intruder through bearing contacts, walls not traversed; the
  // intruder itself is not listed. Empty if there is no intruder or it has no bearing contact.
  const std::vector<Vertex>& intruder_bearing_component() const { return intruder_component_; }

 private:
  void find_intruder_component();

  Graph graph_;
  std::size_t body_count_ = 0;
  std::size_t grain_count_ = 0;
  std::int64_t intruder_ = -1;
  double threshold_ = 0.0;
  double mean_force_ = 0.0;
  std::size_t bearing_count_ = 0;
  std::vector<Vertex> intruder_component_;
  std::vector<std::uint8_t> seen_;  // scratch of the component search
};

}  // namespace chainscope::graph
