// `chainscope bench` input checks end to end: a bad --set or --seeds fails at once (exit 1,
// the key named) and creates neither the work folder nor the result file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "common/run_chainscope.hpp"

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
