// A run's length in steps must be countable (sim/step_count.hpp): a duration or relaxation
// too long for its dt is an input error naming the key, found before any work, and an
// interval longer than any run never comes round again (no overflow into "every step").
#include <gtest/gtest.h>

#include "common/cli_run.hpp"
#include "sim/io/run_reader.hpp"

namespace {

namespace fs = std::filesystem;
using chainscope::testing::CliTest;

class RunPlan : public CliTest {};

TEST_F(RunPlan, DurationBeyondCountableStepsIsAnInputError) {
  const std::string scene = two_grain_scene();
  for (const char* duration : {"3e13", "1e13"}) {
    const auto r = run("simulate " + scene + " --set run.duration=" + duration + " -o " + path("run.h5"));
    EXPECT_EQ(r.exit_code, 1) << duration << ": " << r.out << r.err;
    EXPECT_NE(r.err.find("run.duration"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("2^53"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "run.h5.part"));
  }
}

// A packed scene (the built-in demo): refused before the packing is made.
TEST_F(RunPlan, RelaxationBeyondCountableStepsIsAnInputError) {
  const auto r = run("simulate --set run.relax_time=1e300 -o " + path("run.h5"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("run.relax_time"), std::string::npos) << r.err;
}

TEST_F(RunPlan, IntervalsLongerThanAnyRunNeverComeRound) {
  const std::string scene = two_grain_scene();
  const auto r = run("simulate " + scene +
                     " --set run.duration=0.01 --set run.frame_interval=1e300 --set run.drag_interval=1e300 -o " +
                     path("run.h5"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const chainscope::sim::RunReader reader(dir_ / "run.h5");
  EXPECT_EQ(reader.frame_count(), 1u);  // the frame at t = 0 only
  EXPECT_TRUE(reader.read_drag().empty());
}

}  // namespace
