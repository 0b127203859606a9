// Spans of simulated time in steps of dt: round(seconds / dt), at least 1. A run counts
// its steps in an int64 and takes times as step * dt in doubles, which hold every integer
// exactly up to 2^53, so a run is at most 2^53 steps long.
#pragma once
#include <cstdint>
#include <string_view>

namespace chainscope::sim {

inline constexpr std::int64_t kMaxSteps = std::int64_t{1} << 53;

// The steps of a run's duration or relaxation. Throws InputError naming `key` (e.g.
// "run.duration") when they are more than kMaxSteps.
std::int64_t run_steps(double seconds, double dt, std::string_view key);

// The steps between two records (frames, drag samples) or of a delay: at most kMaxSteps,
// which no run reaches, so a longer interval never comes round.
std::int64_t interval_steps(double seconds, double dt);

}  // namespace chainscope::sim
