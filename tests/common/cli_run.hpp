// A fixture for tests of the built chainscope binary: a scratch folder per test
// (common/folder_test.hpp), commands run in it (common/run_chainscope.hpp), and a small scene to run.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/folder_test.hpp"
#include "common/run_chainscope.hpp"

namespace chainscope::testing {

class CliTest : public FolderTest {
 protected:
  test::CliResult run(const std::string& args) const { return test::run_chainscope(args, dir_); }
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
};

}  // namespace chainscope::testing
