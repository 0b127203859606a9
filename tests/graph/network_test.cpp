// The run file's /contacts/network by the rule of graph/network.hpp: bearing strictly
// above the frame's mean force, hand-worked; and it agrees with the contact graph's own
// split, so the file and the analyses classify every contact alike.
#include <gtest/gtest.h>

#include <vector>

#include "common/frame_builder.hpp"
#include "graph/contact_graph.hpp"
#include "graph/network.hpp"

using namespace chainscope;

TEST(ClassifyContacts, StrictlyAboveTheMeanIsBearing) {
  // f_n = 1, 2, 3, 6: mean 3, so only 6 is bearing (3 equals the mean: dissipative).
  std::vector<sim::ContactRecord> c(4);
  const float fn[] = {1.0f, 2.0f, 3.0f, 6.0f};
  for (std::size_t i = 0; i < c.size(); ++i) c[i].normal_force = fn[i];
  std::vector<std::uint8_t> net{9};  // resized and overwritten
  graph::classify_contacts(c, {}, net);
  EXPECT_EQ(net, (std::vector<std::uint8_t>{2, 2, 2, 1}));
  // A fixed threshold of 1.5 N: 2, 3 and 6 are bearing.
  graph::classify_contacts(c, {graph::ForceMeasure::kNormal, 1.5}, net);
  EXPECT_EQ(net, (std::vector<std::uint8_t>{2, 1, 1, 1}));
  graph::classify_contacts({}, {}, net);
  EXPECT_TRUE(net.empty());
}

TEST(ClassifyContacts, AgreesWithTheContactGraph) {
  graph::testing::FrameBuilder b(-0.05, 0.05, -0.05, 0.05);
  for (int i = 0; i < 6; ++i) b.grain(-0.02 + 0.0039 * i, 0.001 * (i % 2), 0.002);
  for (int i = 0; i + 1 < 6; ++i) b.touch(i, i + 1, 0.01f * static_cast<float>(1 + (i * 7) % 5));
  b.touch_wall(0, sim::kWallLeft, 0.025f);
  graph::ContactGraph g;
  g.build(b.frame, b.info.bodies);
  std::vector<std::uint8_t> net;
  graph::classify_contacts(b.frame.contacts, {}, net);
  ASSERT_EQ(net.size(), b.frame.contacts.size());
  std::size_t bearing = 0;
  for (auto e : boost::make_iterator_range(boost::edges(g.graph()))) {
    const auto& edge = g.graph()[e];
    EXPECT_EQ(net[edge.contact], edge.bearing ? 1 : 2) << "contact " << edge.contact;
    bearing += edge.bearing ? 1 : 0;
  }
  EXPECT_EQ(bearing, g.contact_count(graph::Network::kBearing));
  EXPECT_GT(bearing, 0u);
  EXPECT_LT(bearing, net.size());
}
