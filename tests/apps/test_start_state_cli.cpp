// Grains that cannot start a run (sim/start_state.hpp) are input errors, exit 1, naming the
// grain file's line or the key: overlapping, coincident, crossing a wall or lying on the
// intruder, faster than the Rayleigh wave; and a packing fraction that cannot be packed in
// the cell. Before, they ran into a "blow-up at step 0" (exit 2) or were accepted.
#include <gtest/gtest.h>

#include <fstream>

#include "common/cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using chainscope::testing::CliTest;

class StartState : public CliTest {
 protected:
  // A 40 mm cell, the intruder at (-0.01, 0) with radius 8 mm, and the grain file `rows`
  // (after the header line, so the first row is line 2).
  chainscope::test::CliResult simulate_rows(const std::string& header, const std::string& rows) {
    std::filesystem::remove(dir_ / "run.h5.part");
    std::ofstream(dir_ / "grains.csv") << header << "\n" << rows;
    std::ofstream(dir_ / "scene.toml") << "[cell]\nwidth = 0.04\nheight = 0.04\n[grains]\nfile = \"grains.csv\"\n"
                                          "[intruder]\nstart = [-0.01, 0.0]\nend = [0.01, 0.0]\nspeed = 0.05\n"
                                          "[run]\nduration = 0.01\n";
    return run("simulate " + path("scene.toml") + " -o " + path("run.h5"));
  }
  void expect_refused(const chainscope::test::CliResult& r, const std::string& line, const std::string& why) {
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("grains.csv:" + line), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "run.h5.part"));
    EXPECT_FALSE(fs::exists(dir_ / "run.h5"));
  }
};

TEST_F(StartState, OverlappingGrainsNameBothLines) {
  const auto r = simulate_rows("x,y,r", "0.01,0.01,0.002\n0.0,-0.012,0.002\n0.0105,0.0125,0.002\n");
  expect_refused(r, "2", "grains.csv:4");
  EXPECT_NE(r.err.find("run.max_overlap"), std::string::npos) << r.err;
}

TEST_F(StartState, CoincidentGrainsAreNamed) {
  const auto r = simulate_rows("x,y,r", "0.0,-0.012,0.002\n0.01,0.01,0.002\n0.01,0.01,0.0025\n");
  expect_refused(r, "3", "coincide");
}

TEST_F(StartState, GrainAcrossAWallIsNamed) {
  const auto r = simulate_rows("x,y,r", "0.0,-0.012,0.002\n0.0195,0.01,0.002\n");
  expect_refused(r, "3", "right wall");
}

TEST_F(StartState, GrainOnTheIntruderIsNamed) {
  const auto r = simulate_rows("x,y,r", "0.005,0.012,0.002\n-0.005,0.0,0.002\n");
  expect_refused(r, "3", "intruder");
}

TEST_F(StartState, AbsurdVelocityIsNamed) {
  const auto r = simulate_rows("x,y,r,vx,vy,omega", "0.005,0.012,0.002,1e30,0,0\n");
  expect_refused(r, "2", "Rayleigh wave speed");
  const auto spin = simulate_rows("x,y,r,vx,vy,omega", "0.005,0.012,0.002,0,0,0\n0.005,-0.012,0.002,0,0,1e7\n");
  expect_refused(spin, "3", "rim speed");
}

// Touching grains are a normal start (a relaxed packing is full of them).
TEST_F(StartState, SmallOverlapsAreAccepted) {
  const auto r = simulate_rows("x,y,r", "0.005,0.012,0.002\n0.0089,0.012,0.002\n0.005,-0.012,0.002\n");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// 120 grains in a 50 mm cell cannot reach phi = 0.84: the packing ends with overlaps
// beyond run.max_overlap.
TEST_F(StartState, PackingFractionThatCannotBePackedInTheCellIsNamed) {
  const auto r = run("simulate --set cell.width=0.05 --set cell.height=0.05 --set intruder.start=[-0.01,0] "
                     "--set intruder.end=[0.01,0] --set grains.packing_fraction=0.84 --set run.relax_time=0.01 "
                     "--set run.duration=0.01 -o " + path("run.h5"));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("grains.packing_fraction"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0.05 x 0.05 m cell"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "run.h5.part"));
}

}  // namespace
