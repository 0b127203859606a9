// Chain length L(t) (docs/analyses.md, section 6): the largest distance from the intruder's
// centre to the centre of a grain of the bearing component attached to the intruder
// (ContactGraph, walls not traversed), reported also as L / d_g with d_g the mean of the
// scene's two grain diameters. L = 0 when the intruder has no bearing contact.
#pragma once
#include <cstddef>

#include "graph/contact_graph.hpp"

namespace chainscope::graph {

struct ChainLength {
  double length = 0.0;          // L, m
  double length_over_dg = 0.0;  // L / d_g
  std::size_t grains = 0;       // grains in the intruder's bearing component
};

// `graph` must have been built from `frame`. d_g in m.
ChainLength chain_length(const ContactGraph& graph, const sim::Frame& frame, double d_g);

}  // namespace chainscope::graph
