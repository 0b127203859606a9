#include "graph/chain_extraction.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/model/errors.hpp"

namespace chainscope::graph {

void ChainExtractionOptions::validate() const {
  if (!(theta_max_deg >= 0.0 && theta_max_deg <= 180.0))
    throw sim::InputError(fmt::format("theta_max = {} degrees is out of range: use a value in [0, 180]", theta_max_deg));
  if (n_min < 1) throw sim::InputError("n_min = 0 is out of range: use 1 or more grains");
}

bool has_bearing_contact(const ContactGraph& graph, std::uint32_t a, std::uint32_t b) {
  const auto& g = graph.graph();
  if (a >= graph.body_count() || b >= graph.body_count()) return false;
  for (auto [e, end] = boost::out_edges(a, g); e != end; ++e)
    if (boost::target(*e, g) == b && g[*e].bearing) return true;
  return false;
}

bool touches_wall(const ContactGraph& graph, std::uint32_t body) {
  const auto& g = graph.graph();
  for (auto [e, end] = boost::out_edges(body, g); e != end; ++e)
    if (graph.is_wall(boost::target(*e, g))) return true;
  return false;
}

ChainExtractor::ChainExtractor(ChainExtractionOptions options) : options_(options) {
  options_.validate();
  // Compare cosines. theta_max gets 1e-6 rad of slack so that a link built at exactly
  // theta_max stays admissible despite the float32 rounding of stored positions (which
  // moves a 4 mm link's direction by ~1e-7 rad).
  const double theta = std::min(options_.theta_max_deg * std::numbers::pi / 180.0 + 1e-6, std::numbers::pi);
  cos_max_ = std::cos(theta);
}

void ChainExtractor::paths(const sim::Frame& frame, const ContactGraph& graph, std::vector<BearingChain>& out) {
  out.clear();
  const std::size_t n_bodies = graph.body_count();
  if (graph.intruder() < 0 || frame.position.size() < 2 * n_bodies) return;
  const auto intruder = static_cast<std::uint32_t>(graph.intruder());
  const auto& g = graph.graph();
  if (stamp_.size() != n_bodies) stamp_.assign(n_bodies, 0);
  const auto& pos = frame.position;
  auto x = [&](std::uint32_t b) { return static_cast<double>(pos[2 * b]); };
  auto y = [&](std::uint32_t b) { return static_cast<double>(pos[2 * b + 1]); };

  // Roots: the intruder's bearing contacts with grains, in ascending body order.
  roots_.clear();
  for (auto [e, end] = boost::out_edges(intruder, g); e != end; ++e) {
    const auto v = static_cast<std::uint32_t>(boost::target(*e, g));
    if (g[*e].bearing && graph.is_grain(v)) roots_.push_back(v);
  }
  std::sort(roots_.begin(), roots_.end());
  roots_.erase(std::unique(roots_.begin(), roots_.end()), roots_.end());

  for (const std::uint32_t g1 : roots_) {
    if (++path_number_ == 0) {  // wrapped: clear the stamps
      std::fill(stamp_.begin(), stamp_.end(), 0);
      path_number_ = 1;
    }
    BearingChain chain;
    chain.bodies.push_back(g1);
    stamp_[g1] = path_number_;
    std::uint32_t prev = intruder, cur = g1;
    for (;;) {
      const double dx = x(cur) - x(prev), dy = y(cur) - y(prev);
      const double dlen = std::hypot(dx, dy);
      if (dlen == 0.0) break;  // coincident centres: no direction to turn from
      // The strongest admissible link; ties go to the lower body index.
      std::uint32_t next = cur;
      float best = 0.0f;
      for (auto [e, end] = boost::out_edges(cur, g); e != end; ++e) {
        const auto& edge = g[*e];
        const auto v = static_cast<std::uint32_t>(boost::target(*e, g));
        if (!edge.bearing || !graph.is_grain(v) || stamp_[v] == path_number_) continue;
        if (next != cur && (edge.force < best || (edge.force == best && v > next))) continue;
        const double ex = x(v) - x(cur), ey = y(v) - y(cur);
        const double elen = std::hypot(ex, ey);
        if (elen == 0.0 || (dx * ex + dy * ey) / (dlen * elen) < cos_max_) continue;
        next = v;
        best = edge.force;
      }
      if (next == cur) break;
      chain.bodies.push_back(next);
      stamp_[next] = path_number_;
      prev = cur;
      cur = next;
    }
    for (const auto b : chain.bodies)
      if (touches_wall(graph, b)) chain.reaches_wall = true;
    out.push_back(std::move(chain));
  }
}

std::vector<BearingChain> ChainExtractor::chains(const sim::Frame& frame, const ContactGraph& graph) {
  std::vector<BearingChain> all;
  paths(frame, graph, all);
  std::erase_if(all, [&](const BearingChain& c) { return c.size() < options_.n_min; });
  return all;
}

std::vector<BearingChain> extract_chains(const sim::Frame& frame, const sim::Bodies& bodies,
                                         const ChainExtractionOptions& options, const NetworkOptions& network) {
  ContactGraph graph;
  graph.build(frame, bodies, network);
  ChainExtractor extractor(options);
  return extractor.chains(frame, graph);
}

}  // namespace chainscope::graph
