#include "apps/reported_run.hpp"

#include "apps/chains_report.hpp"
#include "apps/report_drag.hpp"
#include "apps/report_fabric.hpp"
#include "apps/resumable_run.hpp"
#include "apps/run_checkpoints.hpp"
#include "apps/run_writer_options.hpp"
#include "sim/model/errors.hpp"
#include "sim/io/run_reader.hpp"
#include "sim/io/run_writer.hpp"

namespace chainscope::apps {

namespace {

// The three reports of a run, quiet, into `dir`.
struct RunReports {
  RunReports(const std::filesystem::path& dir, bool figures)
      : fabric(fabric_options(figures), dir), drag(drag_options(figures), dir), chains(chain_options(figures), dir) {}

  void subscribe(sim::EventBus& bus) {
    bus.subscribe(fabric);
    bus.subscribe(drag);
    bus.subscribe(chains);
  }
  // A chain report that could not be written is the run's failure.
  void check() const {
    if (!chains.totals().error.empty()) throw sim::RuntimeFailure("chain report: " + chains.totals().error);
  }

  static FabricOptions fabric_options(bool figures) {
    FabricOptions o;
    o.print_table = false;
    o.figures = figures;
    return o;
  }
  static DragOptions drag_options(bool figures) {
    DragOptions o;
    o.print_table = false;
    o.figures = figures;
    return o;
  }
  static ChainReportOptions chain_options(bool figures) {
    ChainReportOptions o;
    o.figures = figures;
    o.print_summary = false;
    return o;
  }

  FabricReport fabric;
  DragReport drag;
  ChainReport chains;
};

// Runs `simulation` into `writer` (and `more`) with checkpoints; the state file goes once
// the run is whole.
sim::RunSummary run_checkpointed(sim::Simulation& simulation, sim::RunWriter& writer, double checkpoint_interval,
                                 sim::EventSink* more) {
  RunCheckpoints checkpoints(writer, simulation);
  checkpoints.attach(checkpoint_interval);
  sim::EventBus bus;
  bus.subscribe(writer);
  if (more) bus.subscribe(*more);
  const sim::RunSummary summary = simulation.run(bus);
  checkpoints.remove();
  return summary;
}

}  // namespace

sim::RunSummary run_with_reports(sim::Simulation& simulation, const sim::Scene& scene, const std::filesystem::path& dir,
                                 bool figures) {
  RunReports reports(dir, figures);
  sim::RunWriter writer(dir / "run.h5", run_writer_options(scene));
  sim::EventBus analyses;
  reports.subscribe(analyses);
  const sim::RunSummary summary = run_checkpointed(simulation, writer, scene.output.checkpoint_interval, &analyses);
  reports.check();
  return summary;
}

sim::RunSummary resume_with_reports(const std::filesystem::path& dir, int threads, bool figures) {
  sim::RunSummary summary;
  {
    const ResumableRun resumable(dir / "run.h5.part");
    const auto writer = resumable.writer(run_writer_options(resumable.scene()));
    const auto simulation = resumable.simulation(threads);
    summary = run_checkpointed(*simulation, *writer, resumable.scene().output.checkpoint_interval, nullptr);
  }
  RunReports reports(dir, figures);
  sim::EventBus bus;
  reports.subscribe(bus);
  sim::RunReader(dir / "run.h5").replay(bus);
  reports.check();
  return summary;
}

}  // namespace chainscope::apps
