// End-to-end tests of chainscope with the tools around it (ParaView, Python, Chromium,
// mpirun): a fresh folder per test, any shell command run in it with its exit code and
// output captured, the tiny scene they share, and the tools' lookup. (For chainscope alone,
// common/cli_run.hpp.)
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>

#include "common/folder_test.hpp"
#include "common/run_chainscope.hpp"
#include "common/slurp.hpp"

namespace chainscope::testing {

namespace fs = std::filesystem;

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

using chainscope::test::slurp;

// A path as one shell word.
inline std::string in_quotes(const fs::path& p) { return chainscope::test::quoted(p); }

// Words joined by spaces into one shell command (appended one by one: GCC 12 warns,
// wrongly, of overlapping copies in "literal" + std::string).
inline std::string words(std::initializer_list<std::string> parts) {
  std::string s;
  for (const auto& p : parts) {
    if (!s.empty()) s += ' ';
    s += p;
  }
  return s;
}

// The chainscope binary under test, quoted for a shell.
inline std::string chainscope_binary() { return in_quotes(CHAINSCOPE_BINARY); }

// Debian's python3 (with h5py, numpy, pandas), quoted for a shell.
inline std::string python() { return in_quotes(CHAINSCOPE_PYTHON); }

// A file of the source tree (scripts, docs, test helpers), quoted for a shell.
inline std::string source_file(const std::string& relative) {
  return in_quotes(fs::path(CHAINSCOPE_SOURCE_DIR) / relative);
}

// True when the suite runs under AddressSanitizer (the asan test preset sets it).
inline bool sanitized() { return std::getenv("CHAINSCOPE_SANITIZED") != nullptr; }

// True if `program` is on the PATH.
inline bool have_program(const std::string& program) {
  return std::system(words({"command -v", in_quotes(program), ">/dev/null 2>&1"}).c_str()) == 0;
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

class ToolTest : public FolderTest {
 protected:
  // Runs `command` with /bin/sh in the test's folder.
  CommandResult run(const std::string& command) const {
    const fs::path out = dir_ / ".stdout", err = dir_ / ".stderr";
    const std::string cmd = words({"cd", in_quotes(dir_), "&& (", command, ") >", in_quotes(out), "2>", in_quotes(err)});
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
    const CommandResult r = run(words({chainscope_binary(), "simulate", in_quotes(scene), "--threads 1 -o run.h5"}));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir_ / "run.h5";
  }
};

}  // namespace chainscope::testing
