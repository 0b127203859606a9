// `intruder.drive` from the command line to the run file (docs/physics.md, section 1.1;
// docs/run_file.md, section 1.4): a spring-driven run stores per frame the intruder's state
// and the spring's force k (V0 t - s), which `info` and `track-chains` take as they come; a
// constant force with run.duration = "travel" is refused, naming the keys.
#include <gtest/gtest.h>

#include "common/cli_run.hpp"
#include "sim/io/run_reader.hpp"

namespace {

using chainscope::testing::CliTest;

class IntruderDriveCli : public CliTest {};

TEST_F(IntruderDriveCli, SpringRunStoresTheSpringForceOfEveryFrame) {
  const std::string scene = two_grain_scene(
      "drive = \"spring\"\nspring_stiffness = 20.0\n[run]\nduration = 0.3\nframe_interval = 0.005\n");
  const auto r = run("simulate " + scene + " -o " + path("run.h5") + " --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const chainscope::sim::RunReader reader(dir_ / "run.h5");
  const auto& in = reader.scene().intruder;
  ASSERT_EQ(in.drive, chainscope::sim::IntruderDrive::kSpring);
  std::size_t moving = 0;
  for (std::size_t f = 0; f < reader.frame_count(); ++f) {
    const chainscope::sim::Frame fr = reader.read_frame(f);
    const double s = fr.intruder_position[0] - in.start.x();
    EXPECT_EQ(fr.intruder_position[1], in.start.y()) << "guided along its path, frame " << f;
    EXPECT_NEAR(fr.intruder_drive_force, in.spring_stiffness * (in.speed * fr.time - s), 1e-12) << "frame " << f;
    // The per-body copy is the same state in float32.
    const std::size_t b = 2 * static_cast<std::size_t>(reader.info().bodies.intruder_index());
    EXPECT_EQ(fr.position[b], static_cast<float>(fr.intruder_position[0]));
    EXPECT_EQ(fr.velocity[b], static_cast<float>(fr.intruder_velocity[0]));
    moving += fr.intruder_velocity[0] > 0.0 ? 1 : 0;
  }
  EXPECT_GT(moving, 0u) << "the spring never moved the intruder";
  const auto info = run("info " + path("run.h5"));
  EXPECT_NE(info.out.find("pulled by a spring of 20 N/m"), std::string::npos) << info.out;
  const auto chains = run("track-chains " + path("run.h5") + " -o " + path("."));
  EXPECT_EQ(chains.exit_code, 0) << chains.err;
}

TEST_F(IntruderDriveCli, ConstantForceNeedsADurationInSeconds) {
  const std::string scene = two_grain_scene("drive = \"force\"\n");
  const auto r = run("simulate " + scene + " -o " + path("run.h5"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("intruder.drive"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("run.duration"), std::string::npos) << r.err;
  const auto bad = run("simulate " + scene + " --set intruder.drive=\\\"pull\\\" -o " + path("run.h5"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("\"speed\", \"spring\", \"force\""), std::string::npos) << bad.err;
}

}  // namespace
