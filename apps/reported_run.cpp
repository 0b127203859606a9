#include "apps/reported_run.hpp"

#include "apps/chains_report.hpp"
#include "apps/report_drag.hpp"
#include "apps/report_fabric.hpp"
#include "apps/run_writer_options.hpp"
#include "sim/errors.hpp"
#include "sim/run_writer.hpp"

namespace chainscope::apps {

sim::RunSummary run_with_reports(sim::Simulation& simulation, const sim::Scene& scene, const std::filesystem::path& dir,
                                 bool figures) {
  FabricOptions fo;
  fo.print_table = false;
  fo.figures = figures;
  DragOptions d;
  d.print_table = false;
  d.figures = figures;
  ChainReportOptions c;
  c.figures = figures;
  c.print_summary = false;
  FabricReport fabric(fo, dir);
  DragReport drag(d, dir);
  ChainReport chains(c, dir);
  sim::RunWriter writer(dir / "run.h5", run_writer_options(scene));
  sim::EventBus bus;
  for (sim::EventSink* s : std::initializer_list<sim::EventSink*>{&writer, &fabric, &drag, &chains}) bus.subscribe(*s);
  const sim::RunSummary summary = simulation.run(bus);
  if (!chains.totals().error.empty()) throw sim::RuntimeFailure("chain report: " + chains.totals().error);
  return summary;
}

}  // namespace chainscope::apps
