// DIR/summary.csv of a sweep (docs/sweep.md, "Summary"): one row per case with the values of
// the varied keys, the number of finished seeds and of failed runs, and for each metric of
// named_metrics the ensemble mean over the seeds and its standard error
// (apps/run_metrics.hpp).
#pragma once
#include <filesystem>

#include "apps/sweep_plan.hpp"

namespace chainscope::apps {

// Reads every finished run's metrics.csv under `root`, writes root/summary.csv and prints
// the table (mean F_D, ROI Z and rho of all contacts) on stdout. Returns the summary's path.
std::filesystem::path write_sweep_summary(const SweepPlan& plan, const std::filesystem::path& root);

}  // namespace chainscope::apps
