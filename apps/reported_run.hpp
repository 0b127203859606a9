// A prepared simulation run with the drag, fabric and chain reports in-situ, into
// DIR/drag, DIR/fabric, DIR/chains, and its run file DIR/run.h5 (with run.xmf): what
// `simulate --analyze drag,fabric,chains` writes, for the commands that make many runs
// (sweep, bench). Quiet: no tables on stdout.
#pragma once
#include <filesystem>

#include "sim/scene.hpp"
#include "sim/simulation.hpp"

namespace chainscope::apps {

// Runs `simulation` (prepared) of `scene`; figures: the reports' PNG files too. Throws
// RuntimeFailure if the run or a report fails.
sim::RunSummary run_with_reports(sim::Simulation& simulation, const sim::Scene& scene, const std::filesystem::path& dir,
                                 bool figures);

}  // namespace chainscope::apps
