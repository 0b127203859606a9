// chainscope render run.h5 --time T [-o net.png|net.svg]: force-network picture of the
// frame nearest T (apps/figure_network.hpp).
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "apps/commands.hpp"
#include "apps/figure_network.hpp"
#include "apps/report_options.hpp"
#include "apps/run_file_needs.hpp"
#include "sim/model/errors.hpp"
#include "sim/io/run_reader.hpp"

namespace chainscope::apps {

namespace {

struct RenderArgs {
  std::string run;
  double time = 0.0;
  std::string output = "network.png";
  AnalysisFlags flags;
  int width = 1600;
  bool no_cavity = false;
};

void run_render(const RenderArgs& a) {
  const AnalysisOptions o = a.flags.parse();
  const std::filesystem::path out = a.output;
  if (out.extension() != ".png" && out.extension() != ".svg")
    throw sim::InputError(fmt::format("-o {}: give a .png or .svg file", a.output));
  if (a.width < 100 || a.width > 20000) throw sim::InputError(fmt::format("--width {}: allowed 100 to 20000 px", a.width));
  if (!std::isfinite(a.time)) throw sim::InputError("--time must be a finite number of seconds");
  const auto folder = out.has_parent_path() ? out.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(folder))
    throw sim::InputError(fmt::format("-o {}: folder {} does not exist", a.output, folder.string()));
  check_not_input(out, a.run);

  sim::RunReader reader(a.run);
  require_positions(reader, "render");
  const auto times = reader.frame_times();
  if (times.empty()) throw sim::InputError(fmt::format("{} has no frames to draw", a.run));
  // Within half a frame interval of the first or last frame, the nearest frame is meant;
  // further out, no frame shows that moment.
  const double half = times.size() > 1 ? 0.5 * (times.back() - times.front()) / static_cast<double>(times.size() - 1) : 0.0;
  if (a.time < times.front() - half || a.time > times.back() + half)
    throw sim::InputError(fmt::format("--time {:.6g}: no frame of {} is near it; its {} frames span t = {:.6g} .. {:.6g} s",
                                      a.time, a.run, times.size(), times.front(), times.back()));
  std::size_t best = 0;
  for (std::size_t k = 1; k < times.size(); ++k)
    if (std::fabs(times[k] - a.time) < std::fabs(times[best] - a.time)) best = k;
  const sim::Frame frame = reader.read_frame(best);
  NetworkPictureOptions p;
  p.network = o.network;
  p.width_px = a.width;
  p.show_cavity = !a.no_cavity;
  draw_network(reader.info(), frame, p, out);
  fmt::print("frame {} at t = {:.6g} s (asked {:.6g} s), {} contacts -> {}\n", best, frame.time, a.time,
             frame.contacts.size(), out.string());
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render", "Picture of the force network at the frame nearest a time (PNG or SVG)");
  cmd->add_option("run", a->run, "Run file (HDF5) written by chainscope simulate")->required();
  cmd->add_option("--time", a->time, "Time in s; the nearest frame is drawn")->required();
  cmd->add_option("-o,--output", a->output, "Picture file, .png or .svg")->capture_default_str();
  add_analysis_flags(*cmd, a->flags, kFlagNetwork);
  cmd->add_option("--width", a->width, "Picture width in px")->capture_default_str();
  cmd->add_flag("--no-cavity", a->no_cavity, "Do not outline the cavity");
  cmd->callback([a] { run_render(*a); });
}

}  // namespace chainscope::apps
