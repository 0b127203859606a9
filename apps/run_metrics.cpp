#include "apps/run_metrics.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "sim/io/csv_table.hpp"
#include "graph/block_average.hpp"
#include "graph/network.hpp"
#include "sim/model/errors.hpp"

namespace chainscope::apps {

namespace {

namespace fs = std::filesystem;

// A report of a run that was just made; a missing one is a failure of the run, not input.
sim::CsvTable report_table(const fs::path& path) {
  if (!fs::exists(path)) throw sim::RuntimeFailure("the report " + path.string() + " is missing");
  return sim::read_csv_table(path);
}

// The block average of `column` over the rows of `path` with time in [t0, t1].
Measured window_average(const fs::path& path, const std::string& column, double t0, double t1) {
  const sim::CsvTable t = report_table(path);
  std::vector<double> v;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double time = sim::csv_number(t.rows[r], "time", path, r + 2);
    if (time >= t0 && time <= t1) v.push_back(sim::csv_number(t.rows[r], column, path, r + 2));
  }
  const graph::BlockAverage a = graph::block_average(v);
  return {a.mean, a.std_error};
}

}  // namespace

RunMetrics read_run_metrics(const fs::path& dir) {
  RunMetrics m;
  const fs::path drag = dir / "drag" / "drag_summary.csv";
  const sim::CsvTable d = report_table(drag);
  if (!d.rows.empty()) m.drag = {sim::csv_number(d.rows[0], "mean", drag, 2), sim::csv_number(d.rows[0], "stderr", drag, 2)};

  const fs::path fabric = dir / "fabric" / "fabric_summary.csv";
  const sim::CsvTable f = report_table(fabric);
  double t0 = std::nan(""), t1 = std::nan("");
  for (std::size_t r = 0; r < f.rows.size(); ++r) {
    const auto& row = f.rows[r];
    if (row.at("region") != "roi") continue;
    for (const graph::Network net : graph::kNetworks) {
      if (row.at("network") != graph::network_name(net)) continue;
      const auto k = static_cast<std::size_t>(net);
      m.z[k] = {sim::csv_number(row, "z_mean", fabric, r + 2), sim::csv_number(row, "z_stderr", fabric, r + 2)};
      m.rho[k] = {sim::csv_number(row, "rho_mean", fabric, r + 2), sim::csv_number(row, "rho_stderr", fabric, r + 2)};
    }
    t0 = sim::csv_number(row, "window_start", fabric, r + 2);
    t1 = sim::csv_number(row, "window_end", fabric, r + 2);
  }
  m.length = window_average(dir / "fabric" / "chain_length.csv", "length_over_dg", t0, t1);
  m.cavity = window_average(dir / "fabric" / "cavity.csv", "area", t0, t1);

  double broken = 0.0;
  for (const auto& row : report_table(dir / "chains" / "chains.csv").rows)
    if (!row.at("broken_time").empty()) broken += 1.0;
  m.breaks = {broken, std::sqrt(broken)};
  return m;
}

std::vector<std::pair<std::string, Measured>> named_metrics(const RunMetrics& m) {
  std::vector<std::pair<std::string, Measured>> out{{"drag", m.drag}};
  for (const auto& [name, values] : {std::pair{"z", &m.z}, std::pair{"rho", &m.rho}})
    for (const graph::Network net : graph::kNetworks)
      out.emplace_back(std::string(name) + "_" + std::string(graph::network_name(net)),
                       (*values)[static_cast<std::size_t>(net)]);
  out.emplace_back("length_over_dg", m.length);
  out.emplace_back("breaks", m.breaks);
  out.emplace_back("cavity_area", m.cavity);
  return out;
}

Measured ensemble_mean(const std::vector<double>& v) {
  const auto n = static_cast<double>(v.size());
  if (v.empty()) return {std::nan(""), std::nan("")};
  double mean = 0.0;
  for (const double x : v) mean += x;
  mean /= n;
  double var = 0.0;
  for (const double x : v) var += (x - mean) * (x - mean);
  // Sample variance (n - 1): the spread of independent samples.
  return {mean, v.size() > 1 ? std::sqrt(var / (n - 1.0) / n) : std::nan("")};
}

}  // namespace chainscope::apps
