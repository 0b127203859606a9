// `chainscope info` end to end: runs the built binary on good, incomplete and bad files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/cli_run.hpp"
#include "sim/io/run_writer.hpp"

namespace {

namespace fs = std::filesystem;
using namespace chainscope::sim;
using chainscope::test::CliResult;
using chainscope::test::run_chainscope;

class InfoCli : public chainscope::testing::CliTest {
 protected:
  static std::string quoted(const fs::path& p) { return chainscope::test::quoted(p); }

  // A small run: 6 grains (4 small, 2 large) and the intruder, `frames` frames of 3 contacts,
  // a drag sample and two events per frame. Finished unless `finish` is false.
  // `stop_reason`: for a run that does not finish, closed as a failed or stopped run is
  // (RunWriter::close_unfinished); empty: abandoned, as a killed run's writer is.
  void write_run(const fs::path& path, int frames, bool finish, const std::string& stop_reason = "") const {
    RunInfo info;
    info.scene_toml = "[cell]\nwidth = 0.1\nheight = 0.1\n[intruder]\nstart = [-0.03, 0.0]\nend = [0.03, 0.0]\n";
    info.created = "2024-05-01T12:00:00Z";
    info.dt = 1e-5;
    info.intruder_floor_friction = 0.388;
    for (int i = 0; i < 6; ++i) {
      const double r = i < 4 ? 0.002 : 0.0025;
      info.bodies.radius.push_back(r);
      info.bodies.mass.push_back(1280.0 * M_PI * r * r * 0.0032);
      info.bodies.kind.push_back(0);
    }
    info.bodies.radius.push_back(0.008);
    info.bodies.mass.push_back(0.0056);
    info.bodies.kind.push_back(1);
    info.walls = {-0.05, 0.05, -0.05, 0.05};
    RunWriter writer(path);
    writer.on_start(info);
    for (int f = 0; f < frames; ++f) {
      ContactEvent made{f * 0.01, 1000 * f, ContactEventKind::kMade, 0, 6};
      ContactEvent broken{f * 0.01, 1000 * f, ContactEventKind::kBroken, 1, kWallLeft};
      writer.on(ContactMade{made});
      writer.on(ContactBroken{broken});
      DragSample d;
      d.time = f * 0.01;
      d.force[0] = 0.3;
      d.force[1] = 0.4;  // |F| = 0.5 N
      d.force_max = 0.6;
      writer.on(DragSampled{d});
      Frame fr;
      fr.time = f * 0.01;
      fr.step = 1000 * f;
      fr.position.assign(14, 0.01f);
      fr.velocity.assign(14, 0.0f);
      fr.angle.assign(7, 0.0f);
      fr.angular_velocity.assign(7, 0.0f);
      fr.contacts.resize(3);
      writer.on(FrameReady{fr});
    }
    if (finish) writer.on_finish();
    else if (!stop_reason.empty()) writer.close_unfinished(stop_reason);
  }

};

TEST_F(InfoCli, MissingFileExitsOneNamingIt) {
  const fs::path path = dir_ / "absent.h5";
  const CliResult r = run("info " + quoted(path));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(path.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no such file"), std::string::npos) << r.err;
}

TEST_F(InfoCli, ForeignFileExitsOneNamingIt) {
  const fs::path path = dir_ / "table.h5";
  std::ofstream(path) << "x,y\n1,2\n";
  const CliResult r = run("info " + quoted(path));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(path.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not an HDF5 file"), std::string::npos) << r.err;
}

TEST_F(InfoCli, ValidFileSummary) {
  const fs::path path = dir_ / "run.h5";
  write_run(path, 5, true);
  const CliResult r = run("info " + quoted(path));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("frames            5, t = 0 .. 0.04 s, every 0.01 s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("complete"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("6: 4 small (d = 4 mm), 2 large (d = 5 mm)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3.0 per frame"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mean |F_D| = 0.5 N"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("10: 5 contacts made, 5 broken"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.388 N"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("incomplete"), std::string::npos) << r.out;

  const CliResult s = run("info --scene " + quoted(path));
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(s.out.find("width = 0.1"), std::string::npos) << s.out;
}

TEST_F(InfoCli, IncompleteFileSaysUpToWhichFrame) {
  const fs::path path = dir_ / "run.h5";
  write_run(path, 4, false);  // the writer is destroyed without finishing, as after a failure
  const CliResult r = run("info " + quoted(fs::path(path.string() + ".part")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("incomplete: readable up to frame 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("still going, or was killed)"), std::string::npos) << r.out;
}

TEST_F(InfoCli, StoppedRunSaysWhyUnlikeAKilledOne) {
  const fs::path path = dir_ / "run.h5";
  write_run(path, 4, false, "No space left on device");
  const CliResult r = run("info " + quoted(fs::path(path.string() + ".part")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("incomplete: readable up to frame 3 (4 frames, counted from 0; stopped: No space left on device)"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("killed"), std::string::npos) << r.out;
}

TEST_F(InfoCli, NoArgumentExitsOne) {
  const CliResult r = run("info");
  EXPECT_EQ(r.exit_code, 1);
}

}  // namespace
