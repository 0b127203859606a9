// Contact graph (docs/analyses.md, section 2): bearing/dissipative split, components, the
// intruder's bearing component and the chain length L on a small hand-made network (metres,
// d_g = 4.5 mm).
//
//   intruder I (r = 10 mm) at the origin; grains r = 5 mm:
//   g0 (15, 0), g1 (25, 0), g2 (35, 0), g3 (25, 10), g4 (-30, 30), g5 (-20, 30),
//   g6 (0, -15), g7 (35, 30) mm; right wall at x = 40 mm.
//   contacts (normal force, N): I-g0 4, g0-g1 4, g1-g2 3.5, g1-g3 0.5 (tangential 4),
//   g4-g5 5, I-g6 0.5, g2-right wall 4, g7-right wall 6.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/frame_builder.hpp"
#include "graph/chain_length.hpp"
#include "graph/contact_graph.hpp"
#include "sim/model/errors.hpp"

namespace chainscope::graph {
namespace {

struct Net {
  testing::FrameBuilder b{-0.05, 0.04, -0.05, 0.05};
  int g[8];
  int in;
  Net() {
    const double pos[8][2] = {{15, 0}, {25, 0}, {35, 0}, {25, 10}, {-30, 30}, {-20, 30}, {0, -15}, {35, 30}};
    for (int k = 0; k < 8; ++k) g[k] = b.grain(pos[k][0] * 1e-3, pos[k][1] * 1e-3, 0.005);
    in = b.intruder(0, 0, 0.010);
    b.touch(in, g[0], 4.0f);
    b.touch(g[0], g[1], 4.0f);
    b.touch(g[1], g[2], 3.5f);
    b.touch(g[1], g[3], 0.5f, 4.0f);
    b.touch(g[4], g[5], 5.0f);
    b.touch(in, g[6], 0.5f);
    b.touch_wall(g[2], sim::kWallRight, 4.0f);
    b.touch_wall(g[7], sim::kWallRight, 6.0f);
  }
};

constexpr double kDg = 0.0045;

TEST(ContactGraph, VerticesAndEdges) {
  Net n;
  ContactGraph cg;
  cg.build(n.b.frame, n.b.info.bodies);
  EXPECT_EQ(boost::num_vertices(cg.graph()), 9u + 4u);  // 8 grains, intruder, 4 walls
  EXPECT_EQ(boost::num_edges(cg.graph()), 8u);
  EXPECT_EQ(cg.intruder(), 8);
  EXPECT_EQ(cg.grain_count(), 8u);
  EXPECT_EQ(cg.vertex_of(sim::kWallRight), 9u + 1u);
  EXPECT_TRUE(cg.is_wall(cg.vertex_of(sim::kWallTop)));
  EXPECT_FALSE(cg.is_grain(8));
  // The wall contact's edge keeps its force, normal and point.
  const auto [e, found] = boost::edge(static_cast<Vertex>(n.g[7]), cg.vertex_of(sim::kWallRight), cg.graph());
  ASSERT_TRUE(found);
  EXPECT_EQ(cg.graph()[e].normal_force, 6.0f);
  EXPECT_EQ(cg.graph()[e].normal[0], 1.0f);
  EXPECT_FLOAT_EQ(cg.graph()[e].point[0], 0.040f);
}

TEST(ContactGraph, NormalForceSplitAndIntruderComponent) {
  Net n;
  ContactGraph cg;
  cg.build(n.b.frame, n.b.info.bodies);
  // Mean = (4 + 4 + 3.5 + 0.5 + 5 + 0.5 + 4 + 6) / 8 = 27.5 / 8 = 3.4375 N.
  EXPECT_DOUBLE_EQ(cg.threshold(), 3.4375);
  // Bearing: I-g0, g0-g1, g1-g2, g4-g5, g2-wall, g7-wall; dissipative: g1-g3, I-g6.
  EXPECT_EQ(cg.contact_count(Network::kBearing), 6u);
  EXPECT_EQ(cg.contact_count(Network::kDissipative), 2u);
  std::size_t bearing_edges = 0;
  const auto view = cg.view(Network::kBearing);
  for (auto [it, end] = boost::edges(view); it != end; ++it) ++bearing_edges;
  EXPECT_EQ(bearing_edges, 6u);
  // Through the wall g2 and g7 would connect; they do not: the component is g0, g1, g2.
  auto comp = cg.intruder_bearing_component();
  std::sort(comp.begin(), comp.end());
  EXPECT_EQ(comp, (std::vector<Vertex>{0, 1, 2}));
  // L = |g2 - I| = 35 mm; L / d_g = 35 / 4.5 = 7.78.
  const ChainLength L = chain_length(cg, n.b.frame, kDg);
  EXPECT_NEAR(L.length, 0.035, 1e-9);
  EXPECT_NEAR(L.length_over_dg, 0.035 / kDg, 1e-6);
  EXPECT_EQ(L.grains, 3u);
}

TEST(ContactGraph, ConnectedComponents) {
  Net n;
  ContactGraph cg;
  cg.build(n.b.frame, n.b.info.bodies);
  std::vector<int> comp;
  // Bearing: {I, g0, g1, g2}, {g4, g5}, {g3}, {g6}, {g7} -> 5 (walls not traversed).
  EXPECT_EQ(cg.components(Network::kBearing, comp), 5u);
  EXPECT_EQ(comp[n.g[0]], comp[n.in]);
  EXPECT_EQ(comp[n.g[2]], comp[n.in]);
  EXPECT_NE(comp[n.g[7]], comp[n.g[2]]);
  EXPECT_EQ(comp[cg.vertex_of(sim::kWallRight)], -1);
  // All contacts: {I, g0, g1, g2, g3, g6}, {g4, g5}, {g7} -> 3.
  EXPECT_EQ(cg.components(Network::kAll, comp), 3u);
  EXPECT_EQ(comp[n.g[6]], comp[n.g[3]]);
  // Dissipative: {g1, g3}, {I, g6}, and g0, g2, g4, g5, g7 alone -> 7.
  EXPECT_EQ(cg.components(Network::kDissipative, comp), 7u);
}

TEST(ContactGraph, TotalForceMeasure) {
  Net n;
  ContactGraph cg;
  cg.build(n.b.frame, n.b.info.bodies, {ForceMeasure::kTotal, std::nullopt});
  // |F| of g1-g3 = sqrt(0.5^2 + 4^2) = 4.0311; mean = (27.5 - 0.5 + 4.0311) / 8 = 3.8789 N:
  // g1-g2 (3.5) drops out, g1-g3 joins. Component g0, g1, g3: L = |(25, 10)| = 26.93 mm.
  EXPECT_NEAR(cg.threshold(), (27.0 + std::sqrt(16.25)) / 8.0, 1e-6);
  auto comp = cg.intruder_bearing_component();
  std::sort(comp.begin(), comp.end());
  EXPECT_EQ(comp, (std::vector<Vertex>{0, 1, 3}));
  EXPECT_NEAR(chain_length(cg, n.b.frame, kDg).length, std::hypot(0.025, 0.010), 1e-8);
}

TEST(ContactGraph, FixedThreshold) {
  Net n;
  ContactGraph cg;
  // 3.8 N: bearing I-g0, g0-g1 (4), g4-g5, walls; component g0, g1: L = 25 mm.
  cg.build(n.b.frame, n.b.info.bodies, {ForceMeasure::kNormal, 3.8});
  EXPECT_EQ(cg.threshold(), 3.8);
  EXPECT_NEAR(chain_length(cg, n.b.frame, kDg).length, 0.025, 1e-9);
  // 4.5 N: the intruder has no bearing contact: L = 0.
  cg.build(n.b.frame, n.b.info.bodies, {ForceMeasure::kNormal, 4.5});
  EXPECT_TRUE(cg.intruder_bearing_component().empty());
  const ChainLength L = chain_length(cg, n.b.frame, kDg);
  EXPECT_EQ(L.length, 0.0);
  EXPECT_EQ(L.grains, 0u);
  // A force equal to the threshold is dissipative: 4 N at threshold 4 N.
  cg.build(n.b.frame, n.b.info.bodies, {ForceMeasure::kNormal, 4.0});
  EXPECT_EQ(cg.contact_count(Network::kBearing), 2u);  // 5 and 6 N
}

TEST(ContactGraph, RebuildReusesAndReplaces) {
  Net n;
  ContactGraph cg;
  cg.build(n.b.frame, n.b.info.bodies);
  sim::Frame empty = n.b.frame;
  empty.contacts.clear();
  cg.build(empty, n.b.info.bodies);
  EXPECT_EQ(boost::num_edges(cg.graph()), 0u);
  EXPECT_EQ(cg.mean_force(), 0.0);
  cg.build(n.b.frame, n.b.info.bodies);
  EXPECT_EQ(boost::num_edges(cg.graph()), 8u);
  EXPECT_EQ(boost::degree(static_cast<Vertex>(n.g[1]), cg.graph()), 3u);
}

TEST(ContactGraph, RejectsContactsOfUnknownBodies) {
  Net n;
  n.b.frame.contacts[0].body_a = 99;
  ContactGraph cg;
  EXPECT_THROW(cg.build(n.b.frame, n.b.info.bodies), sim::InputError);
}

}  // namespace
}  // namespace chainscope::graph
