// `simulate -o OUT` never replaces one of the run's inputs (the scene file, grains.file) or
// an existing file that is not a regular file, and an empty name is refused before any
// work: exit 1, the message names the option and the file, nothing is written.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "common/cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using chainscope::testing::CliTest;
class OutputFile : public CliTest {};
using chainscope::test::slurp;

bool has_part_file(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().string().find(".part") != std::string::npos) return true;
  return false;
}

TEST_F(OutputFile, OutputThatIsTheSceneFileIsRefused) {
  const std::string scene = two_grain_scene();
  const std::string before = slurp(scene);
  const auto r = run("simulate " + scene + " -o " + scene);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("scene file"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("-o"), std::string::npos) << r.err;
  EXPECT_TRUE(slurp(scene) == before) << "the scene file was changed";
  EXPECT_FALSE(has_part_file(dir_));
}

TEST_F(OutputFile, OutputThatIsTheGrainFileIsRefused) {
  const std::string scene = two_grain_scene();
  const std::string grains = path("grains.csv");
  const std::string before = slurp(grains);
  const auto r = run("simulate " + scene + " --set grains.file=" + grains + " -o " + grains);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("grains.file"), std::string::npos) << r.err;
  EXPECT_TRUE(slurp(grains) == before) << "the grain file was changed";
  EXPECT_FALSE(has_part_file(dir_));
}

// Also its `.part`: the run is written there first.
TEST_F(OutputFile, OutputWhosePartFileIsAnInputIsRefused) {
  const std::string scene = two_grain_scene();
  fs::copy_file(dir_ / "grains.csv", dir_ / "run.h5.part");
  const std::string before = slurp(dir_ / "run.h5.part");
  const auto r = run("simulate " + scene + " --set grains.file=" + path("run.h5.part") + " -o " + path("run.h5"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("grains.file"), std::string::npos) << r.err;
  EXPECT_TRUE(slurp(dir_ / "run.h5.part") == before) << "the grain file was changed";
}

// A named pipe stands for any file that is not a regular file (a device node such as
// /dev/null, which the rename at the end of a run would replace with the run file).
TEST_F(OutputFile, OutputThatIsNotARegularFileIsRefused) {
  const std::string scene = two_grain_scene();
  ASSERT_EQ(::mkfifo(path("pipe").c_str(), 0600), 0);
  const auto r = run("simulate " + scene + " -o " + path("pipe"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_fifo(dir_ / "pipe"));
  EXPECT_FALSE(has_part_file(dir_));
}

TEST_F(OutputFile, EmptyOutputIsRefusedBeforeTheRun) {
  const std::string scene = two_grain_scene();
  const auto r = chainscope::test::run_chainscope("simulate " + scene + " -o ''", dir_, dir_);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("-o"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("time step"), std::string::npos) << "refused before the run: " << r.out;
  EXPECT_FALSE(has_part_file(dir_));
}

}  // namespace
