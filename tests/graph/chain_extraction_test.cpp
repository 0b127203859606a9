// Chain extraction on hand-built bearing networks (docs/chains.md, section 1.2): greedy
// strongest admissible link, turning-angle limit, no repeated grain, walls and intruder
// excluded, bearing rule.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "graph/contact_graph.hpp"
#include "graph/chain_extraction.hpp"
#include "common/chain_fixture.hpp"

namespace chainscope {
namespace {

using test::FrameBuilder;
using test::make_run_info;

constexpr double kLink = 0.004;  // m, centre distance of two 2 mm grains

double rad(double deg) { return deg * std::numbers::pi / 180.0; }

// Ten weak contacts (0.1 N) among far-away filler grains first..first+10, so that the mean
// contact force of the frame stays low and the links under test are bearing.
void add_filler(FrameBuilder& fb, std::uint32_t first) {
  for (std::uint32_t j = 0; j <= 10; ++j) fb.at(first + j, 0.1 + kLink * j, 0.1);
  for (std::uint32_t j = 0; j < 10; ++j) fb.contact(first + j, static_cast<std::int32_t>(first + j + 1), 0.1f);
}

// Grain layout around g0 at (0.010, 0), touching the intruder (r = 8 mm) at the origin;
// the direction intruder -> g0 is +x.
//   g1 = g0 + L(cos 30, sin 30)    force 8   turn 30: admissible
//   g2 = g0 + L(cos 60, -sin 60)   force 12  turn 60: not admissible (strongest overall)
//   g3 = g0 + L(cos 10, -sin 10)   force 6   turn 10: admissible, weaker than g1
//   g4 = g1 + L(cos 80, sin 80)    force 20  turn 50 from g0->g1 (30 deg): stops the chain
// Mean force: (10 + 8 + 12 + 6 + 20 + 10 x 0.1) / 15 = 3.8 N, so all five links are bearing.
struct Branching {
  sim::RunInfo info = make_run_info(17);  // g0..g4, filler 5..15, spare 16
  std::uint32_t intruder = 17;
  FrameBuilder fb{info};
  Branching() {
    const double x0 = 0.010;
    fb.at(intruder, 0, 0).at(0, x0, 0);
    fb.at(1, x0 + kLink * std::cos(rad(30)), kLink * std::sin(rad(30)));
    fb.at(2, x0 + kLink * std::cos(rad(60)), -kLink * std::sin(rad(60)));
    fb.at(3, x0 + kLink * std::cos(rad(10)), -kLink * std::sin(rad(10)));
    fb.at(4, x0 + kLink * std::cos(rad(30)) + kLink * std::cos(rad(80)),
          kLink * std::sin(rad(30)) + kLink * std::sin(rad(80)));
    fb.contact(intruder, 0, 10.0f).contact(0, 1, 8.0f).contact(0, 2, 12.0f).contact(0, 3, 6.0f).contact(1, 4, 20.0f);
    add_filler(fb, 5);
  }
};

TEST(ChainExtraction, GreedyTakesStrongestAdmissibleLinkAndAngleLimitStops) {
  Branching s;
  graph::ChainExtractionOptions opt;
  opt.n_min = 1;
  const auto chains = graph::extract_chains(s.fb.frame(0, 0.0), s.info.bodies, opt);
  ASSERT_EQ(chains.size(), 1u);
  // g0 -> g1 (8 N, the strongest of the admissible 8 N and 6 N; 12 N turns 60 deg);
  // g1 -> g4 would turn 50 deg > 45: the chain stops at g1.
  EXPECT_EQ(chains[0].bodies, (std::vector<std::uint32_t>{0, 1}));
  EXPECT_FALSE(chains[0].reaches_wall);
}

TEST(ChainExtraction, WiderAngleLimitFollowsTheStrongerLinks) {
  Branching s;
  graph::ChainExtractionOptions opt;
  opt.n_min = 1;
  opt.theta_max_deg = 60.0;  // now g2 (12 N, turn 60 deg) is admissible and the strongest
  auto chains = graph::extract_chains(s.fb.frame(0, 0.0), s.info.bodies, opt);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_EQ(chains[0].bodies, (std::vector<std::uint32_t>{0, 2}));
  // n_min = 3 drops that two-grain path.
  opt.n_min = 3;
  chains = graph::extract_chains(s.fb.frame(0, 0.0), s.info.bodies, opt);
  EXPECT_TRUE(chains.empty());
}

TEST(ChainExtraction, LinkAtExactlyThetaMaxIsAdmissible) {
  Branching s;
  // g16 = g1 + L(cos(-15), sin(-15)): turns exactly 45 deg from g0 -> g1 (30 deg), 5 N;
  // mean (56 + 5 + 1) / 16 = 3.875 N < 5 N, so it is bearing.
  const auto p1x = s.fb.frame(0, 0).position[2], p1y = s.fb.frame(0, 0).position[3];
  s.fb.at(16, p1x + kLink * std::cos(rad(-15)), p1y + kLink * std::sin(rad(-15))).contact(1, 16, 5.0f);
  graph::ChainExtractionOptions opt;
  const auto chains = graph::extract_chains(s.fb.frame(0, 0.0), s.info.bodies, opt);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_EQ(chains[0].bodies, (std::vector<std::uint32_t>{0, 1, 16}));
}

TEST(ChainExtraction, NoRepeatedGrainWallsAndIntruderAreNotChainGrains) {
  auto info = make_run_info(14);
  const std::uint32_t intruder = 14;
  FrameBuilder fb(info);
  // g0 -> g1 along +x; g1 touches the right wall and (strongly) the intruder again; with
  // theta_max = 180 deg every direction is admissible, but g0 is already in the path.
  fb.at(intruder, 0, 0).at(0, 0.010, 0).at(1, 0.014, 0);
  fb.contact(intruder, 0, 10.0f).contact(0, 1, 10.0f).contact(1, sim::kWallRight, 30.0f).contact(intruder, 1, 9.0f);
  add_filler(fb, 2);
  graph::ChainExtractionOptions opt;
  opt.theta_max_deg = 180.0;
  opt.n_min = 1;
  const auto chains = graph::extract_chains(fb.frame(0, 0.0), info.bodies, opt);
  // Two roots (g0 and g1 both touch the intruder through bearing contacts), ascending.
  ASSERT_EQ(chains.size(), 2u);
  EXPECT_EQ(chains[0].bodies, (std::vector<std::uint32_t>{0, 1}));
  EXPECT_TRUE(chains[0].reaches_wall);  // g1 touches the right wall
  EXPECT_EQ(chains[1].bodies, (std::vector<std::uint32_t>{1, 0}));
  EXPECT_TRUE(chains[1].reaches_wall);
}

// The chain walk reads ContactGraph's bearing split (graph/network.hpp): strictly above
// the frame's mean force, by normal force or total |F|.
TEST(ChainExtraction, BearingLinksAreThoseOfTheContactGraph) {
  auto info = make_run_info(3);
  FrameBuilder fb(info);
  fb.at(0, 0, 0).at(1, 0.004, 0).at(2, 0.008, 0);
  // Forces 1, 2, 3 N: mean 2 N; only the 3 N contact is bearing (2 N is not above it).
  fb.contact(0, 1, 1.0f).contact(1, 2, 2.0f).contact(2, 3, 3.0f).contact(2, sim::kWallLeft, 2.0f);
  graph::ContactGraph g;
  g.build(fb.frame(0, 0), info.bodies);
  EXPECT_FALSE(graph::has_bearing_contact(g, 0, 1));
  EXPECT_FALSE(graph::has_bearing_contact(g, 1, 2));
  EXPECT_TRUE(graph::has_bearing_contact(g, 2, 3));
  EXPECT_TRUE(graph::has_bearing_contact(g, 3, 2));
  EXPECT_FALSE(graph::has_bearing_contact(g, 0, 2));  // no contact at all
  EXPECT_TRUE(graph::touches_wall(g, 2));
  EXPECT_FALSE(graph::touches_wall(g, 1));
  // Total |F|: contact 0-1 with f_t = 4 N has |F| = sqrt(1 + 16) = 4.12 N; mean
  // (4.123 + 2 + 3 + 2) / 4 = 2.78 N: 0-1 and 2-3 are bearing.
  fb.clear_contacts().contact(0, 1, 1.0f, 4.0f).contact(1, 2, 2.0f).contact(2, 3, 3.0f).contact(2, sim::kWallLeft, 2.0f);
  g.build(fb.frame(0, 0), info.bodies, {graph::ForceMeasure::kTotal, std::nullopt});
  EXPECT_TRUE(graph::has_bearing_contact(g, 0, 1));
  EXPECT_FALSE(graph::has_bearing_contact(g, 1, 2));
  EXPECT_TRUE(graph::has_bearing_contact(g, 2, 3));
}

TEST(ChainExtraction, OptionsAreValidated) {
  graph::ChainExtractionOptions opt;
  opt.theta_max_deg = 200;
  EXPECT_THROW(opt.validate(), std::exception);
  opt.theta_max_deg = 45;
  opt.n_min = 0;
  EXPECT_THROW(opt.validate(), std::exception);
}

}  // namespace
}  // namespace chainscope
