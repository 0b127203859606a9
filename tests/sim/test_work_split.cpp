// WorkSplit: per-thread ranges that follow the threads' measured speed.
#include <gtest/gtest.h>

#include "sim/work_split.hpp"

using chainscope::sim::WorkSplit;

namespace {

// The ranges of every thread tile [0, n) in thread order, without gaps or overlaps.
void expect_tiling(const WorkSplit& split, int threads, std::int64_t n) {
  std::int64_t next = 0;
  for (int t = 0; t < threads; ++t) {
    std::int64_t begin, end;
    split.range(t, n, begin, end);
    EXPECT_EQ(begin, next) << "thread " << t;
    EXPECT_LE(begin, end);
    next = end;
  }
  EXPECT_EQ(next, n);
}

// 400 calls of two threads whose time per item is 1 and `slow` (thread 1's per item).
void train_two(WorkSplit& split, double slow) {
  split.start(2);
  for (int call = 0; call < 400; ++call) {
    split.record(0, split.share(0) * 1.0);
    split.record(1, split.share(1) * slow);
    split.finish();
  }
}

}  // namespace

TEST(WorkSplit, EqualSharesAtFirstAndRangesTile) {
  WorkSplit split;
  split.start(3);
  for (const std::int64_t n : {0, 1, 2, 7, 1000, 15364}) expect_tiling(split, 3, n);
  std::int64_t b, e;
  split.range(1, 960, b, e);
  EXPECT_EQ(b, 320);
  EXPECT_EQ(e, 640);
}

TEST(WorkSplit, CutsFallOnMultiplesOfEightItems) {
  // A range that starts on an odd item starts off the arrays' 16-byte alignment, which
  // alone makes a streaming loop about 1.25x slower on that thread.
  WorkSplit split;
  split.start(3);
  std::int64_t b, e;
  split.range(1, 900, b, e);
  EXPECT_EQ(b, 304);  // a third of 900 is 300: the nearest multiple of 8
  EXPECT_EQ(e, 600);
  split.range(2, 900, b, e);
  EXPECT_EQ(b, 600);
  EXPECT_EQ(e, 900);  // the last range ends at n
  train_two(split, 1.7);
  for (const std::int64_t n : {15364, 7925, 13}) {
    split.range(1, n, b, e);
    EXPECT_EQ(b % 8, 0) << n;
    expect_tiling(split, 2, n);
  }
}

TEST(WorkSplit, SharesFollowSpeedTowardsEqualTimes) {
  // Thread 1 is twice as slow per item: equal times need shares 2/3 and 1/3.
  WorkSplit split;
  train_two(split, 2.0);
  EXPECT_NEAR(split.share(0), 2.0 / 3.0, 1e-6);
  EXPECT_NEAR(split.share(1), 1.0 / 3.0, 1e-6);
  expect_tiling(split, 2, 15364);
}

TEST(WorkSplit, AStalledThreadKeepsAFloorAndANewCountResets) {
  WorkSplit split;
  train_two(split, 1e6);  // thread 1 nearly stopped
  EXPECT_GE(split.share(1), 0.1 / 2 - 1e-12);
  EXPECT_NEAR(split.share(0) + split.share(1), 1.0, 1e-12);
  // A missing timing keeps the split as it is.
  const double before = split.share(0);
  split.record(1, 0.0);
  split.finish();
  EXPECT_EQ(split.share(0), before);
  split.start(4);
  for (int t = 0; t < 4; ++t) EXPECT_DOUBLE_EQ(split.share(t), 0.25);
}

TEST(WorkSplit, ASerialCallTakesEverythingAndKeepsTheLearnedShares) {
  WorkSplit split;
  train_two(split, 3.0);
  const double learned = split.share(0);
  EXPECT_NEAR(learned, 0.75, 1e-6);
  split.start(1);
  std::int64_t b, e;
  split.range(0, 1600, b, e);
  EXPECT_EQ(b, 0);
  EXPECT_EQ(e, 1600);
  split.record(0, 1.0);
  split.finish();
  split.start(2);
  EXPECT_EQ(split.share(0), learned);
  split.range(1, 1600, b, e);
  EXPECT_EQ(b, 1200);
  EXPECT_EQ(e, 1600);
}

TEST(WorkSplit, EveryThreadButTheLastWalksTheEndOfItsRangeDown) {
  struct Piece {
    std::int64_t begin, end;
    bool down;
    bool operator==(const Piece&) const = default;
  };
  const auto pieces = [](int t, int threads, std::int64_t begin, std::int64_t end) {
    std::vector<Piece> got;
    WorkSplit::walk(t, threads, begin, end, [&](std::int64_t b, std::int64_t e, bool down) { got.push_back({b, e, down}); });
    return got;
  };
  const std::int64_t tail = WorkSplit::kDownTail;
  // Alone, a thread has no cut to walk away from.
  EXPECT_EQ(pieces(0, 1, 0, 5000), (std::vector<Piece>{{0, 5000, false}}));
  // Two threads: thread 0 walks up to the tail and the tail down; thread 1 walks up from the cut.
  EXPECT_EQ(pieces(0, 2, 0, 2000), (std::vector<Piece>{{0, 2000 - tail, false}, {2000 - tail, 2000, true}}));
  EXPECT_EQ(pieces(1, 2, 2000, 5000), (std::vector<Piece>{{2000, 5000, false}}));
  // A range no longer than the tail is walked down whole; an empty one not at all.
  EXPECT_EQ(pieces(0, 2, 100, 100 + tail), (std::vector<Piece>{{100, 100 + tail, true}}));
  EXPECT_EQ(pieces(1, 4, 100, 300), (std::vector<Piece>{{100, 300, true}}));
  EXPECT_TRUE(pieces(0, 2, 7, 7).empty());
  // Four threads: every cut has a down tail below it, the last range none.
  EXPECT_EQ(pieces(2, 4, 4000, 6000).back(), (Piece{6000 - tail, 6000, true}));
  EXPECT_EQ(pieces(3, 4, 6000, 8000), (std::vector<Piece>{{6000, 8000, false}}));
}
