// The few numbers a sweep or a bench keeps of one run, read back from the files its drag,
// fabric and chain reports wrote in DIR/drag, DIR/fabric, DIR/chains (docs/sweep.md,
// "Summary"). Each is a time average over the report's window with its standard error.
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace chainscope::apps {

// A time-averaged observable and its standard error (block averaging; for a count, sqrt(n)).
struct Measured {
  double value = 0.0;
  double stderr_ = 0.0;
};

struct RunMetrics {
  Measured drag;                    // <F_D> over the drag window, N (drag_summary.csv)
  std::array<Measured, 3> z, rho;   // ROI, networks all, bearing, dissipative (fabric_summary.csv)
  Measured length;                  // <L / d_g> over the fabric window (chain_length.csv)
  Measured breaks;                  // chains that broke (chains.csv)
  Measured cavity;                  // <cavity area> over the fabric window, m^2 (cavity.csv)
};

// Throws RuntimeFailure naming the file if a report is missing, InputError if it is malformed.
RunMetrics read_run_metrics(const std::filesystem::path& report_dir);

// The metrics by name, in the order of a run's metrics.csv and of a sweep's summary.csv:
// drag, z_all, z_bearing, z_dissipative, rho_all, rho_bearing, rho_dissipative,
// length_over_dg, breaks, cavity_area.
std::vector<std::pair<std::string, Measured>> named_metrics(const RunMetrics& m);

// Mean of independent samples (runs of different seeds) and its standard error, the sample
// standard deviation over sqrt(n); NaN below two samples (the mean too with none).
Measured ensemble_mean(const std::vector<double>& samples);

}  // namespace chainscope::apps
