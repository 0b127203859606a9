// chainscope fabric run.h5 [-o DIR]: regional fabric report (docs/analyses.md, sections 3-7;
// apps/report_fabric.hpp).
#include <fmt/core.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "apps/commands.hpp"
#include "apps/report_fabric.hpp"
#include "apps/report_options.hpp"
#include "apps/report_replay.hpp"
#include "apps/run_file_needs.hpp"
#include "sim/io/run_reader.hpp"

namespace chainscope::apps {

namespace {

struct FabricArgs {
  std::string run;
  std::string out_dir = ".";
  AnalysisFlags flags;
  bool no_figures = false;
};

void run_fabric(const FabricArgs& a) {
  const AnalysisOptions o = a.flags.parse();
  sim::RunReader reader(a.run);
  if (!reader.complete())
    fmt::print(stderr, "chainscope: note: {} is from an unfinished run; analysing its {} completed frames\n", a.run,
               reader.frame_count());
  require_positions(reader, "fabric");
  FabricOptions fo;
  fo.network = o.network;
  fo.regions = o.regions;
  fo.window = o.window;
  fo.stride = o.stride;
  fo.figures = !a.no_figures;
  for (const char* f : {"fabric.csv", "fabric_summary.csv", "chain_length.csv", "cavity.csv"})
    check_not_input(std::filesystem::path(a.out_dir) / "fabric" / f, a.run);
  FabricReport report(fo, a.out_dir);
  const ReplayStats st = replay_with_progress(reader, report, o.stride, "fabric");
  std::fflush(stdout);
  fmt::print(stderr,
             "fabric: {} frames in {:.2f} s, reading included ({:.1f} frames/s; {:.1f} per CPU second); summary and "
             "figures {:.2f} s\n",
             st.frames, st.seconds, st.frames_per_second(), st.frames_per_cpu_second(), st.finish_seconds);
}

}  // namespace

void add_fabric_command(CLI::App& app) {
  auto a = std::make_shared<FabricArgs>();
  auto* cmd = app.add_subcommand(
      "fabric", "Regional anisotropy report: fabric of all/bearing/dissipative contacts x cell/roi/I..IX, chain "
                "length, cavity (writes DIR/fabric/)");
  cmd->add_option("run", a->run, "Run file (HDF5) written by chainscope simulate")->required();
  cmd->add_option("-o,--output", a->out_dir, "Output folder; files go to DIR/fabric/")->capture_default_str();
  add_analysis_flags(*cmd, a->flags);
  cmd->add_flag("--no-figures", a->no_figures, "Write the CSV files and the table only");
  cmd->callback([a] { run_fabric(*a); });
}

}  // namespace chainscope::apps
