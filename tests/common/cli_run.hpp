// Runs the built chainscope binary from a test: its exit code, stdout and stderr, and a
// scratch folder per test (CliTest) removed afterwards.
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace chainscope::testing {

struct CliResult {
  int exit_code = -1;  // -1 if the process did not exit normally
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `args` go to a shell after the binary's name: quote paths with spaces yourself. The
// binary runs in `cwd` when it is given.
inline CliResult run_chainscope(const std::string& args, const std::filesystem::path& scratch,
                                const std::filesystem::path& cwd = {}) {
  const auto out = scratch / "cli_stdout.txt", err = scratch / "cli_stderr.txt";
  const std::string cd = cwd.empty() ? "" : "cd '" + cwd.string() + "' && ";
  const std::string cmd = cd + "'" + std::string(CHAINSCOPE_BINARY) + "' " + args + " >'" + out.string() + "' 2>'" +
                          err.string() + "'";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("chainscope_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  CliResult run(const std::string& args) const { return run_chainscope(args, dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Two grains and the intruder in a 40 mm cell, from a grain file: 0.4 s of travel at
  // 5 cm/s, a frame every 0.01 s. `extra` is appended to the scene file.
  std::string two_grain_scene(const std::string& extra = "") const {
    std::ofstream(dir_ / "grains.csv") << "x,y,r\n0.0,0.01,0.002\n0.005,-0.01,0.0025\n";
    std::ofstream(dir_ / "scene.toml") << "[cell]\nwidth = 0.04\nheight = 0.04\n"
                                          "[grains]\nfile = \"grains.csv\"\n"
                                          "[intruder]\nstart = [-0.01, 0.0]\nend = [0.01, 0.0]\nspeed = 0.05\n"
                                       << extra;
    return path("scene.toml");
  }

  std::filesystem::path dir_;
};

}  // namespace chainscope::testing
