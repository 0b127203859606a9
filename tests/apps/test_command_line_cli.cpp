// The command line's own mistakes get a message that names them (docs/cli.md): an unknown
// command, a thread count out of range, OMP_NUM_THREADS, a render time outside the run,
// a frame interval below the time step, and the status of a run stopped before its end.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstdlib>
#include <string>

#include "common/cli_run.hpp"

namespace {

using chainscope::testing::CliTest;

class CommandLine : public CliTest {};

TEST_F(CommandLine, AnUnknownCommandIsNamedWithTheCommandsThereAre) {
  const auto r = run("frobnicate run.h5");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("simulate"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("track-chains"), std::string::npos) << r.err;
}

TEST_F(CommandLine, ThreadCountsOutsideTheMachineAreRefusedWithTheirRange) {
  const std::string scene = two_grain_scene();
  const std::string range = "to " + std::to_string(omp_get_num_procs()) + ", the processors";
  for (const std::string& threads : {std::string("-1"), std::to_string(omp_get_num_procs() + 1), std::string("1000")}) {
    SCOPED_TRACE(threads);
    const auto r = run("simulate " + scene + " --threads " + threads + " -o " + path("run.h5"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--threads " + threads + ": allowed 0"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(range), std::string::npos) << r.err;
    EXPECT_LT(r.err.size(), 200u) << "one short line: " << r.err;
    EXPECT_EQ(r.out.find("time step"), std::string::npos) << "refused before the run";
  }
}

TEST_F(CommandLine, ZeroThreadsTakesOmpNumThreads) {
  const std::string scene = two_grain_scene("[run]\nduration = 0.001\n");
  ::setenv("OMP_NUM_THREADS", "1", 1);
  const auto r = run("simulate " + scene + " --threads 0 -o " + path("run.h5"));
  ::unsetenv("OMP_NUM_THREADS");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(" steps, 1 threads"), std::string::npos) << r.out;
}

TEST_F(CommandLine, FrameIntervalBelowTheTimeStepIsWarnedAbout) {
  const std::string scene = two_grain_scene("[run]\nduration = 0.001\nframe_interval = 1e-9\n");
  const auto r = run("simulate " + scene + " -o " + path("run.h5"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 0.001 s at the default dt of 3.2e-6 s: 313 steps, a frame on each and one at t = 0.
  EXPECT_NE(r.err.find("shorter than the time step"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("a frame every step, 314 frames"), std::string::npos) << r.err;
  const auto quiet = run("simulate " + scene + " --set run.frame_interval=1e-4 -o " + path("run2.h5"));
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("warning"), std::string::npos) << quiet.err;
}

TEST_F(CommandLine, RenderTimeOutsideTheRunIsRefused) {
  const std::string scene = two_grain_scene("[run]\nduration = 0.05\n");
  ASSERT_EQ(run("simulate " + scene + " -o " + path("run.h5")).exit_code, 0);
  const auto late = run("render " + path("run.h5") + " --time 99 -o " + path("late.png"));
  EXPECT_EQ(late.exit_code, 1);
  EXPECT_NE(late.err.find("--time 99: no frame"), std::string::npos) << late.err;
  EXPECT_NE(late.err.find("span t = 0 .. 0.05 s"), std::string::npos) << late.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "late.png"));
  // Within half a frame interval of the last frame: that frame.
  EXPECT_EQ(run("render " + path("run.h5") + " --time 0.054 -o " + path("last.png")).exit_code, 0);
  EXPECT_EQ(run("render " + path("run.h5") + " --time -0.004 -o " + path("first.png")).exit_code, 0);
}

}  // namespace
