// `chainscope scene` end to end: runs the built binary and checks exit codes and output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/cli_run.hpp"
#include "sim/scene/scene_loader.hpp"

namespace chainscope::apps {
namespace {

namespace fs = std::filesystem;

class SceneCli : public chainscope::testing::CliTest {
 protected:
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return test::quoted(dir_ / name);
  }

};

const std::string kBaseCase = test::quoted(std::string(CHAINSCOPE_SOURCE_DIR) + "/data/scenes/base_case.toml");

TEST_F(SceneCli, BadSceneFileExitsOneAndNamesTheKeyOnStderr) {
  const auto file = write("bad.toml", "[contacts]\ngrain_grain = { restitution = 1.5, friction = 1.2 }\n");
  const test::CliResult r = run("scene " + file);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("contacts.grain_grain.restitution"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1.5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.toml:2:"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(SceneCli, SetOverridesAKeyOfTheDemoScene) {
  const test::CliResult r = run("scene --set basal.scale=0.1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("scale = 0.1"), std::string::npos) << r.out;
}

TEST_F(SceneCli, BaseCasePrintsTheReferenceScene) {
  const test::CliResult r = run("scene " + kBaseCase);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // What it prints loads back to the defaults, i.e. the reference case.
  const sim::Scene printed = sim::load_scene_string(r.out, "stdout");
  EXPECT_EQ(sim::scene_to_toml(printed), sim::scene_to_toml(sim::Scene{}));
}

TEST_F(SceneCli, SetAfterOrBeforeTheFileAndBareWords) {
  const test::CliResult r = run("scene --set run.dt=auto " + kBaseCase + " --set intruder.start=[-0.1,0]");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("dt = \"auto\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("start = [-0.1, 0.0]"), std::string::npos) << r.out;
}

TEST_F(SceneCli, WithoutAFileItPrintsTheDemoScene) {
  const test::CliResult r = run("scene");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const sim::Scene printed = sim::load_scene_string(r.out, "stdout");
  EXPECT_EQ(printed.cell.width, 0.1);  // data/scenes/demo.toml's smaller cell
}

TEST_F(SceneCli, BadOverrideAndMissingFileExitOne) {
  test::CliResult r = run("scene --set basal.scale=-1");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--set basal.scale=-1"), std::string::npos) << r.err;
  r = run("scene --set basal.scale");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("KEY=VALUE"), std::string::npos) << r.err;
  r = run("scene '" + (dir_ / "nope.toml").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nope.toml"), std::string::npos) << r.err;
}

TEST_F(SceneCli, HelpExplainsTheOptions) {
  const test::CliResult r = run("scene --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--set"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("KEY=VALUE"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace chainscope::apps
