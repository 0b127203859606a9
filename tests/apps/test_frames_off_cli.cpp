// A run written with output.frames = false (docs/run_file.md, "/frames") holds no positions:
// `drag` finds the intruder on its path from the stored scene and gives the same report as
// for the run with positions; `render`, `fabric` and `track-chains` need the positions and
// say so (exit 1) instead of crashing.
#include <gtest/gtest.h>

#include "common/cli_run.hpp"

namespace {

using chainscope::testing::CliTest;
using chainscope::test::slurp;

class FramesOff : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    const std::string scene = two_grain_scene();
    ASSERT_EQ(run("simulate " + scene + " -o " + path("on.h5")).exit_code, 0);
    const auto r = run("simulate " + scene + " --set output.frames=false -o " + path("off.h5"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
};

TEST_F(FramesOff, DragGivesTheReportOfTheRunWithPositions) {
  const auto on = run("drag " + path("on.h5") + " --no-figures -o " + path("on"));
  ASSERT_EQ(on.exit_code, 0) << on.err;
  const auto off = run("drag " + path("off.h5") + " --no-figures -o " + path("off"));
  ASSERT_EQ(off.exit_code, 0) << off.err;
  const std::string summary = slurp(dir_ / "on" / "drag" / "drag_summary.csv");
  ASSERT_NE(summary.find('\n'), std::string::npos);
  EXPECT_EQ(slurp(dir_ / "off" / "drag" / "drag_summary.csv"), summary);
  const std::string samples = slurp(dir_ / "on" / "drag" / "drag.csv");
  EXPECT_GT(std::count(samples.begin(), samples.end(), '\n'), 100);  // 400 samples and the header
  EXPECT_EQ(slurp(dir_ / "off" / "drag" / "drag.csv"), samples);
}

TEST_F(FramesOff, RenderSaysThereAreNoPositions) {
  const auto r = run("render " + path("off.h5") + " --time 0.02 -o " + path("net.png"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("output.frames = false"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "net.png"));
}

TEST_F(FramesOff, FabricAndTrackChainsSayThereAreNoPositions) {
  for (const char* command : {"fabric", "track-chains"}) {
    const auto r = run(std::string(command) + " " + path("off.h5") + " -o " + path("reports"));
    EXPECT_EQ(r.exit_code, 1) << command << ": " << r.err;
    EXPECT_NE(r.err.find("output.frames = false"), std::string::npos) << command << ": " << r.err;
    EXPECT_NE(r.err.find(command), std::string::npos) << r.err;
  }
}

}  // namespace
