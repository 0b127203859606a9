// Chain identity across hand-built frame sequences (docs/chains.md, section 1.3):
// formation, breaks at the first missing link, grown / seen-shorter chains, chains sharing
// their first grain, minimum lifetime, stride and window, orientation, creep of a broken
// chain.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/chain_fixture.hpp"
#include "tracking/chain_tracker.hpp"
#include "tracking/creep.hpp"

namespace chainscope {
namespace {

using test::ChainLog;
using test::FrameBuilder;
using test::make_run_info;
using tracking::ChainTracker;

constexpr double kLink = 0.004;  // m
constexpr double kDg = 0.0045;   // m, d_g of the default scene

double rad(double deg) { return deg * std::numbers::pi / 180.0; }

// Ten 0.1 N contacts among filler grains first..first+10 far from the chain: they keep the
// frame's mean force low (a few N) so that the 10 N links are bearing and 0.1 N are not.
void add_filler(FrameBuilder& fb, std::uint32_t first) {
  for (std::uint32_t j = 0; j <= 10; ++j) fb.at(first + j, 0.1 + kLink * j, 0.1);
  for (std::uint32_t j = 0; j < 10; ++j) fb.contact(first + j, static_cast<std::int32_t>(first + j + 1), 0.1f);
}

struct TrackedRun {
  sim::RunInfo info;
  ChainTracker tracker;
  ChainLog log;
  TrackedRun(std::size_t grains, tracking::ChainTrackerOptions opt = {}) : info(make_run_info(grains)), tracker(opt) {
    tracker.subscribe(log);
    tracker.on_start(info);
  }
  void frame(const sim::Frame& f) { tracker.on(sim::FrameReady{f}); }
};

// Straight chain along +x: labels 1..5 are bodies 0..4 at x = 10, 14, ..., 26 mm, the
// intruder (body 16) at the origin. All links 10 N; mean force (50 + 1) / 15 = 3.4 N.
// Frames t = 0, 0.01, ..., 0.04: before each of frames 1..4, label 3 moves +0.1 d_g in x
// and labels 4 and 5 move (+0.1, +0.05) d_g. Frame 5 (t = 0.05): link 2 (labels 2-3)
// drops to 0.1 N (mean (40 + 0.1 + 1) / 15 = 2.7 N): not bearing, the chain breaks there.
TEST(ChainTracker, StraightChainWhoseMiddleLinkDisappears) {
  TrackedRun run(16);
  FrameBuilder fb(run.info);
  fb.at(16, 0, 0);
  for (std::uint32_t k = 0; k < 5; ++k) fb.at(k, 0.010 + kLink * k, 0);
  add_filler(fb, 5);
  fb.contact(16, 0, 10.0f);
  for (std::int32_t k = 0; k < 4; ++k) fb.contact(k, k + 1, 10.0f);
  const double times[] = {0.0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06};
  for (std::size_t f = 0; f < 5; ++f) {
    if (f > 0) {
      fb.move(2, 0.1 * kDg, 0);
      fb.move(3, 0.1 * kDg, 0.05 * kDg).move(4, 0.1 * kDg, 0.05 * kDg);
    }
    run.frame(fb.frame(f, times[f]));
  }
  fb.clear_contacts();
  add_filler(fb, 5);
  fb.contact(16, 0, 10.0f).contact(0, 1, 10.0f).contact(1, 2, 0.1f).contact(2, 3, 10.0f).contact(3, 4, 10.0f);
  run.frame(fb.frame(5, times[5]));
  run.frame(fb.frame(6, times[6]));  // path [g1, g2] is too short to be a new chain
  run.tracker.on_finish();

  ASSERT_EQ(run.log.formed.size(), 1u);
  ASSERT_EQ(run.log.broken.size(), 1u);
  EXPECT_TRUE(run.log.unbroken.empty());
  const auto& c = run.log.broken[0];
  EXPECT_EQ(c.id, 1u);
  EXPECT_EQ(c.bodies, (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(c.formed_frame, 0u);
  EXPECT_DOUBLE_EQ(c.formed_time, 0.0);
  EXPECT_EQ(c.last_frame, 4u);
  EXPECT_DOUBLE_EQ(c.last_time, 0.04);
  EXPECT_EQ(c.broken_frame, 5u);
  EXPECT_DOUBLE_EQ(*c.broken_time, 0.05);
  EXPECT_EQ(c.broken_link(), 2u);  // labels 2 and 3
  EXPECT_EQ(c.missing_links, (std::vector<std::uint32_t>{2}));
  EXPECT_DOUBLE_EQ(c.lifetime(), 0.04);
  EXPECT_EQ(c.lifetime_frames, 4u);
  EXPECT_EQ(c.orientation, tracking::ChainOrientation::kParallel);
  EXPECT_NEAR(c.angle_deg, 0.0, 1e-9);
  EXPECT_FALSE(c.reaches_wall);
  EXPECT_EQ(run.tracker.stats().frames_tracked, 7u);

  // Creep at fractions 0, .25, .5, .75, 1 of 0.04 s: frames 0..4 exactly. After j frames,
  // label 3 has moved (0.1 j, 0) d_g and labels 4, 5 (0.1 j, 0.05 j) d_g; labels 1, 2 none.
  //   j = 2 (fraction .5): label 3 ds = 0.2; label 4 ds = sqrt(0.2^2 + 0.1^2) = 0.2236068
  //   j = 4 (fraction 1):  label 3 ds = 0.4; label 5 ds = sqrt(0.4^2 + 0.2^2) = 0.4472136
  const auto pts = tracking::chain_creep(c, run.log.broken_history[0], {1.0, 0.0}, kDg,
                                         tracking::CreepOptions{}.fractions);
  ASSERT_EQ(pts.size(), 25u);
  auto at = [&](double f, std::uint32_t label) {
    for (const auto& p : pts)
      if (p.fraction == f && p.label == label) return p;
    ADD_FAILURE() << "no point " << f << " " << label;
    return tracking::CreepPoint{};
  };
  constexpr double tol = 1e-5;  // float32 positions: ~2e-9 m / 4.5 mm
  for (std::uint32_t l = 1; l <= 5; ++l) EXPECT_NEAR(at(0.0, l).ds, 0.0, tol);
  EXPECT_DOUBLE_EQ(at(0.5, 3).time, 0.02);
  EXPECT_NEAR(at(0.5, 1).ds, 0.0, tol);
  EXPECT_NEAR(at(0.5, 2).ds, 0.0, tol);
  EXPECT_NEAR(at(0.5, 3).ds, 0.2, tol);
  EXPECT_NEAR(at(0.5, 3).ds_parallel, 0.2, tol);
  EXPECT_NEAR(at(0.5, 3).ds_transverse, 0.0, tol);
  EXPECT_NEAR(at(0.5, 4).ds, 0.2236068, tol);
  EXPECT_NEAR(at(0.25, 4).ds, std::hypot(0.1, 0.05), tol);
  EXPECT_NEAR(at(0.75, 5).ds_transverse, 0.15, tol);
  EXPECT_DOUBLE_EQ(at(1.0, 5).time, 0.04);
  EXPECT_NEAR(at(1.0, 3).ds, 0.4, tol);
  EXPECT_NEAR(at(1.0, 5).ds, 0.4472136, tol);
  EXPECT_NEAR(at(1.0, 5).ds_parallel, 0.4, tol);
  EXPECT_NEAR(at(1.0, 5).ds_transverse, 0.2, tol);
  EXPECT_EQ(at(1.0, 5).body, 4u);
}

TEST(ChainTracker, IntruderLinkIsLinkZero) {
  TrackedRun run(16);
  FrameBuilder fb(run.info);
  fb.at(16, 0, 0);
  for (std::uint32_t k = 0; k < 3; ++k) fb.at(k, 0.010 + kLink * k, 0);
  add_filler(fb, 5);
  fb.contact(16, 0, 10.0f).contact(0, 1, 10.0f).contact(1, 2, 10.0f);
  run.frame(fb.frame(0, 0.0));
  fb.clear_contacts();
  add_filler(fb, 5);
  fb.contact(0, 1, 10.0f).contact(1, 2, 10.0f);  // the intruder lost g1
  run.frame(fb.frame(1, 0.01));
  run.tracker.on_finish();
  ASSERT_EQ(run.log.broken.size(), 1u);
  EXPECT_EQ(run.log.broken[0].broken_link(), 0u);
  EXPECT_DOUBLE_EQ(run.log.broken[0].lifetime(), 0.0);  // present in one frame only
}

// Labels a, b, c, d = bodies 0..3 along +x. Frame 0: links I-a, a-b, b-c (10 N): chain
// [a, b, c] forms. Frame 1: c-d joins (10 N): the path [a, b, c, d] starts with the chain's
// list, so it is that chain grown, not a new one. Frame 2: c moves so that b -> c turns
// 60 deg (> 45) while b-c stays bearing: the path is [a, b], the start of the list: the
// chain is seen shorter and stays alive. Frame 3: b-c drops to 0.1 N: the chain breaks
// at link 2; [a, b] is too short to be a new chain.
TEST(ChainTracker, GrownOrSeenShorterKeepsIdentity) {
  TrackedRun run(16);
  FrameBuilder fb(run.info);
  fb.at(16, 0, 0);
  for (std::uint32_t k = 0; k < 4; ++k) fb.at(k, 0.010 + kLink * k, 0);
  add_filler(fb, 5);
  fb.contact(16, 0, 10.0f).contact(0, 1, 10.0f).contact(1, 2, 10.0f);
  run.frame(fb.frame(0, 0.0));
  fb.contact(2, 3, 10.0f);
  run.frame(fb.frame(1, 0.01));
  EXPECT_EQ(run.log.formed.size(), 1u);
  fb.at(2, 0.014 + kLink * std::cos(rad(60)), kLink * std::sin(rad(60)));
  run.frame(fb.frame(2, 0.02));
  EXPECT_EQ(run.log.formed.size(), 1u);
  EXPECT_TRUE(run.log.broken.empty());
  fb.clear_contacts();
  add_filler(fb, 5);
  fb.contact(16, 0, 10.0f).contact(0, 1, 10.0f).contact(1, 2, 0.1f).contact(2, 3, 10.0f);
  run.frame(fb.frame(3, 0.03));
  run.tracker.on_finish();
  ASSERT_EQ(run.log.formed.size(), 1u);
  ASSERT_EQ(run.log.broken.size(), 1u);
  const auto& c = run.log.broken[0];
  EXPECT_EQ(c.bodies, (std::vector<std::uint32_t>{0, 1, 2}));  // identity: the list at formation
  EXPECT_EQ(c.longest_seen, 4u);
  EXPECT_DOUBLE_EQ(c.last_time, 0.02);
  EXPECT_DOUBLE_EQ(*c.broken_time, 0.03);
  EXPECT_EQ(c.broken_link(), 2u);
}

// Chain [a, b, c, d] forms at frame 0; at frame 1 its far link c-d drops to 0.1 N: it breaks
// (link 3), and the path [a, b, c] (n = 3 = n_min) is not the start of an alive chain any
// more: it is a new chain, formed at frame 1.
TEST(ChainTracker, ShrinkingByALostFarLinkIsANewChain) {
  TrackedRun run(16);
  FrameBuilder fb(run.info);
  fb.at(16, 0, 0);
  for (std::uint32_t k = 0; k < 4; ++k) fb.at(k, 0.010 + kLink * k, 0);
  add_filler(fb, 5);
  fb.contact(16, 0, 10.0f).contact(0, 1, 10.0f).contact(1, 2, 10.0f).contact(2, 3, 10.0f);
  run.frame(fb.frame(0, 0.0));
  fb.clear_contacts();
  add_filler(fb, 5);
  fb.contact(16, 0, 10.0f).contact(0, 1, 10.0f).contact(1, 2, 10.0f).contact(2, 3, 0.1f);
  run.frame(fb.frame(1, 0.01));
  run.tracker.on_finish();
  ASSERT_EQ(run.log.formed.size(), 2u);
  EXPECT_EQ(run.log.formed[0].bodies, (std::vector<std::uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(run.log.formed[1].bodies, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(run.log.formed[1].id, 2u);
  EXPECT_DOUBLE_EQ(run.log.formed[1].formed_time, 0.01);
  ASSERT_EQ(run.log.broken.size(), 1u);
  EXPECT_EQ(run.log.broken[0].id, 1u);
  EXPECT_EQ(run.log.broken[0].broken_link(), 3u);
  ASSERT_EQ(run.log.unbroken.size(), 1u);  // chain 2 is alive at the end
  EXPECT_EQ(run.log.unbroken[0].id, 2u);
  EXPECT_FALSE(run.log.unbroken[0].broken());
}

// g1 (body 0) at (10, 0) mm; A = [g1, g2, g3] up at +20 deg, B = [g1, g4, g5] down at
// -20 deg. Frame 0: g1-g2 10 N beats g1-g4 6 N: the path is A. Frame 1: g1-g4 is 12 N:
// the path [g1, g4, g5] is neither the start nor an extension of A: a new chain B, while A
// (all links still bearing) stays alive. Frame 2: g4-g5 drops: B breaks. Frame 3: g2-g3
// drops: A breaks. Mean force stays under 3.5 N throughout.
TEST(ChainTracker, ChainsSharingTheFirstGrainAreTrackedSeparately) {
  TrackedRun run(16);
  FrameBuilder fb(run.info);
  const double up = rad(20), down = rad(-20);
  fb.at(16, 0, 0).at(0, 0.010, 0);
  fb.at(1, 0.010 + kLink * std::cos(up), kLink * std::sin(up));
  fb.at(2, 0.010 + 2 * kLink * std::cos(up), 2 * kLink * std::sin(up));
  fb.at(3, 0.010 + kLink * std::cos(down), kLink * std::sin(down));
  fb.at(4, 0.010 + 2 * kLink * std::cos(down), 2 * kLink * std::sin(down));
  auto contacts = [&](float g1g4, float g4g5, float g2g3) {
    fb.clear_contacts();
    add_filler(fb, 5);
    fb.contact(16, 0, 10.0f).contact(0, 1, 10.0f).contact(1, 2, g2g3).contact(0, 3, g1g4).contact(3, 4, g4g5);
  };
  contacts(6.0f, 6.0f, 10.0f);
  run.frame(fb.frame(0, 0.0));
  contacts(12.0f, 6.0f, 10.0f);
  run.frame(fb.frame(1, 0.01));
  contacts(12.0f, 0.1f, 10.0f);
  run.frame(fb.frame(2, 0.02));
  contacts(12.0f, 0.1f, 0.1f);
  run.frame(fb.frame(3, 0.03));
  run.tracker.on_finish();

  ASSERT_EQ(run.log.formed.size(), 2u);
  EXPECT_EQ(run.log.formed[0].bodies, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(run.log.formed[1].bodies, (std::vector<std::uint32_t>{0, 3, 4}));
  ASSERT_EQ(run.log.broken.size(), 2u);
  EXPECT_EQ(run.log.broken[0].id, 2u);  // B first
  EXPECT_DOUBLE_EQ(run.log.broken[0].formed_time, 0.01);
  EXPECT_DOUBLE_EQ(run.log.broken[0].last_time, 0.01);
  EXPECT_DOUBLE_EQ(*run.log.broken[0].broken_time, 0.02);
  EXPECT_EQ(run.log.broken[0].broken_link(), 2u);
  EXPECT_EQ(run.log.broken[1].id, 1u);  // then A
  EXPECT_DOUBLE_EQ(run.log.broken[1].last_time, 0.02);
  EXPECT_DOUBLE_EQ(*run.log.broken[1].broken_time, 0.03);
  EXPECT_EQ(run.log.broken[1].broken_link(), 2u);
  // Both point 20 deg off the motion: parallel.
  EXPECT_NEAR(run.log.broken[1].angle_deg, 20.0, 1e-4);
  EXPECT_NEAR(run.log.broken[0].angle_deg, -20.0, 1e-4);
  EXPECT_EQ(run.log.broken[0].orientation, tracking::ChainOrientation::kParallel);
}

// A chain up the +y axis is transverse; one that reaches the top wall is flagged.
TEST(ChainTracker, TransverseChainReachingAWall) {
  TrackedRun run(16);
  FrameBuilder fb(run.info);
  fb.at(16, 0, 0);
  for (std::uint32_t k = 0; k < 3; ++k) fb.at(k, 0.0, 0.010 + kLink * k);
  add_filler(fb, 5);
  fb.contact(16, 0, 10.0f).contact(0, 1, 10.0f).contact(1, 2, 10.0f).contact(2, sim::kWallTop, 0.1f);
  run.frame(fb.frame(0, 0.0));
  run.tracker.on_finish();
  ASSERT_EQ(run.log.unbroken.size(), 1u);
  EXPECT_EQ(run.log.unbroken[0].orientation, tracking::ChainOrientation::kTransverse);
  EXPECT_NEAR(run.log.unbroken[0].angle_deg, 90.0, 1e-4);
  EXPECT_TRUE(run.log.unbroken[0].reaches_wall);
}

// Straight three-grain chain present in frames 0..2 and broken at frame 3; a second one
// (other root) present only in frame 0. With min_lifetime_frames = 2 the first is reported
// (lifetime 2 frames) at frame 2 with its formation time 0; the second never is.
TEST(ChainTracker, MinimumLifetimeDropsShortLivedChains) {
  tracking::ChainTrackerOptions opt;
  opt.min_lifetime_frames = 2;
  TrackedRun run(20, opt);
  FrameBuilder fb(run.info);
  fb.at(20, 0, 0);
  for (std::uint32_t k = 0; k < 3; ++k) fb.at(k, 0.010 + kLink * k, 0);
  for (std::uint32_t k = 16; k < 19; ++k) fb.at(k, -0.010 - kLink * (k - 16), 0);
  add_filler(fb, 5);
  fb.contact(20, 0, 10.0f).contact(0, 1, 10.0f).contact(1, 2, 10.0f);
  fb.contact(20, 16, 10.0f).contact(16, 17, 10.0f).contact(17, 18, 10.0f);
  run.frame(fb.frame(0, 0.0));
  EXPECT_TRUE(run.log.formed.empty());
  fb.clear_contacts();
  add_filler(fb, 5);
  fb.contact(20, 0, 10.0f).contact(0, 1, 10.0f).contact(1, 2, 10.0f);
  run.frame(fb.frame(1, 0.01));
  run.frame(fb.frame(2, 0.02));
  ASSERT_EQ(run.log.formed.size(), 1u);
  EXPECT_EQ(run.log.formed[0].id, 1u);
  EXPECT_DOUBLE_EQ(run.log.formed[0].formed_time, 0.0);
  fb.clear_contacts();
  add_filler(fb, 5);
  run.frame(fb.frame(3, 0.03));
  run.tracker.on_finish();
  ASSERT_EQ(run.log.broken.size(), 1u);
  EXPECT_EQ(run.log.broken[0].lifetime_frames, 2u);
  EXPECT_EQ(run.tracker.stats().chains_formed, 2u);
  EXPECT_EQ(run.tracker.stats().chains_too_short, 1u);
}

// Ten frames at t = 0, 0.01, ..., 0.09; window [0.03, 0.08] and stride 2: frames 4, 6, 8
// (indices that are multiples of 2 inside the window).
TEST(ChainTracker, StrideAndWindowSelectFrames) {
  tracking::ChainTrackerOptions opt;
  opt.stride = 2;
  opt.t_begin = 0.03;
  opt.t_end = 0.08;
  TrackedRun run(16, opt);
  FrameBuilder fb(run.info);
  std::vector<std::size_t> seen;
  struct Seen final : tracking::ChainListener {
    std::vector<std::size_t>* out;
    void on(const tracking::FrameTracked& e) override { out->push_back(e.frame.index); }
  } listener;
  listener.out = &seen;
  run.tracker.subscribe(listener);
  const double times[] = {0.0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09};
  for (std::size_t f = 0; f < 10; ++f) run.frame(fb.frame(f, times[f]));
  run.tracker.on_finish();
  EXPECT_EQ(seen, (std::vector<std::size_t>{4, 6, 8}));
}

TEST(ChainTracker, OptionsAreValidated) {
  tracking::ChainTrackerOptions opt;
  opt.stride = 0;
  EXPECT_THROW(ChainTracker{opt}, std::exception);
  opt.stride = 1;
  opt.t_begin = 1.0;
  opt.t_end = 0.5;
  EXPECT_THROW(ChainTracker{opt}, std::exception);
}

}  // namespace
}  // namespace chainscope
