// `chainscope bench` input checks end to end: a bad --set or --seeds fails at once (exit 1,
// the key named) and creates neither the work folder nor the result file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;
  std::string err;
};

Outcome run_bench(const fs::path& dir, const std::string& args) {
  const auto err = dir / "stderr.txt";
  const std::string cmd = "cd '" + dir.string() + "' && '" + std::string(CHAINSCOPE_BINARY) + "' bench " + args +
                          " --work-dir work -o out.csv >/dev/null 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  std::ifstream in(err);
  std::ostringstream s;
  s << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, s.str()};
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
               {"--quick --machine .hidden", "--machine"}};
  for (const auto& c : cases) {
    const Outcome o = run_bench(dir, c.args);
    EXPECT_EQ(o.exit_code, 1) << c.args << ": " << o.err;
    EXPECT_NE(o.err.find(c.names), std::string::npos) << c.args << ": " << o.err;
    EXPECT_FALSE(fs::exists(dir / "work")) << c.args;
    EXPECT_FALSE(fs::exists(dir / "out.csv")) << c.args;
  }
  fs::remove_all(dir);
}
