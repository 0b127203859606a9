// One writer per run file (docs/run_file.md, "Crash safety"): while a run writes OUT.part,
// a second `simulate -o OUT` exits 1 naming the file and the writer's process, and the
// first run's file comes out whole; a `.part` left by a run that did not finish is not
// overwritten.
#include <gtest/gtest.h>
#include <unistd.h>

#include "common/cli_run.hpp"
#include "common/tiny_run.hpp"
#include "sim/io/run_reader.hpp"
#include "sim/io/run_writer.hpp"

namespace {

namespace fs = std::filesystem;
using chainscope::testing::CliTest;
using namespace chainscope::sim;
using chainscope::testing::one_grain_frame;
using chainscope::testing::one_grain_info;

class RunFileLock : public CliTest {};

TEST_F(RunFileLock, SecondWriterIsRefusedAndNamesTheFirst) {
  const std::string scene = two_grain_scene();
  const fs::path out = dir_ / "run.h5";
  {
    RunWriter first(out);
    first.on_start(one_grain_info());
    first.on(FrameReady{one_grain_frame(0)});
    const auto r = run("simulate " + scene + " -o " + out.string());
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(out.string() + ".part"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("process " + std::to_string(::getpid())), std::string::npos) << r.err;
    first.on(FrameReady{one_grain_frame(1)});
    first.on_finish();
  }
  RunReader reader(out);
  EXPECT_TRUE(reader.complete());
  ASSERT_EQ(reader.frame_count(), 2u);
  for (std::size_t f = 0; f < 2; ++f) {
    const Frame got = reader.read_frame(f);
    ASSERT_EQ(got.contacts.size(), 1u);
    EXPECT_EQ(got.contacts[0].normal_force, one_grain_frame(f).contacts[0].normal_force);
    EXPECT_EQ(got.position, one_grain_frame(f).position);
  }
}

TEST_F(RunFileLock, PartOfAnUnfinishedRunIsKept) {
  const std::string scene = two_grain_scene("[run]\nduration = 0.05\n");
  const fs::path out = dir_ / "run.h5";
  ASSERT_EQ(run("simulate " + scene + " -o " + out.string()).exit_code, 0);
  fs::rename(out, dir_ / "run.h5.part");  // as a killed run leaves it
  const auto size = fs::file_size(dir_ / "run.h5.part");
  const auto r = run("simulate " + scene + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("did not finish"), std::string::npos) << r.err;
  EXPECT_EQ(fs::file_size(dir_ / "run.h5.part"), size);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
