// `chainscope bench` end to end: a bad --set or --seeds fails at once (exit 1, the key
// named) and creates neither the work folder nor the result file; a run that blows up is
// kept as failed while the others go on.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "apps/bench_suite.hpp"
#include "common/run_chainscope.hpp"
#include "sim/io/csv_table.hpp"

namespace {

namespace fs = std::filesystem;

// Runs `chainscope bench ARGS` in `dir`, its work folder and result file named there.
chainscope::test::CliResult run_bench(const fs::path& dir, const std::string& args) {
  return chainscope::test::run_chainscope("bench " + args + " --work-dir work -o out.csv", dir, dir);
}

}  // namespace

TEST(BenchCli, BadSetOrSeedsFailsBeforeAnythingIsWritten) {
  const fs::path dir = fs::temp_directory_path() / ("chainscope_bench_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const struct {
    const char* args;
    const char* names;
  } cases[] = {{"--quick --set speed.nonsense=1", "speed.nonsense"},
               {"--quick --set run.dt=-1", "run.dt"},
               {"--quick --set nonsense", "KEY=VALUE"},
               {"--quick --seeds 1", "--seeds"},
               {"--quick --first-seed 3", "--first-seed"},
               {"--quick --first-seed 1", "--first-seed"},
               {"--quick --machine ../elsewhere", "--machine"},
               {"--quick --machine .hidden", "--machine"},
               {"--quick --rung x4", "--rung"},
               {"--quick --seeds 2 --compare dt --rung x3", "--rung"},
               {"--quick --seeds 2 --compare skips --rung x4", "--rung"}};
  for (const auto& c : cases) {
    const chainscope::test::CliResult o = run_bench(dir, c.args);
    EXPECT_EQ(o.exit_code, 1) << c.args << ": " << o.err;
    EXPECT_NE(o.err.find(c.names), std::string::npos) << c.args << ": " << o.err;
    EXPECT_FALSE(fs::exists(dir / "work")) << c.args;
    EXPECT_FALSE(fs::exists(dir / "out.csv")) << c.args;
  }
  fs::remove_all(dir);
}

// A run that blows up is a result of the bench: the others go on, the table keeps its message
// (the failure column), the summary leaves its seed out of the pairs and counts it, its rung
// is not within its bars, and the bench ends with exit code 2 after writing both tables.
// Here dt x4 is 1.2 Rayleigh times, beyond the stable step (docs/physics.md, section 7).
TEST(BenchCli, ARunThatBlowsUpIsKeptAsFailedAndTheOthersGoOn) {
  const fs::path dir = fs::temp_directory_path() / ("chainscope_bench_failed_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "scene.toml");
    f << "[cell]\nwidth = 0.040\nheight = 0.040\n[intruder]\nstart = [-0.012, 0.0]\nend = [-0.004, 0.0]\n"
         "diameter = 0.008\n[run]\ndt = 6e-5\nduration = 0.1\n";
  }
  const chainscope::test::CliResult o = run_bench(dir, "--scene scene.toml --seeds 2 --compare dt --rung x2 --rung x4");
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_NE(o.err.find("2 of 6 runs failed"), std::string::npos) << o.err;
  EXPECT_TRUE(fs::exists(dir / "work" / "run02" / "failed.txt"));  // seed 1's x4: the work folder stays

  const chainscope::sim::CsvTable runs = chainscope::sim::read_csv_table(dir / "out.csv");
  ASSERT_EQ(runs.rows.size(), 6u);
  for (const auto& row : runs.rows) {
    const bool x4 = row.at("kind") == "all skips, dt x4";
    EXPECT_EQ(row.at("failure").find("blow-up at step"), x4 ? 0u : std::string::npos) << row.at("variant");
    if (x4) EXPECT_EQ(row.at("drag_mean"), "nan");  // a failed run has no numbers
    if (!x4) EXPECT_EQ(row.at("grains"), "77") << row.at("variant");
  }
  const chainscope::sim::CsvTable summary = chainscope::sim::read_csv_table(dir / "out-summary.csv");
  for (const auto& row : summary.rows) {
    const bool x4 = row.at("variant") == "all skips, dt x4";
    EXPECT_EQ(row.at("pairs"), x4 ? "0" : "2") << row.at("variant") << " " << row.at("observable");
    EXPECT_EQ(row.at("failed"), x4 ? "2" : "0") << row.at("variant") << " " << row.at("observable");
    if (x4 && !row.at("within_bar").empty()) EXPECT_EQ(row.at("within_bar"), "no") << row.at("observable");
  }
  // The table reads back with its failures, for --combine.
  const auto back = chainscope::apps::read_bench_table(dir / "out.csv");
  ASSERT_EQ(back.size(), 6u);
  EXPECT_TRUE(back[2].failed());
  EXPECT_FALSE(back[1].failed());

  // Its baselines taken by a bench of another scene (a wider cell: other packings) are
  // refused before any run, naming the option.
  {
    std::ofstream f(dir / "wider.toml");
    f << "[cell]\nwidth = 0.050\nheight = 0.040\n[intruder]\nstart = [-0.012, 0.0]\nend = [-0.004, 0.0]\n"
         "diameter = 0.008\n[run]\ndt = 6e-5\nduration = 0.1\n";
  }
  const chainscope::test::CliResult other = chainscope::test::run_chainscope(
      "bench --scene wider.toml --seeds 2 --compare dt --rung x2 --baselines out.csv --work-dir work2 -o other.csv", dir,
      dir);
  EXPECT_EQ(other.exit_code, 1) << other.err;
  EXPECT_NE(other.err.find("--baselines: `creep: all skips, seed 1` from the tables has 77 grains"), std::string::npos)
      << other.err;
  EXPECT_FALSE(fs::exists(dir / "other.csv"));
  EXPECT_FALSE(fs::exists(dir / "work2" / "run00"));  // nothing ran
  fs::remove_all(dir);
}
