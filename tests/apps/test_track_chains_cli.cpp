// track-chains end to end: bad input gives exit 1 with a clear message; the report written
// in-situ (the sink fed the live stream) and offline (the same stream written to a run
// file, then `chainscope track-chains`) are the same files, byte for byte.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>

#include <fmt/core.h>

#include "apps/chains_report.hpp"
#include "common/cli_run.hpp"
#include "common/slurp.hpp"
#include "sim/io/run_writer.hpp"
#include "common/synthetic_run.hpp"

namespace chainscope {
namespace {

namespace fs = std::filesystem;

using test::slurp;

using TrackChainsCli = chainscope::testing::CliTest;

TEST_F(TrackChainsCli, MissingRunFileIsBadInput) {
  const auto r = run("track-chains '" + (dir_ / "no_such_run.h5").string() + "' -o '" + dir_.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("no_such_run.h5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "chains" / "chains.csv"));
}

TEST_F(TrackChainsCli, ForeignFileIsBadInput) {
  std::ofstream(dir_ / "notes.h5") << "this is not an HDF5 run file\n";
  const auto r = run("track-chains '" + (dir_ / "notes.h5").string() + "' -o '" + dir_.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("notes.h5"), std::string::npos) << r.err;
}

TEST_F(TrackChainsCli, BadOptionsAreBadInput) {
  test::SyntheticRun syn({.columns = 6, .rows = 6, .frames = 3});
  {
    sim::RunWriter w(dir_ / "small.h5");
    syn.emit(w);
  }
  const std::string file = "'" + (dir_ / "small.h5").string() + "' -o '" + dir_.string() + "'";
  auto r = run("track-chains " + file + " --theta-max 200");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("theta-max"), std::string::npos) << r.err;
  r = run("track-chains " + file + " --window 5:1");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("--window 5:1"), std::string::npos) << r.err;
  r = run("track-chains " + file + " --stride 0");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  r = run("track-chains " + file);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// Every file of DIR/chains/ in `a` has a byte-identical twin in `b`, and vice versa.
void expect_same_folder(const fs::path& a, const fs::path& b) {
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    ++files;
    const auto twin = b / e.path().filename();
    ASSERT_TRUE(fs::exists(twin)) << twin;
    EXPECT_TRUE(slurp(e.path()) == slurp(twin)) << e.path().filename() << " differs";
  }
  std::size_t files_b = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(b)) ++files_b;
  EXPECT_EQ(files, files_b);
}

TEST_F(TrackChainsCli, InSituAndOfflineReportsAreIdentical) {
  test::SyntheticRun syn({.columns = 16, .rows = 16, .frames = 60});
  for (const auto& [flags, stride, min_life] :
       {std::tuple<std::string, std::size_t, std::size_t>{"", 1, 0}, {"--stride 2 --min-lifetime-frames 1", 2, 1}}) {
    const auto insitu = dir_ / ("insitu" + std::to_string(stride));
    const auto offline = dir_ / ("offline" + std::to_string(stride));
    apps::ChainReportOptions opt;
    opt.tracker.stride = stride;
    opt.tracker.min_lifetime_frames = min_life;
    opt.print_summary = false;
    // In-situ: the report and the run writer subscribed to the same live stream.
    sim::EventBus bus;
    apps::ChainReport report(opt, insitu);
    sim::RunWriter writer(dir_ / "syn.h5");
    bus.subscribe(writer);
    bus.subscribe(report);
    syn.emit(bus);
    ASSERT_TRUE(report.totals().error.empty()) << report.totals().error;
    // 33 chains (all broken) with every frame; fewer when every other frame is skipped
    // and one-frame chains are dropped.
    EXPECT_GT(report.totals().chains, stride == 1 ? 20u : 1u);
    EXPECT_GT(report.totals().broken, stride == 1 ? 20u : 1u);
    ASSERT_TRUE(report.totals().drawn_chain.has_value());
    // Offline: the command on the file.
    const auto r = run("track-chains '" + (dir_ / "syn.h5").string() + "' -o '" + offline.string() + "' " + flags);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("chains found"), std::string::npos) << r.out;
    expect_same_folder(insitu / "chains", offline / "chains");
    for (const char* f : {"chains.csv", "creep.csv", "creep_mean.csv", "breaks.csv", "creep_mean.png", "drag_breaks.png"})
      EXPECT_TRUE(fs::exists(offline / "chains" / f)) << f;
    const auto id = *report.totals().drawn_chain;
    for (const auto& f : {fmt::format("chain_{}_formed.png", id), fmt::format("chain_{}_broken.png", id),
                          fmt::format("creep_chain_{}.png", id), fmt::format("chain_{}_network.csv", id)})
      EXPECT_TRUE(fs::exists(offline / "chains" / f)) << f;
    fs::remove(dir_ / "syn.h5");
  }
}

// A report that cannot be written keeps its error for the command, which reports it once
// as a run-time failure; the sink itself prints nothing.
TEST_F(TrackChainsCli, UnwritableReportKeepsItsErrorAndPrintsNothing) {
  test::SyntheticRun syn({.columns = 12, .rows = 12, .frames = 30});
  apps::ChainReportOptions opt;
  opt.print_summary = false;
  opt.figures = false;
  apps::ChainReport report(opt, dir_);
  // The report's folder, made by the report, is replaced by a file before it writes.
  fs::remove_all(dir_ / "chains");
  std::ofstream(dir_ / "chains") << "a file where the report's folder was\n";
  ::testing::internal::CaptureStderr();
  syn.emit(report);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_FALSE(report.totals().error.empty());
  EXPECT_EQ(err, "");
}

// The stable columns of the report files (docs/chains.md, section 2), in order.
TEST_F(TrackChainsCli, ReportFilesStartWithTheStableColumns) {
  test::SyntheticRun syn({.columns = 12, .rows = 12, .frames = 30});
  apps::ChainReportOptions opt;
  opt.print_summary = false;
  opt.figures = false;
  apps::ChainReport report(opt, dir_);
  syn.emit(report);
  auto header = [&](const char* f) {
    std::ifstream in(dir_ / "chains" / f);
    std::string line;
    std::getline(in, line);
    return line;
  };
  EXPECT_EQ(header("chains.csv").rfind("chain,n_grains,formed_time,last_time,broken_time,lifetime,lifetime_over_tc,"
                                       "broken_link,orientation,reaches_wall,bodies",
                                       0),
            0u);
  EXPECT_EQ(header("creep.csv").rfind("chain,label,body,fraction,time,ds,ds_parallel,ds_transverse", 0), 0u);
  EXPECT_EQ(header("creep_mean.csv").rfind("orientation,fraction,label,ds_mean,ds_stderr,chains", 0), 0u);
}

}  // namespace
}  // namespace chainscope

namespace chainscope {
namespace {

// Not a test: writes a synthetic run file for timing `track-chains` (docs/chains.md).
// CHAINSCOPE_SYNTHETIC_RUN=path [CHAINSCOPE_SYNTHETIC_SIDE=89] [CHAINSCOPE_SYNTHETIC_FRAMES=300]
//   test_apps --gtest_also_run_disabled_tests --gtest_filter='*WriteSyntheticRun'
TEST(SyntheticRunFile, DISABLED_WriteSyntheticRun) {
  const char* path = std::getenv("CHAINSCOPE_SYNTHETIC_RUN");
  if (!path) GTEST_SKIP() << "set CHAINSCOPE_SYNTHETIC_RUN to the file to write";
  const char* side = std::getenv("CHAINSCOPE_SYNTHETIC_SIDE");
  const char* frames = std::getenv("CHAINSCOPE_SYNTHETIC_FRAMES");
  test::SyntheticRunOptions o;
  o.columns = o.rows = side ? std::atoi(side) : 89;  // 89 x 89 = 7,921 grains: the base case's count
  o.frames = frames ? static_cast<std::size_t>(std::atol(frames)) : 300;
  o.speed = 0.0027;
  test::SyntheticRun syn(o);
  sim::RunWriter w(path);
  syn.emit(w);
}

}  // namespace
}  // namespace chainscope
