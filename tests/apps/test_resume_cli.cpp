// `simulate --resume` (docs/run_file.md, section 6): a run killed at a random step, or
// stopped by SIGTERM, and resumed, on another thread count and with sleeping on, ends with
// every dataset of its run file equal to the last bit to those of the same scene run
// without interruption; and what cannot be resumed is refused, naming why.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <random>
#include <thread>

#include "common/child_process.hpp"
#include "common/cli_run.hpp"
#include "common/run_datasets.hpp"
#include "sim/model/errors.hpp"
#include "sim/io/run_reader.hpp"

namespace {

namespace fs = std::filesystem;
using chainscope::testing::ChildProcess;
using chainscope::testing::CliTest;
using chainscope::testing::expect_same_datasets;

class Resume : public CliTest {
 protected:
  // About 160 grains packed around the intruder in a 60 mm cell, 0.6 s of travel (187,500
  // steps, 120 frames), sleeping on (the default), a checkpoint after every block of steps.
  std::string scene(const std::string& extra = "") const {
    std::ofstream(dir_ / "scene.toml") << "[cell]\nwidth = 0.06\nheight = 0.06\n"
                                          "[grains]\npacking_fraction = 0.72\n"
                                          "[intruder]\ndiameter = 0.01\nstart = [-0.015, 0.0]\nend = [0.015, 0.0]\n"
                                          "speed = 0.05\n"
                                          "[run]\nframe_interval = 0.005\nrelax_time = 0.05\n"
                                          "[output]\ncheckpoint_interval = 0.0\n"
                                       << extra;
    return path("scene.toml");
  }

  // Starts `simulate` (or `--resume`) with `args`, waits until its `.part` holds `frames`
  // frames, then sends `sig`; returns the wait status.
  int start_and_signal(const std::vector<std::string>& args, std::size_t frames, int sig) {
    ChildProcess child(args, dir_ / "err.txt");
    std::size_t seen = 0;
    for (int tries = 0; tries < 6000 && seen < frames && child.running(); ++tries) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      try {
        seen = chainscope::sim::RunReader(dir_ / "cut.h5.part").frame_count();
      } catch (const chainscope::sim::InputError&) {
      }
    }
    ::kill(child.pid(), sig);
    return child.wait();
  }

  // Resumes cut.h5.part on `threads` threads and compares the result with full.h5.
  void expect_resume_gives_the_whole_run(const std::string& threads) {
    const auto resumed = run("simulate --resume " + path("cut.h5.part") + " --threads " + threads);
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    expect_same_datasets(dir_ / "full.h5", dir_ / "cut.h5");
  }

  // A frame count between 5 and 100 of the 120, drawn afresh each run and printed.
  static std::size_t random_frame() {
    std::random_device rd;
    const std::size_t k = 5 + rd() % 96;
    std::cout << "interrupted at frame " << k << "\n";
    return k;
  }
};

TEST_F(Resume, KilledTwiceAndResumedOnOtherThreadCountsGivesTheUninterruptedDatasets) {
  const std::string s = scene();
  const auto full = run("simulate " + s + " -o " + path("full.h5") + " --threads 1");
  ASSERT_EQ(full.exit_code, 0) << full.err;

  const std::size_t first = random_frame();
  const int killed = start_and_signal({"simulate", s, "-o", path("cut.h5"), "--threads", "2"}, first, SIGKILL);
  ASSERT_TRUE(WIFSIGNALED(killed)) << "the run ended before it was killed";
  ASSERT_TRUE(fs::exists(dir_ / "cut.h5.state"));
  // The resumed run is killed in turn, later on.
  const std::size_t second = std::min<std::size_t>(first + 10, 115);
  const int killed_again = start_and_signal({"simulate", "--resume", path("cut.h5.part"), "--threads", "1"}, second,
                                            SIGKILL);
  ASSERT_TRUE(WIFSIGNALED(killed_again)) << "the resumed run ended before it was killed";

  const auto resumed = run("simulate --resume " + path("cut.h5.part") + " --threads 2");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("resuming: "), std::string::npos) << resumed.out;
  EXPECT_TRUE(fs::exists(dir_ / "cut.h5"));
  EXPECT_FALSE(fs::exists(dir_ / "cut.h5.part"));
  EXPECT_FALSE(fs::exists(dir_ / "cut.h5.state")) << "a finished run keeps no checkpoint";
  EXPECT_TRUE(fs::exists(dir_ / "cut.xmf"));
  expect_same_datasets(dir_ / "full.h5", dir_ / "cut.h5");
  // The summary covers the whole run.
  const auto summary = [](const std::string& out) { return out.substr(out.find("done: ")); };
  const auto drop_wall = [](const std::string& text) { return text.substr(text.find("mean drag")); };
  EXPECT_EQ(drop_wall(summary(full.out)).substr(0, 120), drop_wall(summary(resumed.out)).substr(0, 120));
}

TEST_F(Resume, StoppedBySigtermAndResumedGivesTheUninterruptedDatasets) {
  const std::string s = scene();
  ASSERT_EQ(run("simulate " + s + " -o " + path("full.h5") + " --threads 2").exit_code, 0);
  const int stopped = start_and_signal({"simulate", s, "-o", path("cut.h5"), "--threads", "2"}, random_frame(), SIGTERM);
  ASSERT_TRUE(WIFEXITED(stopped));
  ASSERT_EQ(WEXITSTATUS(stopped), 128 + SIGTERM);
  EXPECT_NE(chainscope::test::slurp(dir_ / "err.txt").find("--resume"), std::string::npos);
  expect_resume_gives_the_whole_run("1");
}

// A run stopped by a file size limit (as by a full disk: docs/run_file.md, section 3) goes on
// once the limit is lifted.
TEST_F(Resume, StoppedByAFileSizeLimitAndResumedGivesTheUninterruptedDatasets) {
  const std::string s = scene();
  ASSERT_EQ(run("simulate " + s + " -o " + path("full.h5") + " --threads 1").exit_code, 0);
  ChildProcess child({"simulate", s, "-o", path("cut.h5"), "--threads", "2"}, dir_ / "err.txt", [] {
    const rlimit limit{400 * 1024, 400 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
  });
  const int status = child.wait();
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 2) << chainscope::test::slurp(dir_ / "err.txt");
  EXPECT_NE(chainscope::test::slurp(dir_ / "err.txt").find("File too large"), std::string::npos);
  expect_resume_gives_the_whole_run("1");
}

TEST_F(Resume, RefusesWhatCannotBeResumedNamingWhy) {
  const std::string s = scene();
  ASSERT_EQ(run("simulate " + s + " -o " + path("done.h5") + " --threads 1").exit_code, 0);
  auto r = run("simulate --resume " + path("done.h5.part"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("the run finished into"), std::string::npos) << r.err;
  r = run("simulate --resume " + path("done.h5"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("give the .part file"), std::string::npos) << r.err;

  // Stopped before its first checkpoint (one a minute of wall time).
  const int stopped = start_and_signal(
      {"simulate", s, "-o", path("cut.h5"), "--threads", "1", "--set", "output.checkpoint_interval=600"}, 3, SIGKILL);
  ASSERT_TRUE(WIFSIGNALED(stopped));
  r = run("simulate --resume " + path("cut.h5.part"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no checkpoint beside it"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "cut.h5.part")) << "a refused resume keeps the .part";

  // A checkpoint of another run of the same name.
  fs::remove(dir_ / "cut.h5.part");
  ASSERT_TRUE(WIFSIGNALED(start_and_signal({"simulate", s, "-o", path("cut.h5"), "--threads", "1"}, 3, SIGKILL)));
  fs::copy_file(dir_ / "cut.h5.state", dir_ / "first.state");
  fs::remove(dir_ / "cut.h5.part");
  ASSERT_TRUE(WIFSIGNALED(start_and_signal({"simulate", s, "-o", path("cut.h5"), "--threads", "1"}, 3, SIGKILL)));
  fs::copy_file(dir_ / "first.state", dir_ / "cut.h5.state", fs::copy_options::overwrite_existing);
  r = run("simulate --resume " + path("cut.h5.part"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("is the checkpoint of another run"), std::string::npos) << r.err;

  // The resumed run is the run as it began: no scene, --set, -o or --analyze.
  for (const std::string& extra : {" " + s, std::string(" --set run.dt=1e-6"), std::string(" -o other.h5"),
                                   std::string(" --analyze fabric")}) {
    r = run("simulate --resume " + path("cut.h5.part") + extra);
    EXPECT_EQ(r.exit_code, 1) << extra;
    EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
  }
}

TEST_F(Resume, RefusesARunThatBlewUp) {
  // The intruder at 1 m/s jams a packed 50 mm cell until run.max_overlap: resuming would
  // only repeat the failure.
  const auto r = run("simulate --set cell.width=0.05 --set cell.height=0.05 --set intruder.start=[-0.01,0] "
                     "--set intruder.end=[0.01,0] --set run.relax_time=0.3 --set intruder.speed=1 "
                     "--set run.duration=0.02 --set output.checkpoint_interval=0 --threads 1 -o " + path("fast.h5"));
  ASSERT_EQ(r.exit_code, 2) << r.out << r.err;
  ASSERT_TRUE(fs::exists(dir_ / "fast.h5.part"));
  const auto again = run("simulate --resume " + path("fast.h5.part"));
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find("it would fail the same way again"), std::string::npos) << again.err;
}

}  // namespace
