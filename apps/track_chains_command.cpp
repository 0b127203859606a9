// chainscope track-chains run.h5 [-o DIR]: bearing chains from the intruder, their breaks
// and the creep of their labelled grains (docs/chains.md; apps/chains_report.hpp).
#include <fmt/core.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "apps/chains_report.hpp"
#include "apps/commands.hpp"
#include "apps/report_options.hpp"
#include "apps/report_replay.hpp"
#include "apps/run_file_needs.hpp"
#include "sim/model/errors.hpp"
#include "sim/io/run_reader.hpp"

namespace chainscope::apps {

namespace {

struct TrackChainsArgs {
  std::string run;
  std::string out_dir = ".";
  AnalysisFlags flags;  // --stride, --force, --threshold
  double theta_max = 45.0;
  std::size_t n_min = 3;
  std::size_t min_lifetime_frames = 0;
  std::string window;
  std::optional<std::uint64_t> chain;
  double drag_window = 0.0;
  double creep_threshold = 0.01;
  bool no_figures = false;
};

void run_track_chains(const TrackChainsArgs& a) {
  const AnalysisOptions ao = a.flags.parse();
  ChainReportOptions o;
  o.tracker.extraction.theta_max_deg = a.theta_max;
  o.tracker.extraction.n_min = a.n_min;
  o.tracker.network = ao.network;
  o.tracker.min_lifetime_frames = a.min_lifetime_frames;
  o.tracker.stride = ao.stride;
  if (!a.window.empty()) {
    const graph::TimeWindow w = parse_window(a.window);
    o.tracker.t_begin = w.start;
    o.tracker.t_end = w.end;
  }
  o.chain = a.chain;
  o.drag.window = a.drag_window;
  o.creep.quiet_threshold = a.creep_threshold;
  o.figures = !a.no_figures;

  sim::RunReader reader(a.run);
  if (!reader.complete())
    fmt::print(stderr, "chainscope: note: {} is from an unfinished run; analysing its {} completed frames\n", a.run,
               reader.frame_count());
  require_positions(reader, "track-chains");
  require_contacts(reader, "track-chains");
  for (const char* f : {"chains.csv", "creep.csv", "creep_mean.csv", "breaks.csv"})
    check_not_input(std::filesystem::path(a.out_dir) / "chains" / f, a.run);
  ChainReport report(o, a.out_dir);
  // The reader skips frames by the tracker's own stride rule (index a multiple of N), so
  // unread frames cost nothing and the result is the one in-situ tracking gives.
  const ReplayStats st = replay_with_progress(reader, report, o.tracker.stride, "track-chains");
  std::fflush(stdout);
  fmt::print(stderr,
             "track-chains: {} frames in {:.2f} s, reading included ({:.1f} frames/s; {:.1f} per CPU second); "
             "summary and figures {:.2f} s\n",
             st.frames, st.seconds, st.frames_per_second(), st.frames_per_cpu_second(), st.finish_seconds);
  if (!report.totals().error.empty()) throw sim::RuntimeFailure("chain report: " + report.totals().error);
}

}  // namespace

void add_track_chains_command(CLI::App& app) {
  auto a = std::make_shared<TrackChainsArgs>();
  auto* cmd = app.add_subcommand(
      "track-chains",
      "Bearing chains from the intruder: identity over frames, breaks, creep of labelled grains, F_D around "
      "breaks (writes DIR/chains/)");
  cmd->add_option("run", a->run, "Run file (HDF5) written by chainscope simulate")->required();
  cmd->add_option("-o,--output", a->out_dir, "Output folder; files go to DIR/chains/")->capture_default_str();
  cmd->add_option("--theta-max", a->theta_max, "Largest turning angle between successive chain links, degrees")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 180.0));
  cmd->add_option("--n-min", a->n_min, "Shortest chain kept, grains")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--min-lifetime-frames", a->min_lifetime_frames,
                  "Report only chains alive at least this many tracked frames after formation (0: all)")
      ->capture_default_str();
  add_analysis_flags(*cmd, a->flags, kFlagStride | kFlagNetwork);
  cmd->add_option("--window", a->window, "Track frames with time in T0:T1, s (either side may be empty; default: all)");
  cmd->add_option("--chain", a->chain,
                  "Chain drawn in the per-chain figures (default: the longest-lived broken chain)");
  cmd->add_option("--drag-window", a->drag_window,
                  "Half-width of the F_D window around each break, s (0: 0.2 t_c, t_c = d_g / V0)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--creep-threshold", a->creep_threshold,
                  "Mean creep (in d_g) under which a label counts as still")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-figures", a->no_figures, "Write the CSV files and the summary only");
  cmd->callback([a] { run_track_chains(*a); });
}

}  // namespace chainscope::apps
