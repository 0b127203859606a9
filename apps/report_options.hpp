// Options shared by the analysis reports (docs/cli.md, sections 5-8) and their command-line form:
//   --stride N          analyse every N-th frame (frame index a multiple of N)
//   --window T0:T1      time window of the averages, s (either side may be empty: open)
//   --regions NxM       region grid, N columns by M rows (default 3x3)
//   --roi FRACTION      ROI side over the cell side (default 0.4)
//   --force normal|total  contact force measure
//   --threshold mean|VALUE  bearing threshold: the frame's mean force, or VALUE in N
// Parsing throws sim::InputError naming the option, the value and what is allowed.
#pragma once
#include <CLI/CLI.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "graph/network.hpp"
#include "graph/regions.hpp"
#include "graph/time_window.hpp"

namespace chainscope::apps {

struct AnalysisOptions {
  std::size_t stride = 1;
  std::optional<graph::TimeWindow> window;  // nullopt: the intruder's centre in the ROI's x-range
  graph::RegionOptions regions;
  graph::NetworkOptions network;
};

graph::TimeWindow parse_window(std::string_view text);
graph::RegionOptions parse_regions(std::string_view text, double roi_fraction);
graph::ForceMeasure parse_force(std::string_view text);
std::optional<double> parse_threshold(std::string_view text);

// The flags as CLI11 fills them in; parse() checks and converts them.
struct AnalysisFlags {
  std::size_t stride = 1;
  std::string window;
  std::string regions = "3x3";
  double roi = 0.4;
  std::string force = "normal";
  std::string threshold = "mean";
  AnalysisOptions parse() const;
};

enum AnalysisFlagSet : unsigned {
  kFlagStride = 1u << 0,
  kFlagWindow = 1u << 1,
  kFlagRegions = 1u << 2,  // --regions and --roi
  kFlagNetwork = 1u << 3,  // --force and --threshold
  kFlagAll = 0xFu,
};
void add_analysis_flags(CLI::App& command, AnalysisFlags& flags, unsigned which = kFlagAll);

// Throws InputError if `output` is the same file as `input` (a report never overwrites its
// run file) or is not a regular file (apps/output_file_check.hpp).
void check_not_input(const std::filesystem::path& output, const std::filesystem::path& input);
// Creates DIR/sub and returns it; InputError if that is not possible.
std::filesystem::path make_report_folder(const std::filesystem::path& dir, std::string_view sub);

}  // namespace chainscope::apps
