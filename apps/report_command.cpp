// chainscope report run.h5 [-o DIR]: the drag, fabric and chain analyses of a run in one
// pass over its frames (the files of `drag`, `fabric` and `track-chains` in DIR/drag,
// DIR/fabric, DIR/chains), a picture of its force network, and one HTML page of them all,
// DIR/report.html (apps/report_page.hpp; docs/report.md).
#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "apps/chains_report.hpp"
#include "apps/commands.hpp"
#include "sim/io/csv_table.hpp"
#include "apps/figure_network.hpp"
#include "apps/report_drag.hpp"
#include "apps/report_fabric.hpp"
#include "apps/report_options.hpp"
#include "apps/report_page.hpp"
#include "apps/report_replay.hpp"
#include "apps/run_file_needs.hpp"
#include "sim/model/errors.hpp"
#include "sim/io/run_reader.hpp"

namespace chainscope::apps {

namespace {

struct ReportArgs {
  std::string run;
  std::string out_dir = ".";
  AnalysisFlags flags;
};

// The frame the page pictures: the one nearest the middle of the fabric's averaging
// window, or the middle frame if the window is empty.
std::size_t pictured_frame(const std::vector<double>& times, const std::filesystem::path& fabric_summary) {
  const sim::CsvTable s = sim::read_csv_table(fabric_summary);
  const double t = s.rows.empty() ? std::nan("")
                                  : 0.5 * (sim::csv_number(s.rows[0], "window_start", fabric_summary, 2) +
                                           sim::csv_number(s.rows[0], "window_end", fabric_summary, 2));
  if (!std::isfinite(t)) return times.size() / 2;
  std::size_t best = 0;
  for (std::size_t k = 1; k < times.size(); ++k)
    if (std::fabs(times[k] - t) < std::fabs(times[best] - t)) best = k;
  return best;
}

void run_report(const ReportArgs& a) {
  const AnalysisOptions o = a.flags.parse();
  sim::RunReader reader(a.run);
  if (!reader.complete())
    fmt::print(stderr, "chainscope: note: {} is from an unfinished run; reporting its {} completed frames\n", a.run,
               reader.frame_count());
  require_positions(reader, "report");
  require_contacts(reader, "report");
  if (reader.frame_count() == 0) throw sim::InputError(fmt::format("{} has no frames to report", a.run));
  const std::filesystem::path dir = a.out_dir;
  for (const char* f : {"report.html", "network.png", "drag/drag.csv", "fabric/fabric.csv", "chains/chains.csv"})
    check_not_input(dir / f, a.run);

  FabricOptions fo;
  fo.network = o.network;
  fo.regions = o.regions;
  fo.window = o.window;
  fo.stride = o.stride;
  fo.print_table = false;
  DragOptions d;
  d.window = o.window;
  d.roi_fraction = o.regions.roi_fraction;
  d.stride = o.stride;
  d.print_table = false;
  ChainReportOptions c;
  c.tracker.network = o.network;
  c.tracker.stride = o.stride;
  c.print_summary = false;
  FabricReport fabric(fo, dir);
  DragReport drag(d, dir);
  ChainReport chains(c, dir);
  sim::EventBus bus;
  for (sim::EventSink* s : std::initializer_list<sim::EventSink*>{&fabric, &drag, &chains}) bus.subscribe(*s);
  const ReplayStats st = replay_with_progress(reader, bus, o.stride, "report");
  if (!chains.totals().error.empty()) throw sim::RuntimeFailure("chain report: " + chains.totals().error);

  const std::vector<double> times = reader.frame_times();
  const std::size_t k = pictured_frame(times, fabric.folder() / "fabric_summary.csv");
  const sim::Frame frame = reader.read_frame(k);
  NetworkPictureOptions p;
  p.network = o.network;
  p.width_px = 1000;
  draw_network(reader.info(), frame, p, dir / "network.png");

  ReportPageInput in;
  in.run_file = a.run;
  in.info = reader.info();
  in.scene = reader.scene();
  in.complete = reader.complete();
  in.frames = times.size();
  in.first_time = times.front();
  in.last_time = times.back();
  const auto offsets = reader.contact_offsets();
  in.mean_contacts = static_cast<double>(offsets.back()) / static_cast<double>(times.size());
  in.folder = dir;
  in.network_picture = dir / "network.png";
  in.network_time = frame.time;
  in.drawn_chain = chains.totals().drawn_chain;
  const std::filesystem::path page = write_report_page(in);
  std::fflush(stdout);
  fmt::print("report: {} frames analysed in {:.2f} s; {} chains ({} broken); page {}\n", st.frames,
             st.seconds + st.finish_seconds, chains.totals().chains, chains.totals().broken, page.string());
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand(
      "report", "One HTML page of a run: scene, summary, F_D(t), fabric per network and region, chains and creep, "
                "the cavity (writes DIR/report.html with DIR/drag, DIR/fabric, DIR/chains)");
  cmd->add_option("run", a->run, "Run file (HDF5) written by chainscope simulate")->required();
  cmd->add_option("-o,--output", a->out_dir, "Output folder")->capture_default_str();
  add_analysis_flags(*cmd, a->flags);
  cmd->callback([a] { run_report(*a); });
}

}  // namespace chainscope::apps
