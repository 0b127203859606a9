#include "apps/report_options.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "apps/output_file_check.hpp"
#include "sim/model/errors.hpp"

namespace chainscope::apps {

namespace {

std::optional<double> to_double(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

graph::TimeWindow parse_window(std::string_view text) {
  const auto colon = text.find(':');
  const auto bad = [&](std::string_view why) {
    return sim::InputError(fmt::format("--window {}: {}; give T0:T1 in seconds, e.g. 10:60 (either side may be empty)",
                                       text, why));
  };
  if (colon == std::string_view::npos) throw bad("no ':'");
  const auto a = text.substr(0, colon), b = text.substr(colon + 1);
  graph::TimeWindow w{-HUGE_VAL, HUGE_VAL};
  if (!a.empty()) {
    const auto v = to_double(a);
    if (!v) throw bad(fmt::format("'{}' is not a number", a));
    w.start = *v;
  }
  if (!b.empty()) {
    const auto v = to_double(b);
    if (!v) throw bad(fmt::format("'{}' is not a number", b));
    w.end = *v;
  }
  if (!(w.start < w.end)) throw bad("T0 must be below T1");
  return w;
}

graph::RegionOptions parse_regions(std::string_view text, double roi_fraction) {
  const auto x = text.find_first_of("xX");
  int n = 0, m = 0;
  bool ok = x != std::string_view::npos;
  if (ok) {
    const auto a = text.substr(0, x), b = text.substr(x + 1);
    ok = std::from_chars(a.data(), a.data() + a.size(), n).ptr == a.data() + a.size() && !a.empty() &&
         std::from_chars(b.data(), b.data() + b.size(), m).ptr == b.data() + b.size() && !b.empty();
  }
  if (!ok || n < 1 || m < 1 || n > 12 || m > 12)
    throw sim::InputError(fmt::format("--regions {}: give COLUMNSxROWS, each 1 to 12, e.g. 3x3", text));
  if (!(roi_fraction > 0.0 && roi_fraction <= 1.0))
    throw sim::InputError(fmt::format("--roi {}: the ROI fraction must be in (0, 1]", roi_fraction));
  return {n, m, roi_fraction};
}

graph::ForceMeasure parse_force(std::string_view text) {
  if (text == "normal") return graph::ForceMeasure::kNormal;
  if (text == "total") return graph::ForceMeasure::kTotal;
  throw sim::InputError(fmt::format("--force {}: allowed are normal (f_n) and total (|F|)", text));
}

std::optional<double> parse_threshold(std::string_view text) {
  if (text == "mean") return std::nullopt;
  const auto v = to_double(text);
  if (!v || *v < 0.0)
    throw sim::InputError(fmt::format("--threshold {}: give mean or a force >= 0 in N, e.g. 0.01", text));
  return v;
}

AnalysisOptions AnalysisFlags::parse() const {
  AnalysisOptions o;
  if (stride < 1) throw sim::InputError("--stride 0: the stride must be at least 1");
  o.stride = stride;
  if (!window.empty()) o.window = parse_window(window);
  o.regions = parse_regions(regions, roi);
  o.network.measure = parse_force(force);
  o.network.threshold = parse_threshold(threshold);
  return o;
}

void add_analysis_flags(CLI::App& cmd, AnalysisFlags& f, unsigned which) {
  if (which & kFlagStride)
    cmd.add_option("--stride", f.stride, "Analyse every N-th frame (frame index a multiple of N)")->capture_default_str();
  if (which & kFlagWindow)
    cmd.add_option("--window", f.window,
                   "Averaging window T0:T1 in s (default: while the intruder's centre is in the ROI's x-range)");
  if (which & kFlagRegions) {
    cmd.add_option("--regions", f.regions, "Region grid COLUMNSxROWS, numbered I.. row by row from the top-left")
        ->capture_default_str();
    cmd.add_option("--roi", f.roi, "ROI side over the cell side, in (0, 1]")->capture_default_str();
  }
  if (which & kFlagNetwork) {
    cmd.add_option("--force", f.force, "Contact force measure: normal (f_n) or total (|F|)")->capture_default_str();
    cmd.add_option("--threshold", f.threshold, "Bearing threshold: mean (the frame's mean force) or a value in N")
        ->capture_default_str();
  }
}

void check_not_input(const std::filesystem::path& output, const std::filesystem::path& input) {
  const InputFile run{input, "the input run file"};
  check_output_file("output", output, {&run, 1});
}

std::filesystem::path make_report_folder(const std::filesystem::path& dir, std::string_view sub) {
  const auto folder = dir / sub;
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (!std::filesystem::is_directory(folder))
    throw sim::InputError(fmt::format("cannot create the report folder {}{}", folder.string(),
                                      ec ? ": " + ec.message() : ""));
  return folder;
}

}  // namespace chainscope::apps
