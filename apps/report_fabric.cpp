#include "apps/report_fabric.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "apps/plot.hpp"
#include "apps/report_options.hpp"
#include "graph/block_average.hpp"

namespace chainscope::apps {

namespace {

constexpr plot::Color kNetworkColor[graph::kNetworkCount] = {
    {0.1, 0.1, 0.1}, {0.835, 0.369, 0.0}, {0.0, 0.447, 0.698}};  // all, bearing, dissipative

// Values of `v` at the frames listed in `frames`, skipping frames where `n` is 0.
std::vector<double> pick(const std::vector<double>& v, const std::vector<double>& n,
                         const std::vector<std::size_t>& frames) {
  std::vector<double> out;
  out.reserve(frames.size());
  for (std::size_t k : frames)
    if (n[k] > 0) out.push_back(v[k]);
  return out;
}

// NaN where the network has no non-rattler, so a figure shows a gap, not a false zero.
std::vector<double> masked(const std::vector<double>& v, const std::vector<double>& n) {
  std::vector<double> out(v);
  for (std::size_t k = 0; k < out.size(); ++k)
    if (n[k] == 0) out[k] = std::nan("");
  return out;
}

}  // namespace

FabricReport::FabricReport(const FabricOptions& options, std::filesystem::path out_dir)
    : options_(options), out_dir_(std::move(out_dir)) {
  if (options_.stride < 1) throw sim::InputError("fabric: the stride must be at least 1");
}

FabricReport::~FabricReport() = default;

void FabricReport::on_start(const sim::RunInfo& info) {
  info_ = info;
  regions_ = std::make_unique<graph::Regions>(graph::cell_box(info), options_.regions);
  cavity_ = std::make_unique<graph::CavityFinder>(info, options_.cavity);
  d_g_ = info.geometry.mean_grain_diameter();
  intruder_ = info.bodies.intruder_index();
  folder_ = make_report_folder(out_dir_, "fabric");
  fabric_csv_.open(folder_ / "fabric.csv", {"time", "network", "region", "n", "z", "rho", "r1", "r2", "angle_deg"});
  length_csv_.open(folder_ / "chain_length.csv", {"time", "length", "length_over_dg", "grains"});
  cavity_csv_.open(folder_ / "cavity.csv", {"time", "area", "area_over_intruder", "length", "cells"});
  series_.assign(graph::kNetworkCount * static_cast<std::size_t>(regions_->size()), {});
  times_.clear();
  intruder_x_.clear();
  length_.clear();
  length_over_dg_.clear();
  cavity_area_.clear();
  cavity_ratio_.clear();
  finished_ = false;
}

void FabricReport::on(const sim::FrameReady& e) {
  const sim::Frame& frame = e.frame;
  if (!regions_ || frame.index % options_.stride != 0) return;
  if (frame.body_count() != info_.bodies.size())
    throw sim::InputError(fmt::format("frame {} has {} bodies, the run {}", frame.index, frame.body_count(),
                                      info_.bodies.size()));
  graph_.build(frame, info_.bodies, options_.network);
  assignment_.assign(*regions_, frame, graph_.grain_count());
  const auto nreg = static_cast<std::size_t>(regions_->size());
  for (graph::Network net : graph::kNetworks) {
    calculator_.compute(graph_, net, frame, *regions_, assignment_, fabrics_);
    const auto name = graph::network_name(net);
    for (std::size_t r = 0; r < nreg; ++r) {
      const auto& f = fabrics_[r];
      fabric_csv_.row(frame.time, name, regions_->name(static_cast<int>(r)), f.n, f.z, f.rho, f.r1, f.r2, f.angle_deg);
      auto& s = series_[static_cast<std::size_t>(net) * nreg + r];
      s.z.push_back(f.z);
      s.rho.push_back(f.rho);
      s.n.push_back(static_cast<double>(f.n));
    }
  }
  const graph::ChainLength L = graph::chain_length(graph_, frame, d_g_);
  length_csv_.row(frame.time, L.length, L.length_over_dg, L.grains);
  const graph::Cavity c = cavity_->find(frame);
  cavity_csv_.row(frame.time, c.area, c.area_over_intruder, c.length, c.cells);

  times_.push_back(frame.time);
  intruder_x_.push_back(intruder_ >= 0 ? frame.position[2 * static_cast<std::size_t>(intruder_)] : std::nan(""));
  length_.push_back(L.length);
  length_over_dg_.push_back(L.length_over_dg);
  cavity_area_.push_back(c.area);
  cavity_ratio_.push_back(c.area_over_intruder);
}

void FabricReport::on_finish() {
  if (!regions_ || finished_) return;
  finished_ = true;
  fabric_csv_.close();
  length_csv_.close();
  cavity_csv_.close();

  // The window: given, or the intruder's centre inside the ROI's x-range; then narrowed
  // to the analysed frames it holds, which is what the averages are over.
  const graph::TimeWindow asked =
      options_.window ? *options_.window : graph::window_inside(times_, intruder_x_, regions_->roi().xmin, regions_->roi().xmax);
  std::vector<std::size_t> in_window;
  graph::TimeWindow window;
  for (std::size_t k = 0; k < times_.size(); ++k)
    if (asked.contains(times_[k])) {
      if (in_window.empty()) window.start = times_[k];
      window.end = times_[k];
      in_window.push_back(k);
    }
  write_summary(window, in_window);
  if (options_.figures) draw_figures(window);
}

void FabricReport::write_summary(const graph::TimeWindow& window, const std::vector<std::size_t>& in_window) {
  sim::CsvWriter csv(folder_ / "fabric_summary.csv", {"network", "region", "window_start", "window_end", "z_mean",
                                                 "z_stderr", "rho_mean", "rho_stderr", "frames", "n_mean"});
  const auto nreg = static_cast<std::size_t>(regions_->size());
  struct Row {
    graph::BlockAverage z, rho;
    double n_mean;
  };
  std::vector<Row> rows;
  for (graph::Network net : graph::kNetworks)
    for (std::size_t r = 0; r < nreg; ++r) {
      const auto& s = series_[static_cast<std::size_t>(net) * nreg + r];
      Row row;
      row.z = graph::block_average(pick(s.z, s.n, in_window));
      row.rho = graph::block_average(pick(s.rho, s.n, in_window));
      double nsum = 0.0;
      for (std::size_t k : in_window) nsum += s.n[k];
      row.n_mean = in_window.empty() ? std::nan("") : nsum / static_cast<double>(in_window.size());
      csv.row(graph::network_name(net), regions_->name(static_cast<int>(r)), window.start, window.end, row.z.mean,
              row.z.std_error, row.rho.mean, row.rho.std_error, row.z.samples, row.n_mean);
      rows.push_back(row);
    }
  csv.close();
  if (!options_.print_table) return;

  auto mean_of = [&](const std::vector<double>& v) {
    std::vector<double> x;
    for (std::size_t k : in_window) x.push_back(v[k]);
    return graph::block_average(x);
  };
  fmt::print("fabric: {} frames analysed (stride {}); ", times_.size(), options_.stride);
  if (in_window.empty()) {
    fmt::print("no analysed frame in the averaging window{}\n",
               options_.window ? "" : " (the intruder's centre never was in the ROI's x-range; try --window T0:T1)");
  } else {
    fmt::print("averages over {} frames, t = {:.4g} .. {:.4g} s{}\n", in_window.size(), window.start, window.end,
               options_.window ? "" : " (intruder's centre in the ROI's x-range)");
  }
  fmt::print("{:<12} {:<6} {:>9} {:>22} {:>22}\n", "network", "region", "n_mean", "Z (mean +- stderr)",
             "rho (mean +- stderr)");
  std::size_t k = 0;
  for (graph::Network net : graph::kNetworks)
    for (std::size_t r = 0; r < nreg; ++r, ++k) {
      const Row& row = rows[k];
      fmt::print("{:<12} {:<6} {:>9.1f} {:>11.4f} +- {:<8.4f} {:>11.4f} +- {:<8.4f}\n", graph::network_name(net),
                 regions_->name(static_cast<int>(r)), row.n_mean, row.z.mean, row.z.std_error, row.rho.mean,
                 row.rho.std_error);
    }
  const auto L = mean_of(length_over_dg_);
  const auto A = mean_of(cavity_ratio_);
  fmt::print("chain length L/d_g = {:.3f} +- {:.3f}; cavity area / intruder area = {:.3f} +- {:.3f}\n", L.mean,
             L.std_error, A.mean, A.std_error);
  fmt::print("files: {}\n", folder_.string());
}

void FabricReport::draw_figures(const graph::TimeWindow& window) const {
  if (times_.empty()) return;
  const auto nreg = static_cast<std::size_t>(regions_->size());
  auto add_window = [&](plot::Axes& ax) {
    if (!window.empty()) ax.spans.push_back({window.start, window.end, plot::kWindowShade, "window"});
  };
  auto network_lines = [&](plot::Axes& ax, std::size_t region, bool rho) {
    for (graph::Network net : graph::kNetworks) {
      const auto& s = series_[static_cast<std::size_t>(net) * nreg + region];
      auto& l = ax.add_line(std::string(graph::network_name(net)), times_, masked(rho ? s.rho : s.z, s.n));
      l.color = kNetworkColor[static_cast<std::size_t>(net)];
      l.width = 1.2;
    }
    add_window(ax);
  };

  // rho(t) and Z(t) of the three networks, whole cell and ROI.
  {
    plot::Figure fig(2, 2, 1400, 900);
    fig.title = "Fabric of the three networks (shaded: averaging window)";
    const std::size_t regs[2] = {graph::Regions::kCell, graph::Regions::kRoi};
    for (int c = 0; c < 2; ++c) {
      for (int r = 0; r < 2; ++r) {
        auto& ax = fig.panel(r, c);
        const bool rho = r == 0;
        ax.title = fmt::format("{} ({})", rho ? "anisotropy rho" : "coordination Z", regions_->name(static_cast<int>(regs[c])));
        ax.xlabel = "t (s)";
        ax.ylabel = rho ? "rho = R1 - R2" : "Z = R1 + R2";
        network_lines(ax, regs[c], rho);
      }
    }
    plot::save(fig, folder_ / "fabric_networks.png");
  }
  // One panel per region, laid out like the cell.
  for (bool rho : {true, false}) {
    const int rows = regions_->rows(), cols = regions_->columns();
    plot::Figure fig(rows, cols, std::max(900, 420 * cols), std::max(700, 300 * rows));
    fig.title = fmt::format("{} per region (I top-left, downstream column on the left)", rho ? "rho(t)" : "Z(t)");
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        auto& ax = fig.panel(r, c);
        const int region = regions_->region_at(r, c);
        ax.title = regions_->name(region);
        ax.xlabel = "t (s)";
        ax.ylabel = rho ? "rho" : "Z";
        ax.legend = r == 0 && c == cols - 1;
        network_lines(ax, static_cast<std::size_t>(region), rho);
      }
    plot::save(fig, folder_ / (rho ? "fabric_regions_rho.png" : "fabric_regions_z.png"));
  }
  {
    plot::Figure fig(1, 1, 1000, 520);
    auto& ax = fig.panel(0, 0);
    ax.title = "Chain length: farthest grain of the intruder's bearing component";
    ax.xlabel = "t (s)";
    ax.ylabel = "L / d_g";
    ax.legend = false;
    ax.add_line("L/d_g", times_, length_over_dg_);
    add_window(ax);
    plot::save(fig, folder_ / "chain_length.png");
  }
  {
    plot::Figure fig(1, 1, 1000, 520);
    auto& ax = fig.panel(0, 0);
    ax.title = "Cavity behind the intruder";
    ax.xlabel = "t (s)";
    ax.ylabel = "cavity area / intruder area";
    ax.legend = false;
    ax.add_line("area ratio", times_, cavity_ratio_);
    add_window(ax);
    plot::save(fig, folder_ / "cavity.png");
  }
}

std::unique_ptr<sim::EventSink> make_fabric_report(const FabricOptions& options, std::filesystem::path out_dir) {
  return std::make_unique<FabricReport>(options, std::move(out_dir));
}

}  // namespace chainscope::apps
