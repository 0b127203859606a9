// End-to-end tests of the command line and of the tools around it (ParaView, Python,
// Chromium, mpirun): a fresh folder per test, shell commands run in it with their exit code
// and output captured, the tiny scene they share, and the tools' lookup.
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

namespace fs = std::filesystem;

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// (Appended piece by piece: GCC 12 warns, wrongly, of overlap in "'" + std::string.)
inline std::string quoted(const fs::path& p) {
  std::string s(1, '\'');
  s += p.string();
  s += '\'';
  return s;
}

// The chainscope binary under test, quoted for a shell.
inline std::string chainscope() { return quoted(CHAINSCOPE_BINARY); }

// A file of the source tree (scripts, docs, test helpers), quoted for a shell.
inline std::string source_file(const std::string& relative) {
  return quoted(fs::path(CHAINSCOPE_SOURCE_DIR) / relative);
}

// True when the suite runs under AddressSanitizer (the asan test preset sets it).
inline bool sanitized() { return std::getenv("CHAINSCOPE_SANITIZED") != nullptr; }

// True if `program` is on the PATH.
inline bool have_program(const std::string& program) {
  return std::system(("command -v '" + program + "' >/dev/null 2>&1").c_str()) == 0;
}

// A 60 mm cell of the base case's physics: the intruder moves 4 mm at 10 mm/s into the
// ROI's x-range after a short relaxation, 21 frames. 168 grains; a dozen chains form and
// most break. It runs in about a second.
inline constexpr const char* kTinyScene = R"(
[cell]
width = 0.060
height = 0.060
[intruder]
start = [-0.014, 0.0]
end = [-0.004, 0.0]
speed = 0.01
[run]
relax_time = 0.2
duration = 0.4
frame_interval = 0.02
)";

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("chainscope_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);  // kept for a look when a test fails
  }

  // Runs `command` with /bin/sh in the test's folder.
  CommandResult run(const std::string& command) const {
    const fs::path out = dir_ / ".stdout", err = dir_ / ".stderr";
    const std::string cmd = "cd " + quoted(dir_) + " && ( " + command + " ) >" + quoted(out) + " 2>" + quoted(err);
    const int status = std::system(cmd.c_str());
    CommandResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }

  // Writes the tiny scene to DIR/name and returns its path.
  fs::path tiny_scene(const std::string& name = "tiny.toml") const {
    std::ofstream(dir_ / name) << kTinyScene;
    return dir_ / name;
  }

  // Simulates the tiny scene into DIR/run.h5 (one thread); fails the test if it does not run.
  fs::path tiny_run() const {
    const fs::path scene = tiny_scene();
    const CommandResult r = run(chainscope() + " simulate " + quoted(scene) + " --threads 1 -o run.h5");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir_ / "run.h5";
  }

  fs::path dir_;
};

}  // namespace chainscope::testing
