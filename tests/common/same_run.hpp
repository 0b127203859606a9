// Two runs the same to the last bit: every number of every frame, every contact event,
// every drag sample (GoogleTest expectations, naming the first item that differs).
#pragma once
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "sim/model/event_sink.hpp"
#include "sim/model/frame.hpp"

namespace chainscope::testing {

inline void expect_same_frames(const std::vector<sim::Frame>& a, const std::vector<sim::Frame>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].step, b[k].step) << "frame " << k;
    EXPECT_EQ(a[k].time, b[k].time) << "frame " << k;
    EXPECT_EQ(a[k].position, b[k].position) << "frame " << k;
    EXPECT_EQ(a[k].velocity, b[k].velocity) << "frame " << k;
    EXPECT_EQ(a[k].angle, b[k].angle) << "frame " << k;
    EXPECT_EQ(a[k].angular_velocity, b[k].angular_velocity) << "frame " << k;
    ASSERT_EQ(a[k].contacts.size(), b[k].contacts.size()) << "frame " << k;
    if (!a[k].contacts.empty()) {  // (memcmp must not be given the null data() of an empty vector)
      EXPECT_EQ(0, std::memcmp(a[k].contacts.data(), b[k].contacts.data(), a[k].contacts.size() * sizeof(sim::ContactRecord)))
          << "frame " << k;
    }
  }
}

inline void expect_same_events(const std::vector<sim::ContactEvent>& a, const std::vector<sim::ContactEvent>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].time, b[k].time) << "event " << k;
    EXPECT_EQ(a[k].step, b[k].step) << "event " << k;
    EXPECT_EQ(a[k].kind, b[k].kind) << "event " << k;
    EXPECT_EQ(a[k].body_a, b[k].body_a) << "event " << k;
    EXPECT_EQ(a[k].body_b, b[k].body_b) << "event " << k;
  }
}

inline void expect_same_drags(const std::vector<sim::DragSample>& a, const std::vector<sim::DragSample>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].time, b[k].time) << "drag sample " << k;
    EXPECT_EQ(a[k].force[0], b[k].force[0]) << "drag sample " << k;
    EXPECT_EQ(a[k].force[1], b[k].force[1]) << "drag sample " << k;
    EXPECT_EQ(a[k].force_max, b[k].force_max) << "drag sample " << k;
  }
}

// Everything a run hands on, copied.
struct CollectedRun final : sim::EventSink {
  std::vector<sim::Frame> frames;
  std::vector<sim::ContactEvent> events;
  std::vector<sim::DragSample> drags;
  void on(const sim::FrameReady& e) override { frames.push_back(e.frame); }
  void on(const sim::ContactMade& e) override { events.push_back(e.event); }
  void on(const sim::ContactBroken& e) override { events.push_back(e.event); }
  void on(const sim::DragSampled& e) override { drags.push_back(e.sample); }
};

inline void expect_same_run(const CollectedRun& a, const CollectedRun& b) {
  expect_same_frames(a.frames, b.frames);
  expect_same_events(a.events, b.events);
  expect_same_drags(a.drags, b.drags);
}

}  // namespace chainscope::testing
