// The fabric report (docs/analyses.md, section 10): an EventSink that, for every analysed
// frame, builds the contact graph and writes
//   DIR/fabric/fabric.csv        time, network, region, n, z, rho, r1, r2, angle_deg
//   DIR/fabric/chain_length.csv  time, length, length_over_dg, grains
//   DIR/fabric/cavity.csv        time, area, area_over_intruder, length, cells
// and at the end the time averages with block-averaged standard errors
//   DIR/fabric/fabric_summary.csv  network, region, window_start, window_end, z_mean,
//                                  z_stderr, rho_mean, rho_stderr, frames, n_mean
// a table on stdout, and figures next to the CSV they come from (fabric_networks.png,
// fabric_regions_rho.png, fabric_regions_z.png, chain_length.png, cavity.png).
// The same sink runs in-situ (subscribed to the simulator) and offline (RunReader::replay)
// and writes the same bytes either way.
#pragma once
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "sim/io/csv_writer.hpp"
#include "graph/cavity.hpp"
#include "graph/chain_length.hpp"
#include "graph/contact_graph.hpp"
#include "graph/fabric.hpp"
#include "graph/regions.hpp"
#include "graph/time_window.hpp"
#include "sim/model/event_sink.hpp"

namespace chainscope::apps {

struct FabricOptions {
  graph::NetworkOptions network;
  graph::RegionOptions regions;
  std::optional<graph::TimeWindow> window;  // nullopt: the intruder's centre in the ROI's x-range
  std::size_t stride = 1;                   // analyse frames whose index is a multiple of this
  graph::CavityOptions cavity;
  bool print_table = true;  // the summary table on stdout at the end
  bool figures = true;      // PNG figures at the end
};

class FabricReport final : public sim::EventSink {
 public:
  FabricReport(const FabricOptions& options, std::filesystem::path out_dir);
  ~FabricReport() override;

  void on_start(const sim::RunInfo& info) override;
  void on(const sim::FrameReady& e) override;
  void on_finish() override;

  std::size_t frames_analysed() const { return times_.size(); }
  const std::filesystem::path& folder() const { return folder_; }

 private:
  struct Series {
    std::vector<double> z, rho, n;
  };
  void write_summary(const graph::TimeWindow& window, const std::vector<std::size_t>& in_window);
  void draw_figures(const graph::TimeWindow& window) const;

  FabricOptions options_;
  std::filesystem::path out_dir_, folder_;
  sim::RunInfo info_;
  std::unique_ptr<graph::Regions> regions_;
  std::unique_ptr<graph::CavityFinder> cavity_;
  double d_g_ = 0.0;
  std::int64_t intruder_ = -1;

  graph::ContactGraph graph_;
  graph::RegionAssignment assignment_;
  graph::FabricCalculator calculator_;
  std::vector<graph::Fabric> fabrics_;
  sim::CsvWriter fabric_csv_, length_csv_, cavity_csv_;

  // Per analysed frame, for the averages and figures.
  std::vector<double> times_, intruder_x_;
  std::vector<Series> series_;  // [network * regions + region]
  std::vector<double> length_, length_over_dg_, cavity_area_, cavity_ratio_;
  bool finished_ = false;
};

std::unique_ptr<sim::EventSink> make_fabric_report(const FabricOptions& options, std::filesystem::path out_dir);

}  // namespace chainscope::apps
