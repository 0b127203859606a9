// A prepared simulation run with the drag, fabric and chain reports in-situ, into
// DIR/drag, DIR/fabric, DIR/chains, and its run file DIR/run.h5 (with run.xmf): what
// `simulate --analyze drag,fabric,chains` writes, for the commands that make many runs
// (sweep, bench). Quiet: no tables on stdout. The run keeps checkpoints in
// DIR/run.h5.state while it goes (docs/run_file.md, section 6), and a killed one is
// finished by resume_with_reports().
#pragma once
#include <filesystem>

#include "sim/scene/scene.hpp"
#include "sim/simulation.hpp"

namespace chainscope::apps {

// Runs `simulation` (prepared) of `scene`; figures: the reports' PNG files too. Throws
// RuntimeFailure if the run or a report fails.
sim::RunSummary run_with_reports(sim::Simulation& simulation, const sim::Scene& scene, const std::filesystem::path& dir,
                                 bool figures);

// Continues the killed run of DIR/run.h5.part from its checkpoint on `threads` threads
// into DIR/run.h5, then makes the three reports from the finished file (the same consumers,
// fed by its replay, give the files the in-situ reports give). Throws InputError if the run
// cannot be resumed (apps/resumable_run.hpp), RuntimeFailure if it or a report fails.
sim::RunSummary resume_with_reports(const std::filesystem::path& dir, int threads, bool figures);

}  // namespace chainscope::apps
