// Offline driver of the report sinks: replays a run file into one or more sinks, with a
// progress line on a terminal (stderr; quiet in pipes and when CI is set), and measures
// the rate (frames per second, reading included).
#pragma once
#include <cstddef>
#include <string_view>

#include "sim/model/event_sink.hpp"
#include "sim/io/run_reader.hpp"

namespace chainscope::apps {

struct ReplayStats {
  std::size_t frames = 0;        // frames delivered
  double seconds = 0.0;          // wall time up to the last frame: reading and per-frame analysis
  double cpu_seconds = 0.0;      // process CPU time over the same span (the rate on a loaded machine)
  double finish_seconds = 0.0;   // wall time of on_finish: summaries, tables, figures
  double frames_per_second() const { return seconds > 0 ? frames / seconds : 0.0; }
  double frames_per_cpu_second() const { return cpu_seconds > 0 ? frames / cpu_seconds : 0.0; }
};

ReplayStats replay_with_progress(const sim::RunReader& reader, sim::EventSink& sink, std::size_t stride,
                                 std::string_view label);

}  // namespace chainscope::apps
