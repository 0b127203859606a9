// The fabric, drag and render commands through the built binary: bad input gives exit
// code 1 and a clear message (missing, foreign, truncated run files; bad option values),
// a good run file gives the report files. The run files are written here with RunWriter
// from a hand-built frame.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/cli_run.hpp"
#include "common/frame_builder.hpp"
#include "sim/io/run_writer.hpp"

namespace chainscope::apps {
namespace {

namespace fs = std::filesystem;

class Cli : public chainscope::testing::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    // Cell [-1.25, 1.25]^2: wall | g0 | g1 | intruder, 20 frames, the intruder moving along +x.
    graph::testing::FrameBuilder b(-1.25, 1.25, -1.25, 1.25);
    const int g0 = b.grain(-1.15, 0.5, 0.1), g1 = b.grain(-0.95, 0.5, 0.1);
    const int in = b.intruder(-0.75, 0.5, 0.1);
    b.touch_wall(g0, sim::kWallLeft, 1.0f);
    b.touch(g0, g1, 2.0f);
    b.touch(g1, in, 3.0f);
    b.info.dt = 1e-3;
    b.info.scene_toml = "";
    sim::RunWriter w(run_file());
    w.on_start(b.info);
    for (int k = 0; k < 20; ++k) {
      b.frame.index = static_cast<std::size_t>(k);
      b.frame.time = 0.1 * k;
      b.frame.step = 100 * k;
      b.frame.position[4] = static_cast<float>(-1.0 + 0.125 * k);
      sim::DragSample d;
      d.time = 0.1 * k;
      d.force[0] = 1.0 + k;
      d.force_max = 2.0 + k;
      w.on(sim::DragSampled{d});
      w.on(sim::FrameReady{b.frame});
    }
    w.on_finish();
  }
  fs::path run_file() const { return dir_ / "run.h5"; }
  static std::string q(const fs::path& p) { return test::quoted(p); }
};

TEST_F(Cli, FabricDragRenderOnAGoodFile) {
  const fs::path out = dir_ / "out";
  test::CliResult r = run("fabric " + q(run_file()) + " -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.both();
  EXPECT_NE(r.both().find("frames/s"), std::string::npos) << r.both();
  for (const char* f : {"fabric.csv", "fabric_summary.csv", "chain_length.csv", "cavity.csv", "fabric_networks.png"})
    EXPECT_TRUE(fs::exists(out / "fabric" / f)) << f;
  r = run("drag " + q(run_file()) + " -o " + q(out) + " --window 0.5:1.5");
  ASSERT_EQ(r.exit_code, 0) << r.both();
  EXPECT_TRUE(fs::exists(out / "drag" / "drag_summary.csv"));
  EXPECT_TRUE(fs::exists(out / "drag" / "drag.png"));
  r = run("render " + q(run_file()) + " --time 0.42 -o " + q(out / "net.svg"));
  ASSERT_EQ(r.exit_code, 0) << r.both();
  EXPECT_NE(r.both().find("frame 4 "), std::string::npos) << r.both();  // nearest to 0.42 s is 0.4 s
  EXPECT_TRUE(fs::exists(out / "net.svg"));
  r = run("render " + q(run_file()) + " --time 1 -o " + q(out / "net.png") + " --force total --threshold 0.5");
  ASSERT_EQ(r.exit_code, 0) << r.both();
  EXPECT_TRUE(fs::exists(out / "net.png"));
}

TEST_F(Cli, MissingForeignAndTruncatedFilesExitWith1) {
  test::CliResult r = run("fabric " + q(dir_ / "nope.h5") + " -o " + q(dir_));
  EXPECT_EQ(r.exit_code, 1) << r.both();
  EXPECT_NE(r.both().find("nope.h5"), std::string::npos) << r.both();
  EXPECT_NE(r.both().find("error"), std::string::npos) << r.both();

  const fs::path foreign = dir_ / "foreign.h5";
  std::ofstream(foreign) << "time,x\n0,1\n";
  r = run("fabric " + q(foreign) + " -o " + q(dir_));
  EXPECT_EQ(r.exit_code, 1) << r.both();
  EXPECT_NE(r.both().find("foreign.h5"), std::string::npos) << r.both();
  r = run("drag " + q(foreign) + " -o " + q(dir_));
  EXPECT_EQ(r.exit_code, 1) << r.both();
  r = run("render " + q(foreign) + " --time 0 -o " + q(dir_ / "x.png"));
  EXPECT_EQ(r.exit_code, 1) << r.both();

  const fs::path truncated = dir_ / "truncated.h5";
  fs::copy_file(run_file(), truncated);
  fs::resize_file(truncated, fs::file_size(truncated) / 2);
  r = run("fabric " + q(truncated) + " -o " + q(dir_ / "t"));
  EXPECT_EQ(r.exit_code, 1) << r.both();
  EXPECT_NE(r.both().find("truncated.h5"), std::string::npos) << r.both();
  r = run("drag " + q(truncated) + " -o " + q(dir_ / "t"));
  EXPECT_EQ(r.exit_code, 1) << r.both();
}

TEST_F(Cli, BadOptionValuesExitWith1) {
  const std::string f = "fabric " + q(run_file()) + " -o " + q(dir_ / "o") + " ";
  for (const char* bad : {"--regions 0x3", "--regions three", "--roi 0", "--roi 1.5", "--force tangential",
                          "--threshold -2", "--threshold big", "--window 5:1", "--window 3", "--stride 0"}) {
    const test::CliResult r = run(f + bad);
    EXPECT_EQ(r.exit_code, 1) << bad << "\n" << r.both();
    EXPECT_FALSE(r.both().empty()) << bad;
  }
  test::CliResult r = run("render " + q(run_file()) + " --time 0 -o " + q(dir_ / "net.jpg"));
  EXPECT_EQ(r.exit_code, 1) << r.both();
  EXPECT_NE(r.both().find(".png or .svg"), std::string::npos) << r.both();
  r = run("render " + q(run_file()) + " -o " + q(dir_ / "net.png"));  // no --time
  EXPECT_EQ(r.exit_code, 1) << r.both();
  // The run file is never overwritten: a picture named like it is refused before anything is written.
  const auto size = fs::file_size(run_file());
  const fs::path svg_named = dir_ / "run.svg";
  fs::copy_file(run_file(), svg_named);
  r = run("render " + q(svg_named) + " --time 0 -o " + q(svg_named));
  EXPECT_EQ(r.exit_code, 1) << r.both();
  EXPECT_EQ(fs::file_size(svg_named), size);
}

}  // namespace
}  // namespace chainscope::apps
