// `chainscope simulate` end to end: exit codes, nothing overwritten on bad input, blow-up
// detection, and a real run killed with SIGKILL leaving a file readable to its last frame.
#include <gtest/gtest.h>

#include <cstdio>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "common/cli_run.hpp"
#include "common/slurp.hpp"
#include "sim/model/errors.hpp"
#include "sim/io/run_reader.hpp"

namespace {

namespace fs = std::filesystem;

using chainscope::test::CliResult;
using chainscope::test::slurp;

class SimulateCli : public chainscope::testing::CliTest {
 protected:
  // A tiny scene from a grain file: two grains and the intruder in a 40 mm cell.
  fs::path small_scene(const std::string& extra = "") const { return two_grain_scene(extra); }

};

TEST_F(SimulateCli, RunsASmallSceneAndReportsTheSummary) {
  const auto scene = small_scene();
  const CliResult r = run("simulate " + scene.string() + " -o " + (dir_ / "run.h5").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ns per grain-step"), std::string::npos);
  EXPECT_NE(r.out.find("mean drag"), std::string::npos);
  EXPECT_TRUE(r.err.empty()) << "a pipe gets no progress line: " << r.err;
  // The cost of an awake grain is the cost per grain-step over the awake fraction.
  double per_step = 0, fraction = 0, per_awake = 0;
  ASSERT_EQ(std::sscanf(r.out.substr(r.out.find("s wall, ")).c_str(), "s wall, %lf ns per grain-step", &per_step), 1) << r.out;
  ASSERT_EQ(std::sscanf(r.out.substr(r.out.find("awake fraction")).c_str(), "awake fraction %lf", &fraction), 1) << r.out;
  const std::string awake = r.out.substr(r.out.find("wake-ups"));
  ASSERT_EQ(std::sscanf(awake.substr(awake.find("), ") + 3).c_str(), "%lf ns per awake grain-step", &per_awake), 1) << r.out;
  ASSERT_GT(fraction, 0.0);
  // Each printed to a tenth (the fraction to a thousandth): the quotient of the rounded ones within their rounding.
  EXPECT_NEAR(per_awake, per_step / fraction, 0.05 / fraction + per_step * 0.0005 / (fraction * fraction) + 0.05) << r.out;
  chainscope::sim::RunReader reader(dir_ / "run.h5");
  EXPECT_TRUE(reader.complete());
  // 0.4 s of travel at 0.01 s a frame, plus the frame at t = 0.
  EXPECT_EQ(reader.frame_count(), 41u);
  EXPECT_FALSE(fs::exists(dir_ / "run.h5.part"));
}

TEST_F(SimulateCli, FrameSkipOffReportsTheFramesBuiltAndDropped) {
  const auto scene = small_scene();
  const CliResult on = run("simulate " + scene.string() + " -o " + (dir_ / "on.h5").string());
  ASSERT_EQ(on.exit_code, 0) << on.err;
  EXPECT_EQ(on.out.find("frame skip off"), std::string::npos) << on.out;
  const CliResult r = run("simulate " + scene.string() + " --set speed.frame_skip=false -o " + (dir_ / "run.h5").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Every step builds a frame; all but the due ones (every frame but the one at t = 0) are dropped.
  long steps = 0, frames = 0, idle = 0;
  const std::size_t done = r.out.find("done: ");
  ASSERT_NE(done, std::string::npos) << r.out;
  ASSERT_EQ(std::sscanf(r.out.c_str() + done, "done: %*[0-9] grains, %ld steps, %ld frames", &steps, &frames), 2) << r.out;
  const std::size_t line = r.out.find("frame skip off: ");
  ASSERT_NE(line, std::string::npos) << r.out;
  ASSERT_EQ(std::sscanf(r.out.c_str() + line, "frame skip off: %ld frames", &idle), 1) << r.out;
  EXPECT_EQ(frames, 41);
  EXPECT_EQ(idle, steps - (frames - 1));
}

TEST_F(SimulateCli, BadKeyExitsOneAndLeavesTheOldFileAlone) {
  std::ofstream(dir_ / "run.h5") << "precious";
  std::ofstream(dir_ / "bad.toml") << "[basal]\nscael = 0.5\n";
  const CliResult r = run("simulate " + (dir_ / "bad.toml").string() + " -o " + (dir_ / "run.h5").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("basal.scael"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("basal.scale"), std::string::npos) << "suggestion: " << r.err;
  EXPECT_EQ(slurp(dir_ / "run.h5"), "precious");
  EXPECT_FALSE(fs::exists(dir_ / "run.h5.part"));
}

TEST_F(SimulateCli, BadOverrideAndBadOptionsExitOne) {
  const auto scene = small_scene();
  EXPECT_EQ(run("simulate " + scene.string() + " --set run.dt=-1 -o " + (dir_ / "a.h5").string()).exit_code, 1);
  const CliResult r = run("simulate " + scene.string() + " -o " + (dir_ / "no_such_folder" / "a.h5").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no_such_folder"), std::string::npos) << r.err;
  EXPECT_EQ(run("simulate " + scene.string() + " --analyze fabrik -o " + (dir_ / "a.h5").string()).exit_code, 1);
  EXPECT_EQ(run("simulate --set grains.packing_fraction=0.9").exit_code, 1);
  EXPECT_FALSE(fs::exists(dir_ / "a.h5"));
}

// A time step far above the Rayleigh time blows up: exit 2, the message names the step,
// a body and a smaller dt, and the frames written before stay readable in OUT.part.
TEST_F(SimulateCli, BlowUpStopsWithExitTwoAndReadableFrames) {
  std::ofstream(dir_ / "grains.csv") << "x,y,r,vx,vy\n-0.01,0.0,0.002,0.5,0\n0.01,0.0,0.002,-0.5,0\n";
  std::ofstream(dir_ / "scene.toml") << "[cell]\nwidth = 0.04\nheight = 0.04\n[grains]\nfile = \"grains.csv\"\n"
                                        "[intruder]\nenabled = false\n[basal]\nscale = 0.0\n"
                                        "[run]\ndt = 2e-4\nduration = 0.2\nframe_interval = 0.002\n";
  const CliResult r = run("simulate " + (dir_ / "scene.toml").string() + " -o " + (dir_ / "run.h5").string());
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("blow-up at step"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("grains 0 and 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("run.dt="), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "run.h5"));
  chainscope::sim::RunReader reader(dir_ / "run.h5.part");
  EXPECT_FALSE(reader.complete());
  EXPECT_GE(reader.frame_count(), 5u);  // the grains met after 0.02 s = 10 frames
  const auto f = reader.read_frame(reader.frame_count() - 1);
  EXPECT_EQ(f.body_count(), 2u);
}

// SIGKILL a real run: its OUT.part opens and holds every frame completed before the kill.
TEST_F(SimulateCli, KilledRunStaysReadableToItsLastFrame) {
  const fs::path out = dir_ / "killed.h5", part = dir_ / "killed.h5.part";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string o = out.string();
    std::freopen("/dev/null", "w", stdout);
    execl(CHAINSCOPE_BINARY, CHAINSCOPE_BINARY, "simulate", "-o", o.c_str(), "--set", "run.frame_interval=0.002",
          "--threads", "1", static_cast<char*>(nullptr));
    _exit(127);
  }
  std::size_t frames = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (frames < 4 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    if (!fs::exists(part)) continue;
    try {
      frames = chainscope::sim::RunReader(part).frame_count();
    } catch (const chainscope::sim::InputError&) {
      // not yet past its first frame
    }
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_GE(frames, 4u) << "the run did not write 4 frames in time";
  chainscope::sim::RunReader reader(part);
  EXPECT_FALSE(reader.complete());
  EXPECT_GE(reader.frame_count(), frames);
  const auto last = reader.read_frame(reader.frame_count() - 1);
  EXPECT_EQ(last.body_count(), reader.info().bodies.size());
  for (float v : last.position) ASSERT_TRUE(std::isfinite(v));
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
