#include "graph/contact_graph.hpp"

#include <boost/graph/connected_components.hpp>

#include "sim/model/errors.hpp"

namespace chainscope::graph {

namespace {

// Empties the graph but keeps its vertices and every edge vector's capacity. Uses the
// adjacency_list members that Boost leaves public (out_edge_list, m_edges); the public
// clear() would free them and cost one allocation per vertex per frame.
void clear_edges_keep_capacity(Graph& g, std::size_t vertex_count) {
  if (boost::num_vertices(g) != vertex_count) {
    g = Graph(vertex_count);
    return;
  }
  for (std::size_t v = 0; v < vertex_count; ++v) g.out_edge_list(v).clear();
  g.m_edges.clear();
}

}  // namespace

void ContactGraph::build(const sim::Frame& frame, const sim::Bodies& bodies, const NetworkOptions& options) {
  body_count_ = bodies.size();
  intruder_ = bodies.intruder_index();
  grain_count_ = body_count_ - (intruder_ >= 0 ? 1 : 0);
  clear_edges_keep_capacity(graph_, body_count_ + 4);

  const auto& contacts = frame.contacts;
  mean_force_ = mean_contact_force(contacts, options.measure);
  threshold_ = options.threshold ? *options.threshold : mean_force_;
  bearing_count_ = 0;
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const auto& c = contacts[k];
    if (c.body_a >= body_count_ || c.body_b >= static_cast<std::int64_t>(body_count_) || c.body_b < -4)
      throw sim::InputError("frame " + std::to_string(frame.index) + ": contact " + std::to_string(k) +
                            " names a body outside the run (" + std::to_string(c.body_a) + ", " +
                            std::to_string(c.body_b) + ")");
    ContactEdge e;
    e.contact = static_cast<std::uint32_t>(k);
    e.force = contact_force(c, options.measure);
    e.normal_force = c.normal_force;
    e.tangential_force = c.tangential_force;
    e.normal[0] = c.normal[0];
    e.normal[1] = c.normal[1];
    e.point[0] = c.point[0];
    e.point[1] = c.point[1];
    e.bearing = is_bearing(e.force, threshold_);
    bearing_count_ += e.bearing ? 1 : 0;
    boost::add_edge(vertex_of(static_cast<std::int32_t>(c.body_a)), vertex_of(c.body_b), e, graph_);
  }
  find_intruder_component();
}

NetworkView ContactGraph::view(Network network) const {
  return NetworkView(graph_, NetworkEdgeFilter{&graph_, network});
}

BodyNetworkView ContactGraph::body_view(Network network) const {
  return BodyNetworkView(graph_, NetworkEdgeFilter{&graph_, network}, BodyVertexFilter{body_count_});
}

std::size_t ContactGraph::contact_count(Network network) const {
  const std::size_t all = boost::num_edges(graph_);
  switch (network) {
    case Network::kAll: return all;
    case Network::kBearing: return bearing_count_;
    case Network::kDissipative: return all - bearing_count_;
  }
  return 0;
}

std::size_t ContactGraph::components(Network network, std::vector<int>& component) const {
  component.assign(boost::num_vertices(graph_), -1);
  const auto view = body_view(network);
  auto map = boost::make_iterator_property_map(component.begin(), boost::get(boost::vertex_index, graph_));
  return static_cast<std::size_t>(boost::connected_components(view, map));
}

void ContactGraph::find_intruder_component() {
  intruder_component_.clear();
  if (intruder_ < 0) return;
  seen_.assign(body_count_, 0);
  const auto view = body_view(Network::kBearing);
  const auto start = static_cast<Vertex>(intruder_);
  seen_[start] = 1;
  // Breadth-first over bearing contacts, using the result list as the queue.
  std::size_t head = 0;
  auto visit = [&](Vertex u) {
    for (auto [e, end] = boost::out_edges(u, view); e != end; ++e) {
      const Vertex w = boost::target(*e, view);
      if (w >= body_count_ || seen_[w]) continue;
      seen_[w] = 1;
      intruder_component_.push_back(w);
    }
  };
  visit(start);
  while (head < intruder_component_.size()) visit(intruder_component_[head++]);
}

}  // namespace chainscope::graph
