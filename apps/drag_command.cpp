// chainscope drag run.h5 [-o DIR]: drag on the intruder (docs/analyses.md, section 8;
// apps/report_drag.hpp).
#include <fmt/core.h>

#include <filesystem>
#include <memory>

#include "apps/commands.hpp"
#include "apps/report_drag.hpp"
#include "apps/report_options.hpp"
#include "apps/report_replay.hpp"
#include "sim/io/run_reader.hpp"

namespace chainscope::apps {

namespace {

struct DragArgs {
  std::string run;
  std::string out_dir = ".";
  AnalysisFlags flags;
  bool no_figures = false;
};

void run_drag(const DragArgs& a) {
  const AnalysisOptions o = a.flags.parse();
  sim::RunReader reader(a.run);
  if (!reader.complete())
    fmt::print(stderr, "chainscope: note: {} is from an unfinished run; using its {} completed frames\n", a.run,
               reader.frame_count());
  DragOptions d;
  d.window = o.window;
  d.roi_fraction = o.regions.roi_fraction;
  d.stride = o.stride;
  d.figures = !a.no_figures;
  for (const char* f : {"drag.csv", "drag_summary.csv"})
    check_not_input(std::filesystem::path(a.out_dir) / "drag" / f, a.run);
  DragReport report(d, a.out_dir);
  replay_with_progress(reader, report, o.stride, "drag");
}

}  // namespace

void add_drag_command(CLI::App& app) {
  auto a = std::make_shared<DragArgs>();
  auto* cmd = app.add_subcommand("drag", "Drag on the intruder F_D(t): time series, mean with block-averaged "
                                         "standard error, fluctuations (writes DIR/drag/)");
  cmd->add_option("run", a->run, "Run file (HDF5) written by chainscope simulate")->required();
  cmd->add_option("-o,--output", a->out_dir, "Output folder; files go to DIR/drag/")->capture_default_str();
  add_analysis_flags(*cmd, a->flags, kFlagStride | kFlagWindow | kFlagRegions);
  cmd->add_flag("--no-figures", a->no_figures, "Write the CSV files and the table only");
  cmd->callback([a] { run_drag(*a); });
}

}  // namespace chainscope::apps
