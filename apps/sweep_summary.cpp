#include "apps/sweep_summary.hpp"

#include <fmt/core.h>

#include <map>
#include <string>
#include <vector>

#include "sim/io/csv_writer.hpp"
#include "apps/sweep_run.hpp"

namespace chainscope::apps {

namespace fs = std::filesystem;

fs::path write_sweep_summary(const SweepPlan& plan, const fs::path& root) {
  std::vector<std::string> names;
  for (const auto& [name, v] : named_metrics(RunMetrics{})) names.push_back(name);
  // Per case: the finished runs' value of each metric, seed by seed.
  std::vector<std::map<std::string, std::vector<double>>> values(plan.cases.size());
  std::vector<std::size_t> finished(plan.cases.size(), 0), failed(plan.cases.size(), 0);
  for (const SweepRun& r : plan.runs) {
    const fs::path dir = root / r.folder;
    if (!fs::exists(dir / "metrics.csv")) {
      if (fs::exists(dir / "failed.txt")) ++failed[r.case_index];  // its last attempt stopped with an error
      continue;
    }
    ++finished[r.case_index];
    for (const auto& [name, m] : read_metrics_file(dir)) values[r.case_index][name].push_back(m.value);
  }
  std::vector<std::string> columns{"case"};
  columns.insert(columns.end(), plan.keys.begin(), plan.keys.end());
  columns.push_back("seeds");
  columns.push_back("failed");
  for (const auto& n : names) {
    columns.push_back(n + "_mean");
    columns.push_back(n + "_stderr");
  }
  const fs::path path = root / "summary.csv";
  sim::CsvWriter w(path, columns);
  fmt::print("{:<44} {:>5} {:>6} {:>24} {:>20} {:>20}\n", "case", "seeds", "failed", "<F_D> (N)", "ROI Z", "ROI rho");
  for (std::size_t c = 0; c < plan.cases.size(); ++c) {
    const SweepCase& sc = plan.cases[c];
    std::vector<std::string> row{sc.name};
    row.insert(row.end(), sc.values.begin(), sc.values.end());
    row.push_back(std::to_string(finished[c]));
    row.push_back(std::to_string(failed[c]));
    std::map<std::string, Measured> mean;
    for (const auto& n : names) {
      mean[n] = ensemble_mean(values[c][n]);
      row.push_back(fmt::format("{}", mean[n].value));
      row.push_back(fmt::format("{}", mean[n].stderr_));
    }
    w.row_of(row);
    const auto pm = [](const Measured& m) { return fmt::format("{:.4g} +- {:.2g}", m.value, m.stderr_); };
    fmt::print("{:<44} {:>5} {:>6} {:>24} {:>20} {:>20}\n", sc.name, finished[c], failed[c], pm(mean["drag"]),
               pm(mean["z_all"]), pm(mean["rho_all"]));
  }
  return path;
}

}  // namespace chainscope::apps
