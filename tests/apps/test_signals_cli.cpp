// SIGTERM and SIGINT stop a run at a step boundary: the `.part` is closed so that a plain
// HDF5 open (no SWMR) reads it, its stop_reason names the signal, and chainscope exits
// with 128 + the signal. Its log lines reach a pipe as they are printed.
#include <gtest/gtest.h>

#include <thread>

#include "common/child_process.hpp"
#include "common/cli_run.hpp"
#include "sim/model/errors.hpp"
#include "sim/io/run_reader.hpp"

#if __has_include(<hdf5.h>)
#include <hdf5.h>
#else
#include <hdf5/serial/hdf5.h>
#endif

namespace {

namespace fs = std::filesystem;
using chainscope::testing::ChildProcess;
using chainscope::testing::CliTest;

class Signals : public CliTest {
 protected:
  // Starts a run far too long to end by itself, waits for its plan on stdout and for
  // `frames` frames in its `.part`, then sends `sig`; returns the wait status.
  int run_and_signal(int sig, std::size_t frames) {
    const std::string scene = two_grain_scene("[run]\nduration = 1000.0\nframe_interval = 0.002\n");
    ChildProcess child({"simulate", scene, "-o", path("run.h5"), "--threads", "1"}, dir_ / "err.txt");
    const std::string plan = child.line_starting("time step:", std::chrono::seconds(120));
    EXPECT_FALSE(plan.empty()) << "the plan did not reach the pipe while the run went on";
    EXPECT_TRUE(child.running());
    std::size_t seen = 0;
    for (int tries = 0; tries < 1200 && seen < frames; ++tries) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      try {
        seen = chainscope::sim::RunReader(dir_ / "run.h5.part").frame_count();
      } catch (const chainscope::sim::InputError&) {
      }
    }
    EXPECT_GE(seen, frames);
    ::kill(child.pid(), sig);
    return child.wait();
  }

  void expect_closed_part(const std::string& signal_name, std::size_t frames) {
    const fs::path part = dir_ / "run.h5.part";
    ASSERT_TRUE(fs::exists(part));
    EXPECT_FALSE(fs::exists(dir_ / "run.h5"));
    // A plain open: the file was closed, so it carries no "open for writing" mark.
    const hid_t f = H5Fopen(part.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_GE(f, 0) << "a plain HDF5 open of the stopped run's .part failed";
    if (f >= 0) H5Fclose(f);
    const chainscope::sim::RunReader reader(part);
    EXPECT_FALSE(reader.complete());
    EXPECT_GE(reader.frame_count(), frames);
    EXPECT_NE(reader.stop_reason().find(signal_name), std::string::npos) << reader.stop_reason();
    const std::string err = chainscope::test::slurp(dir_ / "err.txt");
    EXPECT_NE(err.find("stopped by " + signal_name), std::string::npos) << err;
  }
};

TEST_F(Signals, SigtermClosesThePartAndExits143) {
  const int status = run_and_signal(SIGTERM, 3);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  expect_closed_part("SIGTERM", 3);
}

TEST_F(Signals, SigintClosesThePartAndExits130) {
  const int status = run_and_signal(SIGINT, 2);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  expect_closed_part("SIGINT", 2);
}

}  // namespace
