// The frame/event stream (docs/analyses.md, section 1). Analyses are consumers of these
// events; the same consumer runs in-situ (subscribed to the simulator) or offline (fed by
// RunReader::replay). Order of delivery: on_start; then, in time order, contact events and
// drag samples of the steps up to and including a frame's step, then that frame; finally
// on_finish.
#pragma once
#include <vector>

#include "sim/model/run_info.hpp"

namespace chainscope::sim {

struct FrameReady { const Frame& frame; };
struct ContactMade { const ContactEvent& event; };
struct ContactBroken { const ContactEvent& event; };
struct DragSampled { const DragSample& sample; };

class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual void on_start(const RunInfo& info) {}
  virtual void on(const FrameReady& e) {}
  virtual void on(const ContactMade& e) {}
  virtual void on(const ContactBroken& e) {}
  virtual void on(const DragSampled& e) {}
  virtual void on_finish() {}
};

// Fans events out to several sinks, in subscription order.
class EventBus final : public EventSink {
 public:
  void subscribe(EventSink& sink) { sinks_.push_back(&sink); }
  bool empty() const { return sinks_.empty(); }
  void on_start(const RunInfo& info) override { for (auto* s : sinks_) s->on_start(info); }
  void on(const FrameReady& e) override { for (auto* s : sinks_) s->on(e); }
  void on(const ContactMade& e) override { for (auto* s : sinks_) s->on(e); }
  void on(const ContactBroken& e) override { for (auto* s : sinks_) s->on(e); }
  void on(const DragSampled& e) override { for (auto* s : sinks_) s->on(e); }
  void on_finish() override { for (auto* s : sinks_) s->on_finish(); }
  // Delivers a contact event as ContactMade or ContactBroken by its kind.
  void publish(const ContactEvent& ev) {
    if (ev.kind == ContactEventKind::kMade) on(ContactMade{ev}); else on(ContactBroken{ev});
  }

 private:
  std::vector<EventSink*> sinks_;
};

}  // namespace chainscope::sim
