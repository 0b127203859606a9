// A full disk stops a run with exit code 2 and one clear message, no HDF5 dump and no
// crash, and its `.part` stays readable to its last complete frame (sim/io/disk_reserve.hpp,
// docs/run_file.md "Crash safety"). A real full disk needs a small tmpfs, which only root
// may mount (the tests say so and skip otherwise); a file size limit (RLIMIT_FSIZE) makes
// writes fail the same way anywhere.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/resource.h>

#include <cerrno>
#include <csignal>
#include <cstring>

#include "common/child_process.hpp"
#include "common/cli_run.hpp"
#include "sim/io/run_reader.hpp"

#if __has_include(<hdf5.h>)
#include <hdf5.h>
#else
#include <hdf5/serial/hdf5.h>
#endif

namespace {

namespace fs = std::filesystem;
using chainscope::testing::CliTest;
using chainscope::test::slurp;

class DiskFull : public CliTest {
 protected:
  void TearDown() override {
    if (mounted_) ::umount2(disk().c_str(), MNT_DETACH);
    CliTest::TearDown();
  }
  fs::path disk() const { return dir_ / "disk"; }

  // A tmpfs of `bytes` at disk(); false (and the reason) when this process may not mount.
  bool mount_small_disk(std::size_t bytes, std::string& why) {
    fs::create_directories(disk());
    const std::string options = "size=" + std::to_string(bytes);
    if (::mount("tmpfs", disk().c_str(), "tmpfs", 0, options.c_str()) != 0) {
      why = std::string("cannot mount a tmpfs here (") + std::strerror(errno) + "); run as root to test a full disk";
      return false;
    }
    mounted_ = true;
    return true;
  }

  // Two grains and the intruder, a frame every 0.1 ms: about 1.5 MB of `.part` for 0.4 s.
  std::string busy_scene() const { return two_grain_scene("[run]\nframe_interval = 1e-4\n"); }

  // What every stopped run must leave: a readable `.part` with its frames whole.
  void expect_readable_part(const fs::path& part) {
    ASSERT_TRUE(fs::exists(part));
    const hid_t f = H5Fopen(part.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT);
    EXPECT_GE(f, 0);
    if (f >= 0) H5Fclose(f);
    const chainscope::sim::RunReader reader(part);
    EXPECT_FALSE(reader.complete());
    ASSERT_GE(reader.frame_count(), 1u);
    const auto last = reader.read_frame(reader.frame_count() - 1);
    EXPECT_EQ(last.body_count(), reader.info().bodies.size());
    for (float v : last.position) EXPECT_TRUE(std::isfinite(v));
    EXPECT_EQ(run("info " + part.string()).exit_code, 0);
    const auto drag = run("drag " + part.string() + " --no-figures -o " + path("reports"));
    EXPECT_EQ(drag.exit_code, 0) << drag.err;
  }

  static void expect_one_clear_message(const std::string& err, const char* reason) {
    EXPECT_NE(err.find(reason), std::string::npos) << err;
    EXPECT_EQ(err.find("HDF5"), std::string::npos) << "an HDF5 dump: " << err;
    EXPECT_LE(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }

  bool mounted_ = false;
};

TEST_F(DiskFull, RunStopsBetweenFramesAndThePartStaysReadable) {
  std::string why;
  if (!mount_small_disk(600 * 1024, why)) GTEST_SKIP() << why;
  const auto r = run("simulate " + busy_scene() + " -o " + (disk() / "run.h5").string());
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  expect_one_clear_message(r.err, "No space left on device");
  // Stopped between two frames: the file was closed normally, so a plain open reads it.
  const hid_t f = H5Fopen((disk() / "run.h5.part").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << "a plain HDF5 open of the .part failed";
  if (f >= 0) H5Fclose(f);
  expect_readable_part(disk() / "run.h5.part");
}

// Room for the run but not for the compacted final file: the `.part` becomes the result.
TEST_F(DiskFull, RunThatFitsButNotItsFinalFileEndsWithThePart) {
  const std::string scene = busy_scene();
  ASSERT_EQ(run("simulate " + scene + " -o " + path("sized.h5")).exit_code, 0);
  const auto final_size = fs::file_size(dir_ / "sized.h5");
  std::string why;
  // The `.part` is larger than the final file; this holds it and its last reservation, not both.
  if (!mount_small_disk(final_size + final_size / 2 + 600 * 1024, why)) GTEST_SKIP() << why;
  const auto r = run("simulate " + scene + " -o " + (disk() / "run.h5").string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.err.find("HDF5"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(disk() / "run.h5.part"));
  EXPECT_FALSE(fs::exists(disk() / "run.h5.part.final"));
  const chainscope::sim::RunReader reader(disk() / "run.h5");
  EXPECT_TRUE(reader.complete());
  EXPECT_EQ(reader.frame_count(), chainscope::sim::RunReader(dir_ / "sized.h5").frame_count());
}

// A file size limit stops the run the same way, at the reservation of the frame that
// would cross it.
TEST_F(DiskFull, FileSizeLimitStopsTheRunCleanly) {
  const std::string scene = busy_scene();
  // SIGXFSZ keeps its default action (death) here: chainscope itself ignores it.
  chainscope::testing::ChildProcess child({"simulate", scene, "-o", path("run.h5")}, dir_ / "err.txt", [] {
    std::signal(SIGXFSZ, SIG_DFL);
    const rlimit limit{300 * 1024, 300 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
  });
  const int status = child.wait();
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 2);
  expect_one_clear_message(slurp(dir_ / "err.txt"), "File too large");
  const hid_t f = H5Fopen(path("run.h5.part").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << "a plain HDF5 open of the .part failed";
  if (f >= 0) H5Fclose(f);
  expect_readable_part(dir_ / "run.h5.part");
}

}  // namespace
