// Creep ensemble means, the still-label criterion, nearest frames, and F_D around a break,
// all against numbers worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "tracking/break_drag.hpp"
#include "common/chain_fixture.hpp"
#include "tracking/chain_tracker.hpp"
#include "tracking/creep.hpp"

namespace chainscope {
namespace {

using tracking::ChainOrientation;
using tracking::CreepPoint;

CreepPoint point(std::uint64_t chain, std::uint32_t label, double ds) {
  CreepPoint p;
  p.chain = chain;
  p.label = label;
  p.fraction = 1.0;
  p.ds = ds;
  p.ds_parallel = ds;
  return p;
}

// Two parallel chains at fraction 1: chain 1 labels 1..3 crept 0.3, 0.1, 0.005 d_g; chain 2
// labels 1..2 crept 0.5, 0.02 d_g; one transverse chain with label 1 at 0.2.
//   label 1: mean 0.4,   std sqrt(0.1^2 + 0.1^2) = 0.141421, stderr 0.141421 / sqrt 2 = 0.1
//   label 2: mean 0.06,  std sqrt(2 x 0.04^2) = 0.056569,    stderr 0.04
//   label 3: mean 0.005, one chain: stderr NaN
TEST(Creep, EnsembleMeansByLabelAndOrientation) {
  tracking::CreepEnsemble ens({0.0, 1.0});
  const std::vector<CreepPoint> c1{point(1, 1, 0.3), point(1, 2, 0.1), point(1, 3, 0.005)};
  const std::vector<CreepPoint> c2{point(2, 1, 0.5), point(2, 2, 0.02)};
  const std::vector<CreepPoint> c3{point(3, 1, 0.2)};
  ens.add(ChainOrientation::kParallel, c1);
  ens.add(ChainOrientation::kParallel, c2);
  ens.add(ChainOrientation::kTransverse, c3);
  EXPECT_EQ(ens.chains(ChainOrientation::kParallel), 2u);
  const auto means = ens.means();
  ASSERT_EQ(means.size(), 4u);
  EXPECT_EQ(means[0].orientation, ChainOrientation::kParallel);
  EXPECT_EQ(means[0].label, 1u);
  EXPECT_EQ(means[0].chains, 2u);
  EXPECT_NEAR(means[0].ds_mean, 0.4, 1e-12);
  EXPECT_NEAR(means[0].ds_stderr, 0.1, 1e-12);
  EXPECT_NEAR(means[0].ds_parallel_mean, 0.4, 1e-12);
  EXPECT_NEAR(means[1].ds_mean, 0.06, 1e-12);
  EXPECT_NEAR(means[1].ds_stderr, 0.04, 1e-12);
  EXPECT_NEAR(means[2].ds_mean, 0.005, 1e-12);
  EXPECT_TRUE(std::isnan(means[2].ds_stderr));
  EXPECT_EQ(means[3].orientation, ChainOrientation::kTransverse);
  EXPECT_NEAR(means[3].ds_mean, 0.2, 1e-12);

  // Still from label 3 at 0.01 d_g (0.06 >= 0.01 at label 2); from label 2 at 0.1 d_g;
  // never at 0.001 d_g (even the last label, 0.005, is above).
  EXPECT_EQ(tracking::first_quiet_label(means, ChainOrientation::kParallel, 1.0, 0.01), 3u);
  EXPECT_EQ(tracking::first_quiet_label(means, ChainOrientation::kParallel, 1.0, 0.1), 2u);
  EXPECT_FALSE(tracking::first_quiet_label(means, ChainOrientation::kParallel, 1.0, 0.001).has_value());
  EXPECT_FALSE(tracking::first_quiet_label(means, ChainOrientation::kParallel, 0.0, 0.01).has_value());
}

TEST(Creep, NearestFrameTiesGoToTheEarlierFrame) {
  tracking::ChainHistory h;
  h.times = {0.0, 0.5, 1.0, 2.0};
  EXPECT_EQ(tracking::nearest_frame(h, -1.0), 0u);
  EXPECT_EQ(tracking::nearest_frame(h, 0.25), 0u);  // tie 0 / 0.5
  EXPECT_EQ(tracking::nearest_frame(h, 0.3), 1u);
  EXPECT_EQ(tracking::nearest_frame(h, 1.5), 2u);   // tie 1 / 2
  EXPECT_EQ(tracking::nearest_frame(h, 1.6), 3u);
  EXPECT_EQ(tracking::nearest_frame(h, 9.0), 3u);
}

// Straight chain (bodies 0..2 from the intruder, body 16) present at t = 0, 1, 2 s and
// broken (intruder link gone) at t = 3 s. Drag samples every 0.25 s with F = (6t, 8t) N,
// |F_D| = 10 t N, delivered before each frame as the simulator does; window 0.6 s:
//   samples kept: t in [2 - 0.6, 3 + 0.6] = 1.5, 1.75, ..., 3.5 (9 samples)
//   before mean over [1.4, 2]: 10 (1.5 + 1.75 + 2) / 3 = 17.5 N; after over [3, 3.6]:
//   10 (3 + 3.25 + 3.5) / 3 = 32.5 N; at last present 20 N, at the broken frame 30 N.
TEST(BreakDrag, DragAroundABreakByHand) {
  auto info = test::make_run_info(16);
  tracking::ChainTracker tracker;
  tracking::BreakDragCollector drag({0.6});
  tracker.subscribe(drag);
  tracker.on_start(info);
  EXPECT_DOUBLE_EQ(drag.window(), 0.6);
  test::FrameBuilder fb(info);
  fb.at(16, 0, 0);
  for (std::uint32_t k = 0; k < 3; ++k) fb.at(k, 0.010 + 0.004 * k, 0);
  for (std::uint32_t j = 0; j <= 10; ++j) fb.at(5 + j, 0.1 + 0.004 * j, 0.1);
  auto filler = [&] {
    for (std::uint32_t j = 0; j < 10; ++j) fb.contact(5 + j, static_cast<std::int32_t>(6 + j), 0.1f);
  };
  filler();
  fb.contact(16, 0, 10.0f).contact(0, 1, 10.0f).contact(1, 2, 10.0f);
  double t_sample = 0.25;
  auto samples_until = [&](double t) {
    for (; t_sample <= t; t_sample += 0.25) {
      sim::DragSample s;
      s.time = t_sample;
      s.force[0] = 6 * t_sample;
      s.force[1] = 8 * t_sample;
      tracker.on(sim::DragSampled{s});
    }
  };
  for (std::size_t f = 0; f < 3; ++f) {
    samples_until(static_cast<double>(f));
    tracker.on(sim::FrameReady{fb.frame(f, static_cast<double>(f))});
  }
  fb.clear_contacts();
  filler();
  fb.contact(0, 1, 10.0f).contact(1, 2, 10.0f);
  samples_until(3.0);
  tracker.on(sim::FrameReady{fb.frame(3, 3.0)});
  samples_until(4.0);
  tracker.on_finish();

  ASSERT_EQ(drag.breaks().size(), 1u);
  const auto& b = drag.breaks()[0];
  EXPECT_EQ(b.chain, 1u);
  EXPECT_EQ(b.broken_link, 0u);
  EXPECT_DOUBLE_EQ(b.last_time, 2.0);
  EXPECT_DOUBLE_EQ(b.broken_time, 3.0);
  ASSERT_EQ(b.samples.size(), 9u);
  EXPECT_DOUBLE_EQ(b.samples.front().time, 1.5);
  EXPECT_DOUBLE_EQ(b.samples.back().time, 3.5);
  EXPECT_TRUE(b.complete);
  EXPECT_NEAR(b.fd_before_mean, 17.5, 1e-12);
  EXPECT_NEAR(b.fd_after_mean, 32.5, 1e-12);
  EXPECT_NEAR(b.fd_last, 20.0, 1e-12);
  EXPECT_NEAR(b.fd_broken, 30.0, 1e-12);
}

// Default window 0.2 t_c, t_c = d_g / V0 = 4.5 mm / 2.7 mm/s = 1.6667 s: 0.3333 s.
// V0 is the intruder's mean speed over the frames so far, as they store it, not the scene's
// (any drive), until the first break fixes the window.
TEST(BreakDrag, DefaultWindowIsAFifthOfTc) {
  const auto info = test::make_run_info(1);
  tracking::ChainTracker tracker;
  tracking::BreakDragCollector drag;
  tracker.subscribe(drag);
  tracker.on_start(info);
  EXPECT_EQ(drag.window(), 0.0) << "no V0 before a frame shows the intruder moving";
  test::FrameBuilder fb(info);
  tracker.on(sim::FrameReady{fb.frame(0, 0.0)});
  EXPECT_EQ(drag.window(), 0.0) << "an intruder at rest gives no V0";
  tracker.on(sim::FrameReady{fb.intruder_velocity(0.0027, 0.0).frame(1, 1.0)});
  EXPECT_NEAR(drag.window(), 0.2 * 0.0045 / 0.0027, 1e-12);
  tracker.on(sim::FrameReady{fb.intruder_velocity(0.0, 0.0054).frame(2, 2.0)});
  EXPECT_NEAR(drag.window(), 0.2 * 0.0045 / 0.00405, 1e-12) << "the mean of 2.7 and 5.4 mm/s";
  EXPECT_NEAR(tracker.intruder_speed(), 0.00405, 1e-15);
  EXPECT_NEAR(tracker.motion_direction().y(), 1.0, 1e-15) << "the direction of the last frame's velocity";
}

}  // namespace
}  // namespace chainscope
